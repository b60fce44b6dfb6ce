// Vector type used throughout pendular.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pendular {

/// Three-component double vector (positions, velocities, forces).
using Vec3 = Eigen::Vector3d;
/// 3x3 double tensor (stress).
using Mat3 = Eigen::Matrix3d;

}  // namespace pendular
