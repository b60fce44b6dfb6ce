// The per-step liquid transfer pass over the neighbour list (docs/physics.md §4).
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
#include "transfer/liquid/LiquidModel.hpp"

namespace pendular::transfer {

/// Moves liquid between films and bridges for one time step Δt, after the contact forces of the
/// step (positions at the end of the step). Films are Particles::liquid() [m³], bridge state and
/// the pair rates live in neighbour::PairHistory. Precondition: films and bridges are >= 0 and
/// the list is built for the current particle order.
///
/// For every listed pair (half list i < j, minimum Lees–Edwards image) the pass uses the
/// surface separation s_c = |x_i − x_j| − r_i − r_j (Eq. 18), contact δ = −s_c > 0 (Eq. 1), film
/// thicknesses h = L/(4π r²) and "films touch" s_c <= h_i + h_j, all from the state at the start
/// of the pass. Then, in this order:
///  1. Events (B1 exchanges, B2/C formations and ruptures; see the model classes; the rupture
///     rule is the model's BridgeRules::Lifetime). The volumes they take are computed from the
///     films at the start of the step, so the result does not depend on pair order. If one
///     particle's takings in a step would exceed its film (several contacts ending or bridges
///     forming at once), all its takings are scaled by one factor so that no film goes
///     negative. (B2 with sharedAmongBridges divides particle i's takings by n_b,i, its bridges
///     after the step's events.)
///  2. Continuous exchange (A: touching pairs, Eq. 11; C: bridged pairs, Eqs. 19–23), integrated
///     over Δt with the contact graph frozen. The system is stiff (h_c Δt up to ≈ 32,
///     docs/physics.md §4 "Stiffness"), so it is sub-cycled (SspRk2): n_sub = max(1, ceil(Δt λ_max
///     / 0.5)) with λ_max a bound on the largest diagonal rate (A: h_c max_i Z_i; C: (c_f/t_ref)
///     max(2, max_i Σ_j φ_mobile,ij); C with sharedAmongBridges, where i's terms are φ_mobile,ij /
///     n_b,i and their sum is at most max_j φ_mobile,ij < 1: 2 c_f/t_ref; unequal radii: every
///     term and the 2 scaled by the pair's k_ij/k of Eq. 21). Each sub-step is SSP-RK2
///     (Heun: the mean of two forward-Euler stages), which keeps every film and bridge non-negative
///     (and model A within the range of its inputs) because each Euler stage does at τ λ_max <= 1,
///     and conserves liquid to round-off because every pair exchange is antisymmetric (C: what the
///     films lose the bridge gains). Each stage is one serial pass over the exchanging pairs in
///     list order that adds each pair's change to both films, so the result is the same for
///     every thread count.
///  3. PairHistory::rateI/rateJ = volume actually moved into i / j by this pair over the step
///     (events included) / Δt [m³/s] (docs/physics.md §6); PairHistory::transferContact = (δ > 0).
/// Model `none` only clears the rates.
///
/// Hosts (TransferHost.hpp): pendular runs the pass on its box (BoxHost) over the VerletList
/// and PairHistory; another host hands its own entries, pairs and per-pair state. A host with
/// ghost entries lists every pair of each particle it owns, so owners' results are complete;
/// the pass calls Host::refreshGhosts where owners' per-particle values are final and the next
/// part reads ghosts: the takings limits of the events (after they follow from the demands),
/// n_b of sharedAmongBridges (B2, C; after counting), the films after the events (B1, B2, C),
/// the first-stage films of every sub-step and the films after every sub-step. Decisions all
/// ranks must share go through Host::globalMax: uniform radii (largest and smallest radius),
/// whether any rank has B2 formations to share, λ_max, and so n_sub. Every rank makes the same
/// calls in the same order, whatever its pairs, so every rank must run every step. On entry,
/// ghosts hold their owners' positions, radii and films, and a pair listed on two ranks the same
/// state on both (as the pass leaves it). Statistics count a rank's own pairs (a pair with a
/// ghost on each of its two ranks).
///
/// Speed: the candidates are classified in one pass, events and exchange run over compact
/// lists. The candidates are every listed pair, or the force loop's near pairs and the pairs
/// this pass tracks, or, given the solver's held-pair flags (which apply() then keeps: 1 for
/// every pair it tracks), the near pairs alone with the force loop's distances; every choice
/// gives the same result bit for bit. How and why: docs/performance.md, "Liquid pass".
class LiquidTransfer {
public:
    /// Candidate pairs per thread of the classification (PassThreads; default 5 000).
    void setMinPairsPerThread(std::size_t pairs) { passThreads_.minPairsPerThread = pairs; }

