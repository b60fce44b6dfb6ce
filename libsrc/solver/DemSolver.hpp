// DEM time stepping: velocity Verlet, neighbour list upkeep and the contact pair loop.
#pragma once

#include <cstdint>
#include <optional>

#include "contact/LinearSpringDashpot.hpp"
#include "core/BlockOutput.hpp"
#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "neighbour/NearPairs.hpp"
#include "neighbour/VerletList.hpp"
#include "solver/ContactBatch.hpp"

namespace pendular::solver {

/// What the pair loop accumulates on request (measurement steps only).
struct PairStatistics {
    /// Σ_pairs r_ij ⊗ f_ij [N m], r_ij = x_i − x_j (minimum image), f_ij the force on i (Eq. 27).
    Mat3 virial = Mat3::Zero();
    /// Pairs with δ > 0.
    std::size_t contacts = 0;
    /// Largest overlap δ [m].
    double maxOverlap = 0.0;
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
/// advances them by velocity Verlet (physics.md §1): half kick, drift, wrap, forces, half kick;
/// rotation likewise with I = (2/5) m r². The pair loop is a half list with Newton's third law
/// and no virtual call. Particles may be reordered at list builds (spatial sorting); refer to
/// them by id, not by index.
///
/// Speed (docs/performance.md): one fused pass per step does the first half kick, the drift,
/// the wrap, the velocity prediction, the zeroing of forces and the rebuild test; the second
/// half kick is done as soon as a particle's force is complete. The pair loop takes the list
/// in batches of 128 consecutive pairs: it screens them without a branch on contact (a byte
/// per pair mirrors PairHistory::touched, so non-touching pairs never read their history),
/// evaluates the touching ones in SIMD lanes (ContactBatch, the equations of
/// LinearSpringDashpot) and adds the forces in list order, each row's own pairs summed in one
/// running sum whatever the batches. With DemSettings::innerSkin it screens only the listed
/// pairs within r_i + r_j + range + innerSkin, selected again from the list whenever the
/// list's rebuild test with innerSkin fails (2 max|a_i| + γ r_cut (t − t_s) > innerSkin, a_i
/// the displacement since the selection at t_s), so no other pair can touch or come within
/// range meanwhile: the same contacts in the same order, hence the same run bit for bit, with
/// about 30 % (φ = 0.64) to 55 % (φ = 0.5) fewer pairs screened per step at 0.03 d_p. In
/// large systems (DemSettings::minParticlesToPrefetch) the screening also prefetches what the
/// pair 64 places ahead will read and write. With T > 1 threads (one parallel region per step)
/// the rows of the list are split into T contiguous blocks of about equal
/// pair count; thread t adds the force on j directly when j is in its own block and into its
/// own buffer otherwise; after a barrier the particles reached from earlier blocks add those
/// buffers in block order. So a run is bit-identical to itself for a fixed thread count, and
/// differs between thread counts only by the order of the force sums.
///
/// State for a bit-identical continuation (checkpoint/restart): the particles (all arrays,
/// including force and torque, which the first half kick uses), box().offset(), time(),
/// stepCount(), interactionRange(), frozenState(), statistics() and statisticsRequested(),
/// and neighbours().exportState(). Everything else is derived.
class DemSolver {
public:
    DemSolver(core::Particles particles, core::LeesEdwardsBox box,
              contact::LinearSpringDashpot contactModel, const DemSettings& settings);

    /// Advances one step Δt.
    void step();
    /// Computes forces for the current state without moving (e.g. before the first step), with
    /// the velocities as they are.
    void computeForces(PairStatistics* stats = nullptr);
    /// Stops integrating motion: particles stay where they are (frozen/static beds); the
    /// contacts are evaluated once.
    void setFrozen(bool frozen) {
        frozen_ = frozen;
        frozenForcesDone_ = false;
    }
    /// Frozen bed flags for checkpoints: frozen, and whether its one force evaluation is done.
    struct FrozenState {
        bool frozen = false;
        bool forcesDone = false;
    };
    FrozenState frozenState() const { return {frozen_, frozenForcesDone_}; }
    void setFrozenState(FrozenState s) {
        frozen_ = s.frozen;
        frozenForcesDone_ = s.forcesDone;
    }

