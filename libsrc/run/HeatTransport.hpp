// Heat side of a run: conduction model, hot/cold layers, booking, heat flux measurements.
#pragma once

#include <nlohmann/json.hpp>

#include "boundary/FixedLayers.hpp"
#include "measure/AveragingRegion.hpp"
#include "run/TransportBooks.hpp"
#include "run/TransportSample.hpp"
#include "solver/DemSolver.hpp"
#include "transfer/heat/HeatModel.hpp"
#include "transfer/heat/HeatTransfer.hpp"

namespace pendular::run {

/// Couples a heat model (transfer::HeatModel) to a DemSolver run (physics.md §5): temperatures
/// start on the linear profile between the cold bottom (θ = 0) and hot top (θ = 1) layers; after
/// every DEM step conduction moves heat, the layers reset θ and the books are checked:
/// Σ m c_p θ T_ref = initial + injected − removed. Samples give q_cond, q_conv [W/m²], their
/// scaled forms q* = q_y/(−K ∇_y T) (Eq. 30) with ∇_y T = T_ref/(distance between the
/// layers) or the fitted gradient of the binned θ profile, and Z_c.
class HeatTransport {
public:
    struct Settings {
        boundary::FixedLayers layers;
        measure::AveragingRegion region;
        double layerDistance;  ///< distance over which θ goes from 0 to 1 [m]
        std::size_t profileBins;
    };

    HeatTransport(transfer::HeatModel model, const Settings& settings);

    void initialise(solver::DemSolver& dem);
    void afterStep(solver::DemSolver& dem);
    TransportSample sample(const solver::DemSolver& dem) const;

    const transfer::HeatModel& model() const { return model_; }
    double conductivity() const { return conductivity_; }
    double heatCapacity() const { return heatCapacity_; }
    double referenceTemperature() const { return referenceTemperature_; }
    double maxBalanceError() const { return maxBalanceError_; }
    nlohmann::json books(const solver::DemSolver& dem) const;

    /// The running books, for checkpoints.
    TransportBooks runningBooks() const { return {initial_, injected_, removed_, maxBalanceError_}; }
    /// Continues from saved books instead of initialise() (restart).
    void restoreBooks(const TransportBooks& b) {
        initial_ = b.initial;
        injected_ = b.injected;
        removed_ = b.removed;
        maxBalanceError_ = b.maxBalanceError;
    }

private:
    double balanceError(const solver::DemSolver& dem) const;

    transfer::HeatModel model_;
    Settings s_;
    transfer::HeatTransfer transfer_;
    double conductivity_ = 0.0, heatCapacity_ = 1.0, referenceTemperature_ = 1.0;
    double initial_ = 0.0, injected_ = 0.0, removed_ = 0.0;
    double maxBalanceError_ = 0.0;
};

}  // namespace pendular::run