    /// What the last apply() did.
    struct Statistics {
        int subSteps = 0;                  ///< sub-steps of the continuous part (0: nothing active)
        std::size_t screenedPairs = 0;     ///< pairs classified (candidates)
        std::size_t activePairs = 0;       ///< pairs exchanging continuously
        std::size_t exchanges = 0;         ///< B1 redistributions
        std::size_t formations = 0;        ///< bridges formed
        std::size_t ruptures = 0;          ///< bridges ruptured
        std::size_t limitedParticles = 0;  ///< particles whose takings were scaled down
    };

    /// One step Δt [s] of a concrete model for any host (TransferHost.hpp): films are
    /// particles.scalar, the pair state pairs.state. near and held (optional, pendular's force
    /// loop's) as in the class comment: slots of pairs, held ignored unless it has one flag per
    /// pair. Defined in LiquidTransferImpl.hpp, which a host's source includes to instantiate it.
    template <class Model, TransferHostType Host, LiquidPairStateType State>
    void apply(const Model& model, const Host& host, TransferParticles particles,
               TransferPairs<State> pairs, double dt, const neighbour::NearPairs* near = nullptr,
               std::span<std::uint8_t> held = {});
    /// The same for whichever model the variant holds (one std::visit per step).
    template <TransferHostType Host, LiquidPairStateType State>
    void apply(const LiquidModel& model, const Host& host, TransferParticles particles,
               TransferPairs<State> pairs, double dt, const neighbour::NearPairs* near = nullptr,
               std::span<std::uint8_t> held = {});

    /// pendular's pass (transfer::BoxHost): one step Δt [s] of a concrete model over the
    /// particles' films and the list's PairHistory.
    template <class Model>
    void apply(const Model& model, core::Particles& particles, const core::LeesEdwardsBox& box,
               neighbour::VerletList& list, double dt, const neighbour::NearPairs* near = nullptr,
               std::span<std::uint8_t> held = {});

    /// One step Δt [s] of whichever model the variant holds (one std::visit per step).
    void apply(const LiquidModel& model, core::Particles& particles,
               const core::LeesEdwardsBox& box, neighbour::VerletList& list, double dt,
               const neighbour::NearPairs* near = nullptr, std::span<std::uint8_t> held = {});

    /// Slots (ascending) of the pairs that hold a bridge or touch after the last apply(), for
    /// the list it ran on: every bridge of that list is among them (e.g. for the dry layer,
    /// boundary::FixedLayers::applyLiquid).
    std::span<const std::uint32_t> trackedPairs() const { return tracked_.items(); }

    /// Surface separation [m] up to which new pairs can start to interact, for
    /// DemSolver::setInteractionRange (A, B1: 0; B2, C: 2 max_i h_i). The Verlet list rebuilds
    /// whenever the range grows, so a caller may round it up to avoid rebuilds at every step.
    static double interactionRange(const LiquidModel& model, const core::Particles& particles);
    /// The same over a host's entries, the largest over all ranks (Host::globalMax).
    template <TransferHostType Host>
    static double interactionRange(const LiquidModel& model, TransferParticles particles,
                                   const Host& host);

    const Statistics& statistics() const { return stats_; }

private:
    enum class EventKind : std::uint8_t { exchange, formation, rupture };
    struct Event {
        std::uint32_t pair, i, j;
        EventKind kind;
    };
    struct ActivePair {
        std::uint32_t pair, i, j;
    };
    struct Mobile {
        double i, j;  // φ_mobile of i and j of an active pair (model C, unequal spheres)
        double rate;  // k_ij/k = ModelC::pairRateScale (Eq. 21 with unequal radii)
    };

