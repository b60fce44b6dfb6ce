// Frozen beds (ordered chain or random dense packing) with wet/dry or hot/cold ends: staticBed.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/Particles.hpp"
#include "io/CaseDictionary.hpp"
#include "run/RunInputs.hpp"
#include "run/RunPlan.hpp"
#include "run/Transport.hpp"

namespace pendular::run {

/// A bed that does not move (docs/physics.md §8, the study's Section 4.2): either an ordered chain
/// of N_p touching spheres along y (centre spacing d_p(1 − 10⁻⁶)) whose end particles are held at
/// L_p,0 (θ = 1) and 0, averaged over the whole chain (V = N_p d_p³, gradient from the end
/// values), or a random packing at φ_p between a wet top and a dry bottom layer of thickness ℓ
/// like the shear box. Liquid (liquid.model, models A–C) or heat (heat.model = conduction) moves
/// until the end time; the steady-state fluxes are averaged after run.averageFromTime and scaled
/// as Eqs. 43–44: model A q* = q_y/(−h_c ∇L/d_p), model C q* = q_y/(−∇L/(d_p t_ref)) (B1, B2
/// likewise with 1/t_ref), heat q* = q_y/(−K ∇T) (Eq. 30).
///
/// Keys: bed.type (random | chain), bed.chainLength N_p (20, >= 2), particles.diameter,
/// particles.density, particles.volumeFraction (0.64, random bed), particles.boxLength (15);
/// liquid.model with its keys (t_ref from liquid.referenceTime [s], required), or heat.model =
/// conduction with heat.conductivity K [W/(m K)]; liquid.layerThickness / heat.layerThickness
/// ℓ/d_p (1, random bed); run.stepsPerTransferTime (50, real >= 1; 50 t_ref/t_c gives the study's
/// Δt = t_c/50): Δt = t_ref/that (heat: the fastest particle relaxation time m c_p/Σ C K δ over
/// that); run.endTime [s] (default run.endTransferTimes (1000) transfer times), run.averageFromTime
/// [s] (0.8 endTime), run.seed; write.seriesInterval [s] (endTime/200), write.vtkInterval [s] (0:
/// none), write.progressInterval [s] (10), write.profileBins. run.endTime and
/// run.endTransferTimes exclude each other; the keys of the transport not chosen ([heat] with a
/// liquid model, [liquid] with heat) are errors, and exactly one of liquid.model and heat.model
/// must be given. The quantity is a Transport (TransportRegistry), which the run never asks
/// which it is: it gives the time scale, the flux scaling, the books and the summary entries.
class StaticBedRun {
public:
    /// Reads and validates the case; nothing is written and no bed is built.
    StaticBedRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict);
    /// Derived parameters and expected cost (builds the bed: the time step of heat conduction
    /// follows from its contacts).
    RunPlan plan();
    void execute();

private:
    /// The frozen bed and what follows from it: built once, by plan() or execute().
    struct Bed {
        core::Particles particles;
        double boxLength;
        Transport::Geometry geometry;
        double dt, endTime, averageFrom, seriesInterval;
        long long totalSteps, seriesSteps, vtkSteps;
    };
    void prepare();

    std::filesystem::path caseDir_;
    std::string bedType_;
    long chainLength_, seed_, bins_, threads_;
    double stepsPerTransfer_;
    double diameter_, density_, volumeFraction_, boxLength_, layerThickness_;
    std::optional<double> endTime_;
    double endTransferTimes_;
    std::optional<double> averageFrom_, seriesInterval_;
    double progressInterval_, vtkInterval_;
    std::unique_ptr<Transport> transport_;
    std::optional<RunInputs> inputs_;
    const io::CaseDictionary* dict_;  ///< for messages of prepare(); valid until execute()
    std::optional<Bed> bed_;
};

}  // namespace pendular::run
