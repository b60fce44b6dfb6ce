// DEM time stepping: velocity Verlet, neighbour list upkeep and the contact pair loop.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "contact/ContactModelRegistry.hpp"
#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "measure/Diagnostics.hpp"
#include "neighbour/NearPairs.hpp"
#include "neighbour/VerletList.hpp"
#include "solver/BridgePass.hpp"
#include "solver/ContactBatch.hpp"
#include "solver/InnerList.hpp"
#include "solver/NearPairCollector.hpp"
#include "solver/RowBlocks.hpp"

namespace pendular::solver {

/// What the pair loop accumulates on request (measurement steps only).
struct PairStatistics {
    /// Σ_pairs r_ij ⊗ f_ij [N m], r_ij = x_i − x_j (minimum image), f_ij the force on i (Eq. 27).
    Mat3 virial = Mat3::Zero();
    /// Pairs with δ > 0.
    std::size_t contacts = 0;
    /// Largest overlap δ [m].
    double maxOverlap = 0.0;
    /// Σ of the capillary forces F_cap of the bridges that act [N] (BridgePass; 0 without).
    double capillaryForce = 0.0;
    /// Bridges whose forces act (BridgePass; 0 without bridge forces).
    std::size_t forceBridges = 0;
};

/// Wall time [s] spent in the parts of step() since construction or resetTimings(), for
/// profiling (docs/performance.md).
struct StepTimings {
    double motion = 0.0;      ///< half kick, drift, wrap, prediction, rebuild test
    double neighbours = 0.0;  ///< spatial sorting and list builds (incl. history carry)
    double pairs = 0.0;       ///< the pair loop, the force reduction and the second half kick
};

/// Settings of the time integration.
struct DemSettings {
    double timeStep;        ///< Δt [s]
    double skin;            ///< Verlet skin [m]
    int sortInterval = 20;  ///< spatial sort every this many list builds (0: never)
    /// OpenMP threads of a step (run.threads). The neighbour list and the transfer passes on
    /// it use the same count.
    int threads = 1;
    /// A system of N particles uses at most N / minParticlesPerThread threads (at least one):
    /// below that the fork, join and barriers of a step cost more than they save.
    int minParticlesPerThread = 256;
    /// A system of at least this many particles prefetches in the pair loop what a pair will
    /// read and write a few pairs ahead. Below that its arrays stay in the caches and the
    /// prefetch instructions only cost time (docs/performance.md, "Prefetching").
    std::size_t minParticlesToPrefetch = 30000;
    /// Skin [m] of the inner list: the pair loop screens only the listed pairs within
    /// r_i + r_j + range + innerSkin, re-selected from the Verlet list whenever particles could
    /// have come closer than that (the list's test with innerSkin); 0 or >= skin: every pair.
    double innerSkin = 0.0;
};

/// Owns the particles, the Lees–Edwards box, the contact model and the Verlet list, and
/// advances them by velocity Verlet (docs/physics.md §1): half kick, drift, wrap, forces, half
/// kick; rotation likewise with I = (2/5) m r². The pair loop is a half list with Newton's third
/// law and no virtual call. Particles may be reordered at list builds (spatial sorting); refer to
/// them by id, not by index.
///
/// A step is one fused motion pass, then the force passes (ForcePasses, composed at compile
/// time: ContactPass, BridgePass::Rows, BodyForcePass) over batches of listed pairs, then the
/// second half kick of each row once every pass is done with it (fused into the pair loop for
/// speed). Built from PairScreening (which pairs touch), ContactBatch (the contact law in SIMD
/// lanes), InnerList (fewer pairs screened), RowBlocks (threads without races) and
/// NearPairCollector (pairs for the liquid and heat passes). How a step is organised, and why:
/// docs/performance.md, "Solver".
///
/// State for a bit-identical continuation (checkpoint/restart): the particles (all arrays,
/// including force and torque, which the first half kick uses), box().offset(), time(),
/// stepCount(), interactionRange(), frozenState(), statistics() and statisticsRequested(),
/// and neighbours().exportState(). Everything else is derived. A run is bit-identical to itself
/// for a fixed thread count, and differs between thread counts only by the order of the force
/// sums.
///
/// Model is a std::variant of contact laws (contact::ContactLaw), visited once per step:
/// DemSolver, of contact::ContactModel, is the solver of every run; a test may run laws of its
/// own through BasicDemSolver (its definitions are in DemSolverImpl.hpp).
template <class Model>
class BasicDemSolver {
public:
    BasicDemSolver(core::Particles particles, core::LeesEdwardsBox box, Model contactModel,
                   const DemSettings& settings);

