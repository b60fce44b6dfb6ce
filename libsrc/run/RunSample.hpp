// What one series row of a run is taken from.
#pragma once

#include "run/TransportSample.hpp"

namespace pendular::run {

/// One output step of a shear run or a static bed: the transport measurements (docs/physics.md
/// §6) and, in a shear run, the stress scaled as Eqs. 27–28 (§3); a static bed leaves the shear
/// fields at zero and writes none of their columns (SeriesColumns).
struct RunSample {
    double time = 0.0;
    double strain = 0.0;
    TransportSample transport;
    double pcStar = 0.0;           ///< p_c d_p/k_n
    double pkStar = 0.0;           ///< p_k d_p/k_n
    double sigmaxyStar = 0.0;      ///< σ_xy d_p/k_n
    double temperatureStar = 0.0;  ///< T/(γ d_p)²
    double maxOverlapStar = 0.0;   ///< largest overlap / d_p
    /// With bridge forces: the mean capillary force of the bridges that pull, over the inertial
    /// force scale, F_cap/(ρ_p d_p⁴ γ²), and those bridges per particle.
    double capillaryForceStar = 0.0;
    double pullingBridgesPerParticle = 0.0;
};

}  // namespace pendular::run
