// Liquid side of a run: transfer model, wet/dry layers, booking, flux measurements.
#pragma once

#include <memory>
#include <string_view>

#include "io/CaseDictionary.hpp"
#include "run/BridgeForceInput.hpp"
#include "run/Transport.hpp"
#include "transfer/liquid/LiquidModel.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"

namespace pendular::run {

/// The liquid of a run (docs/physics.md §4): a transfer::LiquidModel moves it through the bed.
/// Films start on the imposed linear profile with no bridges; after every DEM step the transfer
/// pass moves liquid, then the layers reset the top films to L_p,0 and dry the bottom layer,
/// booking every reset. In a polydisperse bed (docs/physics.md §15) every sphere's held film is
/// one of thickness h_0 = ε d_p/2 (d_p the number mean): L_i,0 = L_p,0 (d_i/d_p)²
/// (boundary::FixedLayers::HeldFilm), its start on the profile likewise, and the imposed
/// gradient that of the mean held film, ⟨L_i,0⟩/(H − 2ℓ) = L_p,0 ⟨(d_i/d_p)²⟩/(H − 2ℓ). Every
/// sample checks the books, films + bridges = initial + injected − removed, and keeps the largest
/// relative error; a negative film or bridge stops the run there. (Taking stock walks every pair,
/// so it is not done every step.) Samples give q_cond, q_conv, their scaled forms q* = q_y/(−rate
/// ∇_y L/d_p) with ∇_y L = L_p,0 / layer distance and rate = γ (shear, Eq. 32) or 1/t_ref (a frozen
/// bed; model A h_c = 1/t_ref, Eq. 43; C Eq. 44), the fitted-gradient forms, and Z_c, Z_b.
///
/// The bridge forces of the case (BridgeForceInput) act in the pair loop of a sheared bed.
///
/// Case keys: liquid.model and the model's keys (transfer::LiquidModelRegistry), the bridge
/// force keys (BridgeForceInput); a frozen bed
/// (Context::shearRate = 0) also needs liquid.referenceTime t_ref [s] (> 0). Coefficients of the
/// other liquid models may stay in the case (sweeps switch models).
class LiquidTransport final : public Transport {
public:
    static constexpr std::string_view kind = "liquid";

    /// Factory of TransportRegistry: reads liquid.model, the model's keys and (frozen bed)
    /// liquid.referenceTime.
    static std::unique_ptr<LiquidTransport> read(const io::CaseDictionary& dict,
                                                 const Context& context);

    LiquidTransport(transfer::LiquidModel model, const Context& context, double referenceTime,
                    double gamma, double epsilon, BridgeForceInput bridgeForces = {});

    Quantity quantity() const override { return {kind, "m/s", "m^3/m"}; }
    std::string_view modelName() const override;
    double referenceFilm() const override { return referenceFilm_; }
    bool bridgeForces() const override { return !frozen() && bridgeForces_.pass.active(); }
    const transfer::LiquidModel& model() const { return model_; }
    void checkResolved(const io::CaseDictionary& dict,
                       const BridgeForceInput::Step& step) const override {
        if (!frozen()) bridgeForces_.checkResolved(dict, step);
    }
    std::string forceKeys() const override {
        return bridgeForces() ? bridgeForces_.forceKeys() : std::string();
    }

    void beforeStep(solver::DemSolver& dem) override;
    void afterStep(solver::DemSolver& dem) override;
    TransportSample sample(const solver::DemSolver& dem) override;

    /// Per class: Z_c, Z_b, the flux of its pairings, `liquid` ⟨L_i⟩/L_p,0 and `filmThickness`
    /// ⟨L_i/L_i,0⟩ = ⟨h_i⟩/h_0 (films only).
    void sampleClasses(const solver::DemSolver& dem, measure::SizeClasses& classes,
                       ClassSample& out) const override;
    void describe(RunPlan& plan) const override;
    void checkTimeStep(const io::CaseDictionary& dict, double dt) const override;
    /// The check of checkTimeStep for a model and a step dt [s], for any run that applies a
    /// transfer::LiquidModel: the fastest pair rate, h_c (model A) or 2 c_f/t_ref (a bridge of
    /// model C), times dt must be at most transfer::SspRk2::maxPairRatePerStep. The message
    /// names liquid.fillingRate when c_f > 1, else the key of t_ref: liquid.Gamma in a shear
    /// case, or liquid.referenceTime(OverContactTime).
    static void checkTransferStep(const io::CaseDictionary& dict,
                                  const transfer::LiquidModel& model, double dt);
    /// t_ref [s] (liquid.referenceTime).
    double transferTime(const solver::DemSolver& frozenBed) const override;
    std::optional<double> chainFlux(double chainLength) const override;

    const transfer::LiquidTransfer::Statistics& transferStatistics() const {
        return transfer_.statistics();
    }

private:
    void initialise(solver::DemSolver& dem) override;
    void addStock(nlohmann::json& books, const solver::DemSolver& dem) const override;
    void addModelSummary(nlohmann::json& summary) const override;
    double balanceError(const solver::DemSolver& dem) const;
    /// The held film of the wet layer: L_p,0 on a sphere of diameter d_p.
    boundary::FixedLayers::HeldFilm heldFilm() const {
        return {referenceFilm_, 0.5 * context_.diameter};
    }
    /// ⟨(d_i/d_p)²⟩ over the bed (1 exactly for equal spheres of d_p).
    double meanHeldFilmRatio(const core::Particles& p) const;
    bool frozen() const { return context_.shearRate == 0.0; }

    transfer::LiquidModel model_;
    Context context_;
    BridgeForceInput bridgeForces_;  ///< applied by the pair loop of a sheared bed
    double referenceTime_;           ///< t_ref [s] of a frozen bed (0 when sheared)
    double gamma_;                   ///< liquid.Gamma as given (0 if not), for the summary
    double epsilon_;                 ///< liquid.epsilon as given (0 if not), for the summary
    double referenceFilm_;
    double rateScale_;  ///< γ or 1/t_ref [1/s]
    transfer::LiquidTransfer transfer_;
    mutable std::vector<double> classValues_;  // per particle, for sampleClasses
};

}  // namespace pendular::run