    /// Advances one step Δt.
    void step();
    /// Computes forces for the current state without moving (e.g. before the first step), with
    /// the velocities as they are.
    void computeForces(PairStatistics* stats = nullptr);
    /// Frozen bed flags for checkpoints: frozen, and whether its one force evaluation is done.
    struct FrozenState {
        bool frozen = false;
        bool forcesDone = false;
    };
    /// Stops integrating motion: particles stay where they are (frozen/static beds); the
    /// contacts are evaluated once.
    void setFrozen(bool frozen) { frozen_ = {frozen, false}; }
    FrozenState frozenState() const { return frozen_; }
    void setFrozenState(FrozenState s) { frozen_ = s; }

    /// OpenMP threads of a step (see DemSettings::threads), >= 1.
    void setThreads(int threads);
    /// Threads the next step will use (DemSettings::threads, fewer for a small system).
    int threadCount() const;
    /// DemSettings::innerSkin [m], >= 0 (the run's results do not depend on it).
    void setInnerSkin(double innerSkin);
    /// Selections of inner pairs so far (0 when the inner list is off).
    std::size_t innerSelectionCount() const { return inner_.selectionCount(); }

    /// Ensures the list is valid for the current positions; rebuilds (and sorts) when needed.
    void updateNeighbours();
    /// Largest surface separation s_c at which pairs interact (0 dry; film or bridge range).
    void setInteractionRange(double range) { range_ = range; }
    double interactionRange() const { return range_; }
    /// Whether the pair loop also lists the pairs within interactionRange() of contact (for
    /// the liquid pass, which then need not screen every listed pair again; off by default).
    void setNearPairsWanted(bool wanted) { near_.setWanted(wanted); }
    /// The liquid bridge forces of the pair loop (none by default). Laws other than none make
    /// the pair loop list its near pairs (setNearPairsWanted), among which it finds the bridges.
    void setBridgeForces(const BridgePass& bridge);
    const BridgePass& bridgeForces() const { return bridge_; }
    /// A uniform acceleration g on every particle, f_i += m_i g (gravity; BodyForcePass); zero
    /// by default. Not part of a checkpoint: the caller sets it again on a restart.
    void setBodyAcceleration(const Vec3& g) { bodyAcceleration_ = g; }
    const Vec3& bodyAcceleration() const { return bodyAcceleration_; }
    /// The pairs the last force evaluation found within the interaction range, and the held
    /// pairs, with their squared distances, if wanted and still current: evaluated at this
    /// step's positions (stepCount() unchanged since), with the current list and
    /// interactionRange(). Otherwise std::nullopt (e.g. frozen beds after their one
    /// evaluation, or the step after setInteractionRange()).
    std::optional<neighbour::NearPairs> nearPairs() const;
    /// One byte per listed pair: 1 for a held pair, which the pair loop screens and lists among
    /// its near pairs however far apart (a liquid bridge stretched beyond the interaction
    /// range, a contact of the last transfer step). Whenever the list changes (a rebuild, an
    /// import) the flags are set again from the pairs' history
    /// (PairHistory::carriesTransferState()); in between, the liquid transfer pass sets them
    /// for the pairs it looked at (transfer::LiquidTransfer::apply), so that the near pairs
    /// are all it needs to look at in the next step. Flags set on pairs that carry nothing only
    /// cost time.
    std::span<std::uint8_t> heldPairs() {
        syncHeld();
        return held_;
    }

    core::Particles& particles() { return particles_; }
    const core::Particles& particles() const { return particles_; }
    core::LeesEdwardsBox& box() { return box_; }
    const core::LeesEdwardsBox& box() const { return box_; }
    const Model& contactModel() const { return contact_; }
    neighbour::VerletList& neighbours() { return list_; }
    const neighbour::VerletList& neighbours() const { return list_; }

    double time() const { return time_; }
    void setTime(double t) { time_ = t; }
    std::int64_t stepCount() const { return steps_; }
    void setStepCount(std::int64_t s) { steps_ = s; }
    double timeStep() const { return settings_.timeStep; }
    /// Accumulated shear strain γ t.
    double strain() const { return box_.shearRate() * time_; }

    /// Whether a position or velocity became NaN or infinite in the motion of a step (seen
    /// where the wrap into the box is tested, at no cost to the normal step). The state is then
    /// lost: that step stopped after the motion (no list build, no forces), and the caller must
    /// stop (run::DivergenceGuard); further steps are not meaningful.
    bool nonFinite() const { return nonFinite_; }

    /// Statistics of the last force evaluation that asked for them.
    const PairStatistics& statistics() const { return stats_; }
    /// Request statistics at the next step().
    void requestStatistics() { wantStats_ = true; }
    /// Whether the next step() computes statistics (for checkpoints).
    bool statisticsRequested() const { return wantStats_; }
    /// Restores the statistics of the last evaluation (for checkpoints).
    void setStatistics(const PairStatistics& s) { stats_ = s; }

