// Heat side of a run: conduction model, hot/cold layers, booking, heat flux measurements.
#pragma once

#include <memory>
#include <string_view>

#include "io/CaseDictionary.hpp"
#include "run/Transport.hpp"
#include "transfer/heat/HeatModel.hpp"
#include "transfer/heat/HeatTransfer.hpp"

namespace pendular::run {

/// The heat of a run (docs/physics.md §5): a transfer::HeatModel conducts it through the bed.
/// Temperatures start on the linear profile between the cold bottom (θ = 0) and hot top (θ = 1)
/// layers; after every DEM step conduction moves heat, the layers reset θ and the books are
/// checked: Σ m c_p θ T_ref = initial + injected − removed. Samples give q_cond, q_conv
/// [W/m²], their scaled forms q* = q_y/(−K ∇_y T) (Eq. 30) with ∇_y T = T_ref/(layer distance)
/// or the fitted gradient of the binned θ profile, and Z_c.
///
/// Case keys: heat.model and the model's keys (transfer::HeatModelRegistry); with shear, heat.Pe
/// is reported in the summary.
class HeatTransport final : public Transport {
public:
    static constexpr std::string_view kind = "heat";

    /// Factory of TransportRegistry: reads heat.model and the model's keys.
    static std::unique_ptr<HeatTransport> read(const io::CaseDictionary& dict,
                                               const Context& context);

    HeatTransport(transfer::HeatModel model, const Context& context, double peclet);

    Quantity quantity() const override { return {kind, "W/m^2", "K/m"}; }
    std::string_view modelName() const override;
    const transfer::HeatModel& model() const { return model_; }
    double conductivity() const { return conductivity_; }

    void afterStep(solver::DemSolver& dem) override;
    TransportSample sample(const solver::DemSolver& dem) override;

    /// Per class: Z_c, the heat flux of its pairings, `temperature` ⟨θ_i⟩.
    void sampleClasses(const solver::DemSolver& dem, measure::SizeClasses& classes,
                       ClassSample& out) const override;
    void describe(RunPlan& plan) const override;
    /// Shear runs: the fastest pair, C K δ/(m c_p) of two spheres of d_p at the overlap
    /// δ = d_p/2 (more than any contact the law describes). A static bed's step resolves its
    /// actual contacts (transferTime), so it is not checked.
    void checkTimeStep(const io::CaseDictionary& dict, double dt) const override;
    /// The fastest relaxation time of a particle, min_i m c_p / Σ_j C K δ_ij [s], of the
    /// contacts of the frozen bed (a bed of equal spheres); throws if no particle touches.
    double transferTime(const solver::DemSolver& frozenBed) const override;

private:
    void initialise(solver::DemSolver& dem) override;
    void addStock(nlohmann::json& books, const solver::DemSolver& dem) const override;
    void addModelSummary(nlohmann::json& summary) const override;
    double balanceError(const solver::DemSolver& dem) const;

    transfer::HeatModel model_;
    Context context_;
    double peclet_;  ///< heat.Pe as given (0 if not), for the summary
    double conductivity_ = 0.0, heatCapacity_ = 1.0, referenceTemperature_ = 1.0;
    transfer::HeatTransfer transfer_;
};

}  // namespace pendular::run
