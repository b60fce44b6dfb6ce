// Binary collision of two equal spheres: restitution and contact time against Eqs. 5–7.
#pragma once

#include <filesystem>
#include <optional>

#include "io/CaseDictionary.hpp"
#include "run/BridgeForceInput.hpp"
#include "run/ParticleParameters.hpp"
#include "run/RunInputs.hpp"
#include "run/RunPlan.hpp"
#include "transfer/liquid/LiquidModel.hpp"

namespace pendular::run {

/// Two equal spheres in a large periodic box without shear; sphere 0 moves towards sphere 1
/// (at rest) with velocity (v, v_t, 0), as in the study's Table 1 (v_x = 1 m/s, v_y = 0.01 m/s).
/// Measures the normal restitution (ratio of normal relative velocities after/before) and the
/// contact duration (overlap zero crossings interpolated linearly between steps) and compares
/// them with Eqs. 5–7.
///
/// Keys: particleProperties as in ParticleParameters with the stiffness from
/// contact.youngsModulus (5e6 Pa, Eqs. 8–9 with v_char = the impact speed) or contact.stiffness
/// [N/m]; collision.velocity v [m/s] (1), collision.transverseVelocity v_t [m/s] (0),
/// collision.gap initial surface gap in d_p (0.01); controlDict run.stepsPerContactTime (64),
/// run.endTime [s] (default: contact time after the gap closes, plus 2 t_c); write.vtkInterval
/// [s] (0: no VTK snapshots); write.progressInterval [s] of wall-clock time between progress
/// lines (10; as the shear solvers, see ProgressReporter).
/// With liquid (constant/transferProperties liquid.model, keys of transfer::LiquidModelRegistry;
/// t_ref from liquid.referenceTime [s] or liquid.referenceTimeOverContactTime t_ref/t_c) both
/// spheres start with the films collision.film0 and collision.film1 times L_p,0 (1 each; 1 and 0
/// for a wet sphere hitting a dry one) and the run follows the bridge volume V_b(t) of B2 and C
/// (the study's Fig. 6) and the films.
/// Writes postProcessing/series.csv (time, t/t_c, overlap, normalForce, relative velocities,
/// V_b/L_p,0, L_0/L_p,0, L_1/L_p,0) and postProcessing/summary.json.
class BinaryCollisionRun {
public:
    /// Reads and validates the whole case; nothing is written.
    BinaryCollisionRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict);
    /// Derived parameters and expected cost (printed by --dry-run).
    RunPlan plan() const;
    void execute();

    /// Largest collision.gap [d_p]: the spheres start inside the 20 d_p box, apart by less than
    /// a quarter of it so that the minimum image is the pair itself.
    static constexpr double maxGap = 5.0;
    /// Largest collision.film0 and film1 [L_p,0]: a hundred times the held film.
    static constexpr double maxFilm = 100.0;
    /// Largest overlap [d_p] the impact may reach (undamped, predicted before the run): beyond
    /// it the contact law no longer describes two spheres; near 1 their centres pass.
    static constexpr double maxOverlapFraction = 0.5;

private:
    /// Refuses, before the run, a collision that cannot be measured: a predicted overlap beyond
    /// maxOverlapFraction (naming collision.velocity or the stiffness key), or (without bridge
    /// forces) a run.endTime before the gap has closed (after approach [s]) and the contact
    /// ended.
    void checkCollision(const io::CaseDictionary& dict, double approach) const;
    /// Duration of the contact by the model's closed form [s] (Hertz: damped, at the impact
    /// speed).
    double contactDuration() const;

    std::filesystem::path caseDir_;
    ParticleParameters params_;
    double velocity_, transverse_, gap_, endTime_, vtkInterval_, progressInterval_;
    double film0_ = 1.0, film1_ = 1.0;  ///< initial films / L_p,0
    std::optional<transfer::LiquidModel> liquid_;
    BridgeForceInput bridgeForces_;
    std::optional<RunInputs> inputs_;
};

}  // namespace pendular::run
