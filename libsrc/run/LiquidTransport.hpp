// Liquid side of a run: transfer model, wet/dry layers, booking, flux measurements.
#pragma once

#include <nlohmann/json.hpp>

#include "boundary/FixedLayers.hpp"
#include "measure/AveragingRegion.hpp"
#include "run/TransportBooks.hpp"
#include "run/TransportSample.hpp"
#include "solver/DemSolver.hpp"
#include "transfer/liquid/LiquidModel.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"

namespace pendular::run {

/// Couples a liquid model (transfer::LiquidModel) to a DemSolver run: films start on the
/// imposed linear profile with no bridges; after every DEM step the transfer pass moves liquid,
/// then the layers reset the top films to L_p,0 and dry the bottom layer, booking every reset.
/// Every sample checks the books, films + bridges = initial + injected − removed (physics.md
/// §4), and keeps the largest relative error (maxBalanceError()); a negative film or bridge
/// stops the run there. (Taking stock walks every pair, so it is not done every step.)
/// Samples give
/// q_cond, q_conv, their scaled forms q* = q_y/(−rate ∇_y L/d_p) with rate = γ (shear, Eq. 32),
/// h_c (static model A, Eq. 43) or 1/t_ref (static model C, Eq. 44), and Z_c, Z_b.
class LiquidTransport {
public:
    struct Settings {
        boundary::FixedLayers layers;
        measure::AveragingRegion region;
        double imposedGradient;  ///< ∇_y L = L_p,0 / distance between the layers [m³/m]
        double rateScale;        ///< γ, h_c or 1/t_ref [1/s] in the flux scaling
        double diameter;         ///< d_p [m]
        std::size_t profileBins;
    };

    LiquidTransport(transfer::LiquidModel model, const Settings& settings);

    /// Films on the linear profile between the layers, no bridges; books opened.
    void initialise(solver::DemSolver& dem);
    /// Before a DEM step: the neighbour range for film contact.
    void beforeStep(solver::DemSolver& dem) const;
    /// After a DEM step: transfer, layers, books.
    void afterStep(solver::DemSolver& dem);
    /// Fluxes, coordination and the balance check of the current state. Throws if a film or
    /// bridge went negative.
    TransportSample sample(const solver::DemSolver& dem);

    const transfer::LiquidModel& model() const { return model_; }
    double referenceFilm() const { return referenceFilm_; }
    /// Largest relative balance error of the samples so far.
    double maxBalanceError() const { return maxBalanceError_; }
    double injected() const { return injected_; }
    double removed() const { return removed_; }
    double initialLiquid() const { return initial_; }
    const transfer::LiquidTransfer::Statistics& transferStatistics() const {
        return transfer_.statistics();
    }
    /// Films and bridges of the current state as a JSON object (for summaries).
    nlohmann::json books(const solver::DemSolver& dem) const;

    /// The running books, for checkpoints.
    TransportBooks runningBooks() const {
        return {initial_, injected_, removed_, maxBalanceError_};
    }
    /// Continues from saved books instead of initialise() (restart).
    void restoreBooks(const TransportBooks& b) {
        initial_ = b.initial;
        injected_ = b.injected;
        removed_ = b.removed;
        maxBalanceError_ = b.maxBalanceError;
    }

private:
    double balanceError(const solver::DemSolver& dem) const;

    transfer::LiquidModel model_;
    Settings s_;
    transfer::LiquidTransfer transfer_;
    double referenceFilm_;
    double initial_ = 0.0, injected_ = 0.0, removed_ = 0.0;
    double maxBalanceError_ = 0.0;
};

}  // namespace pendular::run
