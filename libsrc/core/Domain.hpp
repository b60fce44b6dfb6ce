// What the DEM engine asks of the domain the particles live in (docs/architecture.md, "Domain").
#pragma once

#include <concepts>

#include "core/Vector.hpp"

namespace pendular::core {

/// A domain: the region with its boundaries, as the solver, the lists, the measures and the
/// writers use it. The Lees–Edwards box is the one implementation today; the wall-bounded shear
/// cell of issue 26 is to be the second. Flow x, gradient y, vorticity z.
/// - minimum image of a separation: batchMinimumImage(dx, dy, dz) in the pair loop's batches (no
///   branch on the data; returns the y image factor sy), minimumImage(d) and
///   minimumImage(d, dvx) elsewhere, squaredDistance(a, b);
/// - wrap of a position that left the domain, with the velocity remap across the boundary:
///   wrap(x, v); imageVelocity() is the x velocity of the image above (the pair loop's remap
///   −sy imageVelocity());
/// - the streaming velocity u_x(y) at a position: meanVelocity(y) (fluctuations, VTK);
/// - the volume for the stress: volume();
/// - the layer geometry and the VTK box: the extent length() (the gradient direction spans
///   [0, length()): layers, profiles, cells);
/// - its time: shearRate(), offset(), advance(dt), setOffset() (strain and restart).
template <class D>
concept Domain = requires(const D& d, D& m, Vec3& x, Vec3& v, double& c, double y) {
    { d.batchMinimumImage(c, c, c) } -> std::same_as<double>;
    { d.minimumImage(c, c, c, c) } -> std::same_as<void>;
    { d.minimumImage(x) } -> std::same_as<void>;
    { d.minimumImage(x, c) } -> std::same_as<void>;
    { d.squaredDistance(x, v) } -> std::same_as<double>;
    { d.wrap(x, v) } -> std::same_as<bool>;
    { d.imageVelocity() } -> std::same_as<double>;
    { d.meanVelocity(y) } -> std::same_as<double>;
    { d.volume() } -> std::same_as<double>;
    { d.length() } -> std::same_as<double>;
    { d.shearRate() } -> std::same_as<double>;
    { d.offset() } -> std::same_as<double>;
    m.advance(y);
    m.setOffset(y);
};

}  // namespace pendular::core