    /// OpenMP threads of a step (see DemSettings::threads), >= 1.
    void setThreads(int threads);
    /// Threads the next step will use (DemSettings::threads, fewer for a small system).
    int threadCount() const;
    /// DemSettings::innerSkin [m], >= 0 (the run's results do not depend on it).
    void setInnerSkin(double innerSkin);
    /// Selections of inner pairs so far (0 when the inner list is off).
    std::size_t innerSelectionCount() const { return innerSelections_; }

    /// Ensures the list is valid for the current positions; rebuilds (and sorts) when needed.
    void updateNeighbours();
    /// Largest surface separation s_c at which pairs interact (0 dry; film or bridge range).
    void setInteractionRange(double range) { range_ = range; }
    double interactionRange() const { return range_; }
    /// Whether the pair loop also lists the pairs within interactionRange() of contact (for
    /// the liquid pass, which then need not screen every listed pair again; off by default).
    void setNearPairsWanted(bool wanted) { nearWanted_ = wanted; }
    /// The pairs the last force evaluation found within the interaction range, if wanted and
    /// still current: evaluated at this step's positions (stepCount() unchanged since), with
    /// the current list and interactionRange(). Otherwise std::nullopt (e.g. frozen beds after
    /// their one evaluation, or the step after setInteractionRange()).
    std::optional<neighbour::NearPairs> nearPairs() const;

    core::Particles& particles() { return particles_; }
    const core::Particles& particles() const { return particles_; }
    core::LeesEdwardsBox& box() { return box_; }
    const core::LeesEdwardsBox& box() const { return box_; }
    const contact::LinearSpringDashpot& contactModel() const { return contact_; }
    neighbour::VerletList& neighbours() { return list_; }
    const neighbour::VerletList& neighbours() const { return list_; }

    double time() const { return time_; }
    void setTime(double t) { time_ = t; }
    std::int64_t stepCount() const { return steps_; }
    void setStepCount(std::int64_t s) { steps_ = s; }
    double timeStep() const { return settings_.timeStep; }
    /// Accumulated shear strain γ t.
    double strain() const { return box_.shearRate() * time_; }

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

    /// Σ ½ m v² + ½ I w² [J].
    double kineticEnergy() const;
    /// Elastic energy in the normal and tangential springs, ½ k_n δ² + ½ k_t |u_t|² [J].
    double elasticEnergy() const;
    /// Total linear momentum [kg m/s].
    Vec3 momentum() const;
    /// Total angular momentum about the origin, Σ (x × m v + I w) [kg m²/s] (non-periodic use).
    Vec3 angularMomentum() const;

private:
    /// Sorts (every sortInterval builds) and rebuilds the list; keeps vPred_/wPred_ aligned.
    void rebuildNeighbours();
    /// First half kick, drift, wrap, prediction of the end-of-step velocities and zeroing of
    /// forces in one pass over particles [i0, i1); returns their max |a_i|² for the rebuild
    /// test. Called by each thread for its block.
    double moveBlock(std::size_t i0, std::size_t i1, double& maxInner);
    /// Sums the per-thread statistics in thread order.
    void combineStatistics(PairStatistics* stats, int threads) const;
    /// Forces without moving: prediction = current velocities.
    void evaluateForces(PairStatistics* stats);
    /// The pair loop on the predicted velocities; with Kick the second half kick follows.
    template <bool Kick>
    void pairLoop(PairStatistics* stats, int threads);
    /// One thread's block of rows of the pair loop, then its share of the buffer reduction
    /// (a barrier inside when threads > 1: call from within the parallel region). With Near,
    /// also the thread's near pairs (near_).
    /// With select, the thread first selects its inner pairs (inner_) from its block.
    template <bool Stats, bool Kick, bool Near>
    void pairRows(int tid, int threads, bool select);
    /// pairRows for the run-time choice of statistics and near pairs.
    template <bool Kick>
    void pairRowsFor(bool stats, int tid, int threads, bool select);
    /// Whether the inner pairs must be selected again (list, range or threads changed, or
    /// particles moved up to innerSkin/2 since; maxInnerSquared: max_i |a_i|² since then).
    bool innerNeedsSelection(double maxInnerSquared) const;
    /// After a pair loop that selected the inner pairs: what they were selected for.
    void innerSelected();
    /// Before a pair loop: room for the inner pairs when the list or the threads changed.
    void prepareInner(int threads);
    /// Before a pair loop with near pairs: one output block per thread's pairs.
    void prepareNearPairs(int threads);
    /// After a pair loop with near pairs: joins the threads' blocks and marks them current.
    void finishNearPairs();
    /// Re-derives the arrays kept aligned with the list (contact flags, thread blocks).
    void syncWithList(int threads);