    /// Where step() spent its time (not state: not part of a checkpoint).
    const StepTimings& timings() const { return timings_; }
    void resetTimings() { timings_ = StepTimings{}; }

    /// Σ ½ m v² + ½ I w² [J] (measure::Diagnostics).
    double kineticEnergy() const { return measure::Diagnostics::kineticEnergy(particles_); }
    /// Elastic energy in the normal and tangential springs of the contact model [J]
    /// (½ k_n δ² + ½ k_t |u_t|² for the linear spring).
    double elasticEnergy() const {
        return std::visit(
            [&](const auto& model) {
                return measure::Diagnostics::elasticEnergy(particles_, box_, list_, model);
            },
            contact_);
    }
    /// Total linear momentum [kg m/s].
    Vec3 momentum() const { return measure::Diagnostics::momentum(particles_); }
    /// Total angular momentum about the origin, Σ (x × m v + I w) [kg m²/s] (non-periodic use).
    Vec3 angularMomentum() const { return measure::Diagnostics::angularMomentum(particles_); }

private:
    /// Sorts (every sortInterval builds) and rebuilds the list; keeps vPred_/wPred_ aligned.
    void rebuildNeighbours();
    /// First half kick, drift, wrap, prediction of the end-of-step velocities and zeroing of
    /// forces in one pass over particles [i0, i1); returns their max |a_i|² for the list's
    /// rebuild test and sets maxInner to that of the inner list's. Called by each thread for
    /// its block.
    /// nonFinite to 1 if a position or velocity of the block became NaN or infinite.
    double moveBlock(std::size_t i0, std::size_t i1, double& maxInner, std::uint8_t& nonFinite);
    /// Sums the per-thread statistics in thread order.
    void combineStatistics(PairStatistics* stats, int threads) const;
    /// Forces without moving: prediction = current velocities.
    void evaluateForces(PairStatistics* stats);
    /// The pair loop on the predicted velocities; with Kick the second half kick follows.
    template <bool Kick>
    void pairLoop(PairStatistics* stats, int threads);
    /// One thread's block of rows of the pair loop: the force passes with the contact law `law`
    /// (a kernel of contact::ContactLane) and, with Kick, the second half kick of each row they
    /// are done with; then its share of the buffer reduction (a barrier inside when threads > 1:
    /// call from within the parallel region). With Near, also the thread's near pairs. With
    /// select, the thread first selects its inner pairs.
    template <bool Stats, bool Kick, bool Near, class Kernel>
    void pairRows(const Kernel& law, int tid, int threads, bool select);
    /// pairRows for the run-time choice of contact model, statistics and near pairs.
    template <bool Kick>
    void pairRowsFor(bool stats, int tid, int threads, bool select);
    /// After a pair loop whose threads selected the inner pairs.
    void innerSelected();
    /// Re-derives what is kept aligned with the list (contact flags, thread blocks, per-thread
    /// batches) when the list or the thread count changed.
    void syncWithList(int threads);
    /// Re-derives the held flags from the history when the list changed since they were set.
    void syncHeld();

    core::Particles particles_;
    core::LeesEdwardsBox box_;
    Model contact_;
    BridgePass bridge_;
    Vec3 bodyAcceleration_ = Vec3::Zero();
    neighbour::VerletList list_;
    DemSettings settings_;
    double time_ = 0.0;
    double range_ = 0.0;
    std::int64_t steps_ = 0;
    FrozenState frozen_;
    bool wantStats_ = false;
    PairStatistics stats_;
    StepTimings timings_;
    std::vector<Vec3> vPred_, wPred_;  // predicted end-of-step velocities seen by the pair loop
    // Copy of PairHistory::touched, one byte per pair: non-contacts are screened without
    // reading their 64-byte history.
    std::vector<std::uint8_t> touched_;
    // heldPairs(), and the list revision it was derived for.
    std::vector<std::uint8_t> held_;
    std::uint64_t heldRevision_ = ~std::uint64_t{0};
    RowBlocks blocks_;
    InnerList inner_;
    NearPairCollector near_;
    // Per thread: statistics, max |a_i|² of its block of the motion pass, the batch of touching
    // pairs and their slots in the list.
    std::vector<PairStatistics> threadStats_;
    std::vector<double> threadMax_;
    std::vector<std::uint8_t> threadNonFinite_;
    bool nonFinite_ = false;
    std::vector<ContactBatch> batches_;
    std::vector<std::vector<std::uint32_t>> batchSlots_;
};

extern template class BasicDemSolver<contact::ContactModel>;

/// The solver of pendular's runs, over the registered contact laws.
using DemSolver = BasicDemSolver<contact::ContactModel>;

}  // namespace pendular::solver
