// The per-step heat conduction pass over the neighbour list (docs/physics.md §5).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/BlockOutput.hpp"
#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "neighbour/NearPairs.hpp"
#include "neighbour/VerletList.hpp"
#include "transfer/PassThreads.hpp"
#include "transfer/TransferHost.hpp"
#include "transfer/heat/HeatModel.hpp"

namespace pendular::transfer {

/// Advances the dimensionless temperatures θ (Particles::temperature()) by one step Δt, after
/// the contact forces of the step. For every listed pair with δ = r_i + r_j − |x_i − x_j| > 0
/// (minimum Lees–Edwards image) heat flows as Q_i = C K δ (θ_j − θ_i) T_ref, Q_j = −Q_i, and
/// m_i c_p T_ref dθ_i/dt = Σ_j Q_i (Eqs. 24–25).
///
/// Integrated like liquid model A (LiquidTransfer): contact graph frozen over the step,
/// n_sub = max(1, ceil(Δt λ_max / 0.5)) sub-steps (SspRk2) with λ_max = max_i Σ_j C K δ_ij/(m_i
/// c_p) [1/s], each an SSP-RK2 (Heun) step, so temperatures stay within the range of their inputs
/// and Σ_i m_i c_p θ_i T_ref is conserved to round-off (pair exchanges are antisymmetric).
///
/// The contacts are found among all listed pairs, or among the pairs near contact if the caller
/// passes them (neighbour::NearPairs from the force loop, solver::DemSolver::nearPairs(); any
/// range >= 0 covers every contact): the same result, bit for bit. Finding them runs on
/// list.threads() OpenMP threads (one per PassThreads::minPairsPerThread candidates); the exchange
/// is one serial pass per stage in list order, so the result does not depend on the thread count.
///
/// rates()[k] is the heat [W] that pair k of the list delivered to its lower-index particle i
/// over the step (energy actually moved / Δt); the higher-index particle received −rates()[k].
/// The array is owned here, not in PairHistory, so that liquid and heat can run together; it is
/// aligned with the list of the last apply() and resized to pairCount() at every step.
///
/// Hosts (TransferHost.hpp): pendular runs the pass on its box (BoxHost) over the VerletList;
/// another host hands its entries (scalar θ, mass) and pair slots, and rates() is then aligned
/// with those slots. A host with ghost entries lists every pair of each particle it owns; the
/// pass refreshes the ghosts' stage-1 temperatures and their temperatures after every sub-step
/// (Host::refreshGhosts), and λ_max, so n_sub, is the largest over the ranks (Host::globalMax).
class HeatTransfer {
public:
    /// One step Δt [s] of a concrete model for any host: θ is particles.scalar, masses
    /// particles.mass; near (pendular's) holds slots of pairs. Defined in HeatTransferImpl.hpp,
    /// which a host's source includes to instantiate it.
    template <class Model, TransferHostType Host>
    void apply(const Model& model, const Host& host, TransferParticles particles, PairSlots pairs,
               double dt, const neighbour::NearPairs* near = nullptr);
    /// The same for whichever model the variant holds (one std::visit per step).
    template <TransferHostType Host>
    void apply(const HeatModel& model, const Host& host, TransferParticles particles,
               PairSlots pairs, double dt, const neighbour::NearPairs* near = nullptr);

    /// One step Δt [s] of a concrete model.
    template <class Model>
    void apply(const Model& model, core::Particles& particles, const core::LeesEdwardsBox& box,
               const neighbour::VerletList& list, double dt,
               const neighbour::NearPairs* near = nullptr);

    /// One step Δt [s] of whichever model the variant holds (one std::visit per step).
    void apply(const HeatModel& model, core::Particles& particles, const core::LeesEdwardsBox& box,
               const neighbour::VerletList& list, double dt,
               const neighbour::NearPairs* near = nullptr);

    /// Q_i [W] per pair of the list (see the class comment).
    std::span<const double> rates() const { return rates_; }
    /// Sub-steps used by the last apply() (0: no contact).
    int subSteps() const { return subSteps_; }
    /// Candidate pairs per thread of the contact search (PassThreads; default 5 000).
    void setMinPairsPerThread(std::size_t pairs) { passThreads_.minPairsPerThread = pairs; }

    /// Σ_i m_i c_p θ_i T_ref [J] of the particles (compensated sum).
    static double thermalEnergy(const core::Particles& particles, double heatCapacity,
                                double referenceTemperature);

private:
    struct ActivePair {
        std::uint32_t pair, i, j;
        double conductance;  // C K δ [W/K]
    };

    std::vector<double> rates_;
    int subSteps_ = 0;
    PassThreads passThreads_;
    core::BlockOutput<ActivePair> active_;  // touching pairs, in list order
    std::vector<double> stage_, q1_, moved_, diagonal_;
};

extern template void HeatTransfer::apply(const NoHeat&, core::Particles&,
                                         const core::LeesEdwardsBox&, const neighbour::VerletList&,
                                         double, const neighbour::NearPairs*);
extern template void HeatTransfer::apply(const HeatConduction&, core::Particles&,
                                         const core::LeesEdwardsBox&, const neighbour::VerletList&,
                                         double, const neighbour::NearPairs*);

}  // namespace pendular::transfer
