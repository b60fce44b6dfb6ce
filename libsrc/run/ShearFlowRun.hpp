// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid and shearFlowHeat solvers.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "io/CaseDictionary.hpp"
#include "io/CheckpointFile.hpp"
#include "measure/BlockAverage.hpp"
#include "measure/SizeClasses.hpp"
#include "measure/SteadyState.hpp"
#include "run/ParticleParameters.hpp"
#include "run/RunInputs.hpp"
#include "run/RunPlan.hpp"
#include "run/Transport.hpp"
#include "run/TransportRegistry.hpp"
#include "setup/SizeDistribution.hpp"

namespace pendular::run {

/// Packs the cubic box at φ_p (setup::RandomPacking), starts the particles on the imposed flow
/// u(y) = γ (y − H/2) with small random fluctuations and shears to run.endStrain
/// (docs/physics.md §2). With liquid (shearFlowLiquid) or heat (shearFlowHeat), the wet/hot top
/// layer and dry/cold bottom layer of thickness ℓ impose a gradient and the transfer model moves
/// liquid or heat every step (§4–5); the run holds that quantity as a Transport
/// (TransportRegistry) and never asks which it is. Every write.seriesInterval of strain it measures
/// the stress (Eqs. 27–28: p_c* = p_c d_p/k_n, σ_xy* = σ_xy d_p/k_n), the granular temperature T* =
/// T/(γ d_p)², Z_c and Z_b (Eq. 33) and the fluxes q*_cond, q*_conv (Eqs. 29–32) in the region ℓ <=
/// y < H − ℓ; it averages them after run.averageFromStrain with block-averaging errors.
///
/// Keys besides ParticleParameters (stiffness from shear.gammaStar): particles.volumeFraction φ_p
/// (required, 0 < φ < 0.7), particles.boxLength H/d_p (15, >= 4, and >= 4 d_max/d_p);
/// particles.sizeDistribution and its parameters (SizeDistributionInput; mono: equal spheres; a
/// polydisperse bed steps at Δt = t_c/N_tc of its two smallest spheres,
/// ParticleParameters::resolveSmallestSpheres, docs/physics.md §15, and reports per size class,
/// measure::SizeClasses: write.sizeClasses classes (4) of a uniform or lognormal bed, one per
/// diameter of a discrete one); run.endStrain (required),
/// run.averageFromStrain (half of endStrain), run.seed (1), run.threads (1),
/// run.neighbourSkin [d_p] (0.2); write.seriesInterval [strain] (0.01), write.vtkInterval
/// [strain] (0: no snapshots; else VTK/particles_<i>.vtp, bridges_<i>.vtp and the .pvd
/// collections, io::VtkWriter, at the start and every interval), write.checkpointInterval
/// [strain] (0: only at the end; checkpoint/state.h5, also on SIGINT/SIGTERM, which then stop
/// the run; --restart continues bit-identically), write.progressInterval
/// [s] (10), write.profileBins (15); the keys of the transported quantity (LiquidTransport,
/// HeatTransport) and its <section>.layerThickness ℓ/d_p (1): liquid.layerThickness,
/// heat.layerThickness.
/// Writes postProcessing/series.csv, series.h5 and summary.json.
///
/// The constructor refuses, besides single bad values, combinations that would run but compute
/// nonsense: fewer than 4 d_p/skin steps per unit strain (neighbours at the mean shear would
/// move more than a quarter of the Verlet skin per step), an averaging window with fewer than
/// two samples, more profile bins than particles in the region, a bed or outputs that do not
/// fit this machine (ResourceCheck), a [heat] section given to shearFlowLiquid or [liquid] to
/// shearFlowHeat, and a missing transport model (liquid.model / heat.model is required; `none`
/// runs dry). With restart it opens the checkpoint and refuses one of another run (RunInputs).
///
/// run.endStrain = auto ends the run once the averages are steady (measure::SteadyState on
/// q*_cond and Z_c, evaluated every 10 samples): the transient cut off by MSER-5 (a cut at the
/// end of MSER's searched half counts as not yet over), and then the block-averaging errors
/// below run.steadyTolerance (0.05, relative), the two halves of the window agreeing within two
/// combined errors, and a window of at least run.steadyMinStrain (5; shear flows decorrelate
/// over strains of order one, and block-averaging errors of shorter windows come out too
/// small) and 64 samples. Or at run.maxStrain (20), flagged endCriterion = maxStrain. The
/// averages are those of the window; summary.json says which criterion ended the run.
///
/// End of the run: the last step always writes a series row, a snapshot (if snapshots are on)
/// and the checkpoint. The row and snapshot at the end that are off the write intervals come
/// after the checkpoint and are not counted in it, so a --restart with a larger run.endStrain
/// drops them again and continues exactly as a run that went straight to the new end.
class ShearFlowRun {
public:
    /// Reads and validates the whole case (and, with restart, the checkpoint); nothing is
    /// written. transport names the transported quantity (TransportRegistry: liquid for
    /// shearFlowLiquid, heat for shearFlowHeat).
    ShearFlowRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict,
                 std::string_view transport, bool restart = false);
    /// Derived parameters and expected cost (printed by --dry-run).
    const RunPlan& plan() const { return plan_; }
    void execute();

private:
    std::string appName() const;
    void checkCase(const io::CaseDictionary& dict, double particles);
    void makePlan(double particles);

    std::filesystem::path caseDir_;
    const TransportRegistry::Entry* kind_;
    ParticleParameters params_;
    std::optional<setup::SizeDistribution> sizes_;  ///< always set once the case is read
    std::optional<measure::SizeClasses> classes_;   ///< polydisperse beds only
    double volumeFraction_, boxLength_, endStrain_, averageFrom_, skin_, innerSkin_,
        seriesInterval_;
    double progressInterval_, layerThickness_, vtkInterval_, checkpointInterval_;
    bool restart_;
    long seed_, threads_, bins_;
    std::unique_ptr<Transport> transport_;
    double strainPerStep_ = 0.0;
    bool steady_ = false;  ///< run.endStrain = auto (endStrain_ holds run.maxStrain)
    double steadyTolerance_ = 0.0, steadyMinStrain_ = 0.0;
    /// Fewest samples in the window of the steady-state rule: 64, and run.steadyMinStrain.
    std::size_t steadyWindowSamples() const;
    /// The steady-state rule of run.endStrain = auto with the averaged samples of avg so far.
    measure::SteadyState steadyRule(std::map<std::string, measure::BlockAverage>& avg) const;
    long long totalSteps_ = 0, seriesSteps_ = 0, vtkSteps_ = 0, checkpointSteps_ = 0;
    std::optional<io::CheckpointFile> checkpoint_;
    std::optional<RunInputs> inputs_;
    RunPlan plan_;
};

}  // namespace pendular::run
