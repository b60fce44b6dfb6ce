// Initial state of a shear run: packed box, particles on the imposed flow, ready solver.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>

#include "run/ParticleParameters.hpp"
#include "setup/SizeDistribution.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {

/// Builds the DemSolver of a homogeneous shear run (docs/physics.md §2): a random packing at φ_p
/// (setup::RandomPacking, exact φ, overlaps below 5 % d_p), a Lees–Edwards box at γ, velocities
/// u(y) = γ (y − H/2) e_x plus Gaussian fluctuations of standard deviation 0.1 γ d_p per
/// component, and the forces of the initial state. Shared by shearFlowLiquid and the benchmark.
/// A polydisperse bed (docs/physics.md §15) takes N = RandomPacking::particleCount with the
/// distribution's mean particle volume, samples N diameters from the run seed
/// (SizeDistribution::sample) and packs them with their final radii.
struct ShearSetup {
    double volumeFraction;
    double boxLengthInDiameters = 15.0;
    std::uint64_t seed = 1;
    double skinInDiameters = 0.2;
    int threads = 1;
    /// DemSettings::innerSkin in d_p (run.innerSkin; 0: off).
    double innerSkinInDiameters = defaultInnerSkin;
    /// The size distribution of the bed, d_p its number mean; empty: equal spheres of d_p.
    std::optional<setup::SizeDistribution> sizes = std::nullopt;
    // docs/performance.md, "An inner list for the screening".
    static constexpr double defaultInnerSkin = 0.03;

    /// Integration settings of the run (Δt = t_c/N_tc, skin, sorting, threads).
    solver::DemSettings settings(const ParticleParameters& params) const;

    /// N of the packing (before any check of it).
    double particleCount() const;

    /// Packs and builds; progress of the packing goes to log (may be null).
    solver::DemSolver build(const ParticleParameters& params, std::ostream* log) const;
};

}  // namespace pendular::run
