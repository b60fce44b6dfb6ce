// What a run transports (liquid, heat): one interface for the shear and static-bed drivers.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "boundary/FixedLayers.hpp"
#include "io/CaseDictionary.hpp"
#include "measure/AveragingRegion.hpp"
#include "measure/SizeClasses.hpp"
#include "run/BridgeForceInput.hpp"
#include "run/RunPlan.hpp"
#include "run/TransportBooks.hpp"
#include "run/TransportSample.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {

/// The transported scalar of a run (liquid: LiquidTransport; heat: HeatTransport): its model,
/// its held layers, its books and its measurements. ShearFlowRun and StaticBedRun hold one and
/// never ask which it is; a new scalar (a solute, a second liquid) is one more derived class
/// and its row in TransportRegistry. Virtual calls happen once per step or sample, never per
/// pair: the pair loops stay inside the model-specific passes (transfer::LiquidTransfer,
/// transfer::HeatTransfer).
///
/// Life of a transport: built from the case by its registry factory (reads and validates its
/// keys; nothing else), then start() (fresh run) or resume() (restart) once the bed is built,
/// then per step beforeStep(), the DEM step, afterStep(), and sample() at the output steps; at
/// the end summarise(). The books are checked, total = initial + injected − removed
/// (docs/physics.md §4, §5); the largest relative error is maxBalanceError().
class Transport {
public:
    /// What the run tells a transport when the case is read.
    struct Context {
        double shearRate = 0.0;  ///< γ [1/s]; 0 for a frozen bed (time scales from their keys)
        double diameter = 0.0;   ///< d_p [m]
        double density = 0.0;    ///< ρ_p [kg/m³]
        double stiffness = 0.0;  ///< k_n of the case [N/m] (0 for a frozen bed)
    };
    /// Where the quantity is held and measured, known once the bed is built.
    struct Geometry {
        boundary::FixedLayers layers;     ///< held top (wet, hot) and bottom (dry, cold) layers
        measure::AveragingRegion region;  ///< where fluxes and coordination are averaged
        double layerDistance = 0.0;       ///< distance between the held values [m]
        std::size_t profileBins = 0;      ///< bins of the profile the fitted gradient comes from

        /// A box of height H [m] with layers of thickness ℓ [m] at its bottom and top, held at
        /// y < ℓ and y >= H − ℓ; the region between them, ℓ <= y < H − ℓ (shear flow, a random
        /// static bed).
        static Geometry betweenLayers(double boxLength, double layerThickness,
                                      std::size_t profileBins);
    };
    /// The words and units of the quantity in the series and the summary.
    struct Quantity {
        std::string_view name;          ///< "liquid": case section, checkpoint group, summary block
        std::string_view fluxUnit;      ///< unit of q_cond, q_conv ("m/s", "W/m^2")
        std::string_view gradientUnit;  ///< unit of the fitted gradient ("m^3/m", "K/m")
    };

    /// Per-size-class values of one sample of a polydisperse bed (docs/physics.md §15).
    struct ClassSample {
        measure::SizeClasses::Sample base;  ///< N_a, Z_c,a, Z_b,a, q_cond,ab,y (this quantity's)
        /// The quantity's per-class means, by name (liquid: `liquid` ⟨L_i⟩/L_p,0 and
        /// `filmThickness` ⟨h_i⟩/h_0; heat: `temperature` ⟨θ_i⟩).
        std::vector<std::pair<std::string, std::vector<double>>> contents;
    };

    virtual ~Transport() = default;
    Transport(const Transport&) = delete;
    Transport& operator=(const Transport&) = delete;

    virtual Quantity quantity() const = 0;
    /// The registered name of the model (`C`, `conduction`, `none`).
    virtual std::string_view modelName() const = 0;
    /// L_p,0 [m³] that the VTK snapshots scale the films by; 0 when there is no liquid.
    virtual double referenceFilm() const { return 0.0; }
    /// Whether the quantity's bridges exert forces in the pair loop (liquid bridge forces).
    virtual bool bridgeForces() const { return false; }