    /// The pairs a step classifies, and their |d|² if the force loop computed them (else null).
    struct Candidates {
        std::span<const std::uint32_t> slots;
        const double* distance2;
    };
    /// The near pairs themselves (with held flags), near pairs ∪ tracked_ or every pair, the
    /// latter two in candidates_ (see the class comment).
    template <class State>
    Candidates chooseCandidates(TransferPairs<State> pairs, const neighbour::NearPairs* near,
                                std::span<const std::uint8_t> held, double neededRange);
    /// Uniform: all particles have the same radius (every φ_mobile is that of equal spheres).
    /// FilmContact: BridgeRules::Lifetime::filmContact (bridge models only).
    template <class Model, bool FilmContact, class Host, class State>
    void classify(const Model& model, const Host& host, TransferParticles particles,
                  TransferPairs<State> pairs, int threads, bool uniform,
                  const Candidates& candidates, std::span<std::uint8_t> held);
    template <class Model, class Host, class State>
    void applyEvents(const Model& model, const Host& host, TransferParticles particles,
                     TransferPairs<State> pairs);
    /// Shared: BridgeRules::Sharing::sharedAmongBridges (model C only).
    template <class Model, bool Uniform, bool Shared, class Host, class State>
    void integrate(const Model& model, const Host& host, TransferParticles particles,
                   TransferPairs<State> pairs, double dt);
    /// φ_mobile,i / n_b,i and φ_mobile,j / n_b,j of every active pair (sharedAmongBridges),
    /// n_b the active pairs of each particle.
    template <bool Uniform, class Host>
    const Mobile* shareMobile(const Host& host, std::size_t particles);
    /// Largest k_ij/k over the active pairs (1 for uniform radii).
    template <bool Uniform>
    static double maxRateScale(const Mobile* mobile, std::size_t activePairs);
    /// bridgeCount_: per particle, the bridges after this step's events (B2 sharing).
    template <class Host, class State>
    void countBridgesAfterEvents(const Host& host, std::size_t particles,
                                 TransferPairs<State> pairs);
    /// Largest Σ_j φ_mobile,ij (C) or Z_i (A) over the particles of the active pairs.
    template <class Model, bool Uniform>
    double maxDiagonal(std::size_t particles);

    Statistics stats_;
    PassThreads passThreads_;
    // Per particle: films and film thicknesses at the start of the step; takings of the events.
    std::vector<double> film0_, thickness_, demand_, limit_;
    std::vector<std::uint8_t> demanded_;
    std::vector<std::uint32_t> demandedList_;
    // Pairs screened this step; pairs of the last step's events (their rates were set, and
    // they need not be candidates again); pairs carrying state (and the list they belong to).
    std::vector<std::uint32_t> candidates_, rated_;
    core::BlockOutput<std::uint32_t> tracked_;
    const void* trackedList_ = nullptr;
    std::uint64_t trackedRevision_ = 0;
    // Per event (in list order, from the classification's thread blocks).
    core::BlockOutput<Event> events_;
    std::vector<double> takeI_, takeJ_, eventMoveI_, eventMoveJ_;
    std::vector<std::uint8_t> eventContinues_;  // the pair also exchanges continuously
    // Per active pair (in list order): pair, V_b at the start of the step (0 for a new bridge;
    // integrate() advances it in place), φ_mobile unless the radii are uniform. Per particle:
    // stage films, diagonal sums or counts.
    core::BlockOutput<ActivePair> active_;
    core::BlockOutput<double> activeVolume_;
    core::BlockOutput<Mobile> activeMobile_;
    std::vector<double> bridgeStage_, q1I_, q1J_, moveI_, moveJ_;
    std::vector<double> filmStage_, diagonal_;
    std::vector<std::uint32_t> pairCount_;
    std::vector<double> bridgeCount_;  // n_b per particle (doubles: Host::refreshGhosts)
    std::vector<Mobile> sharedMobile_;
    std::vector<double> distance2_;  // per candidate: |d|² (classify's first loop)
};

extern template void LiquidTransfer::apply(const NoLiquid&, core::Particles&,
                                           const core::LeesEdwardsBox&, neighbour::VerletList&,
                                           double, const neighbour::NearPairs*,
                                           std::span<std::uint8_t>);
extern template void LiquidTransfer::apply(const ModelA&, core::Particles&,
                                           const core::LeesEdwardsBox&, neighbour::VerletList&,
                                           double, const neighbour::NearPairs*,
                                           std::span<std::uint8_t>);
extern template void LiquidTransfer::apply(const ModelB1&, core::Particles&,
                                           const core::LeesEdwardsBox&, neighbour::VerletList&,
                                           double, const neighbour::NearPairs*,
                                           std::span<std::uint8_t>);
extern template void LiquidTransfer::apply(const ModelB2&, core::Particles&,
                                           const core::LeesEdwardsBox&, neighbour::VerletList&,
                                           double, const neighbour::NearPairs*,
                                           std::span<std::uint8_t>);
extern template void LiquidTransfer::apply(const ModelC&, core::Particles&,
                                           const core::LeesEdwardsBox&, neighbour::VerletList&,
                                           double, const neighbour::NearPairs*,
                                           std::span<std::uint8_t>);

}  // namespace pendular::transfer