    core::Particles particles_;
    core::LeesEdwardsBox box_;
    contact::LinearSpringDashpot contact_;
    neighbour::VerletList list_;
    DemSettings settings_;
    double time_ = 0.0;
    double range_ = 0.0;
    std::int64_t steps_ = 0;
    bool frozen_ = false;
    bool frozenForcesDone_ = false;
    bool wantStats_ = false;
    PairStatistics stats_;
    StepTimings timings_;
    std::vector<Vec3> vPred_, wPred_;  // predicted end-of-step velocities seen by the pair loop
    // Copy of PairHistory::touched, one byte per pair: non-contacts are screened without
    // reading their 64-byte history.
    std::vector<std::uint8_t> touched_;
    std::uint64_t syncedRevision_ = ~std::uint64_t{0};
    int syncedThreads_ = 0;
    // Thread t owns rows [rowStart_[t], rowStart_[t+1]); forces on particles beyond its block
    // go to its buffers (indices relative to rowStart_[t+1]).
    std::vector<std::size_t> rowStart_;
    // Particles reached by pairs of an earlier block (flag by index, and their list).
    std::vector<std::uint8_t> foreign_;
    std::vector<std::uint32_t> foreignList_;
    std::vector<std::vector<Vec3>> bufferF_, bufferT_;
    std::vector<PairStatistics> threadStats_;
    std::vector<double> threadMax_;  // max |a_i|² of each thread's block
    // Inner list (DemSettings::innerSkin): per thread block the slots within the inner cut-off
    // (blocks as near_'s; not gathered), the positions and time they were selected at, and the
    // list revision, range and thread count.
    core::BlockOutput<std::uint32_t> inner_;
    // Positions at the selection in single precision (12 bytes per particle instead of 24: the
    // memory target at 10⁵ particles); innerNeedsSelection allows for their rounding.
    std::vector<Eigen::Vector3f> innerX0_;
    double innerTime_ = 0.0;
    double innerCut_ = 0.0;
    std::uint64_t innerRevision_ = ~std::uint64_t{0};
    double innerRange_ = -1.0;
    int innerThreads_ = 0;
    std::size_t innerSelections_ = 0;
    std::vector<double> threadMaxInner_;
    bool innerOn() const { return settings_.innerSkin > 0.0 && settings_.innerSkin < settings_.skin; }
    // Per thread: the batch of touching pairs and their slots in the list.
    std::vector<ContactBatch> batches_;
    std::vector<std::vector<std::uint32_t>> batchSlots_;
    // Near pairs (setNearPairsWanted): written by each thread in its block of pairs, joined in
    // block order, and the step, list revision and range they belong to.
    bool nearWanted_ = false;
    core::BlockOutput<std::uint32_t> near_;
    std::vector<std::size_t> nearFirsts_;
    std::int64_t nearStep_ = -1;
    std::uint64_t nearRevision_ = 0;
    double nearRange_ = 0.0;
};

}  // namespace pendular::solver