    /// Refuses (io::InputError) forces of the quantity's bridges that the step does not
    /// resolve (docs/physics.md §11; BridgeForceInput::checkResolved). None by default.
    virtual void checkResolved(const io::CaseDictionary&, const BridgeForceInput::Step&) const {}
    /// The keys that set the forces of the quantity's bridges, for the message of a run that
    /// diverged ("" without such forces).
    virtual std::string forceKeys() const { return {}; }

    /// Fresh run: contents on the linear profile between the layers, books opened.
    void start(solver::DemSolver& dem, const Geometry& geometry);
    /// Restart: the books of the checkpoint; the contents are in the restored solver.
    void resume(const Geometry& geometry, const TransportBooks& books);

    /// Before a DEM step (e.g. the neighbour range the model reaches).
    virtual void beforeStep(solver::DemSolver& dem);
    /// After a DEM step: the transfer pass, the layers, the books.
    virtual void afterStep(solver::DemSolver& dem) = 0;
    /// Fluxes, scaled fluxes, coordination and the balance check of the current state.
    virtual TransportSample sample(const solver::DemSolver& dem) = 0;

    /// The per-class measurements of the current state, with this quantity's pair rates
    /// (SizeClasses::measure) and its contents; out's buffers are reused. The base class
    /// measures with no rates and no contents.
    virtual void sampleClasses(const solver::DemSolver& dem, measure::SizeClasses& classes,
                               ClassSample& out) const;

    /// Derived parameters for --dry-run (RunPlan entries).
    virtual void describe(RunPlan& plan) const = 0;
    /// Refuses (io::InputError naming the key) a time step dt [s] at which one pair's exchange
    /// would need more sub-steps than the transfer pass allows
    /// (transfer::SspRk2::maxPairRatePerStep); called once dt is known, before any file.
    virtual void checkTimeStep(const io::CaseDictionary&, double) const {}
    /// The time scale of the transfer in a frozen bed [s], from which a static bed takes its
    /// time step: t_ref (liquid), the fastest thermal relaxation (heat).
    virtual double transferTime(const solver::DemSolver& frozenBed) const = 0;
    /// q* of the steady flux through an ordered chain of the given length in closed form
    /// (docs/physics.md §8, Eqs. 45, 47), where the model has one.
    virtual std::optional<double> chainFlux(double chainLength) const;

    /// Largest relative balance error of the run so far.
    double maxBalanceError() const { return books_.maxBalanceError; }
    /// The running books, for checkpoints.
    const TransportBooks& runningBooks() const { return books_; }
    /// The entries of summary.json: <name>BalanceRelError, the books of the current state as
    /// <name>, and the model's own (coefficients, scales).
    void summarise(nlohmann::json& summary, const solver::DemSolver& dem) const;

protected:
    Transport() = default;
    /// Throws std::logic_error before start() or resume().
    const Geometry& geometry() const;
    /// Puts the contents on the profile and opens the books (start()).
    virtual void initialise(solver::DemSolver& dem) = 0;
    /// What the current state holds, for the books block of the summary.
    virtual void addStock(nlohmann::json& books, const solver::DemSolver& dem) const = 0;
    /// The model's entries of the summary.
    virtual void addModelSummary(nlohmann::json& summary) const = 0;
    /// Relative balance error |total − (initial + injected − removed)| / scale.
    double balanceError(double total, double scale) const;
    /// Scaled fluxes q* = q_y / scale of the imposed and of the fitted gradient (0 when the
    /// scale is: no transport to scale with), and the coordination of the region.
    void finishSample(TransportSample& t, const solver::DemSolver& dem, double imposedScale,
                      double fittedScale) const;

    TransportBooks books_;

private:
    std::optional<Geometry> geometry_;
};

}  // namespace pendular::run
