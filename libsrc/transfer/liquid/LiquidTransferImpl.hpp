// The liquid transfer pass for any host (LiquidTransfer.hpp): included by the sources that
// instantiate it (LiquidTransfer.cpp for pendular's BoxHost, a host's own source for its host).
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "transfer/SspRk2.hpp"
#include "transfer/liquid/LiquidBridge.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"

namespace pendular::transfer {

namespace liquidTransferDetail {
/// Squared distances within this relative margin of a threshold are decided on the exact
/// separation s_c = |d| − r_i − r_j, computed as the plain pair loop always did.
inline constexpr double nearMargin = 1e-12;

}  // namespace liquidTransferDetail

template <class Model, bool FilmContact, class Host, class State>
void LiquidTransfer::classify(const Model& model, const Host& host, TransferParticles p,
                              TransferPairs<State> pairs, int threads, bool uniform,
                              const Candidates& candidates, std::span<std::uint8_t> heldFlags) {
    using liquidTransferDetail::nearMargin;
    constexpr bool bridged = Model::formsBridges;
    const std::size_t nc = candidates.slots.size();
    const std::uint32_t* cand = candidates.slots.data();
    const auto rows = pairs.first;
    const auto nb = pairs.second;
    const auto hist = pairs.state;
    const Vec3* x = p.position.data();
    const double* r = p.radius.data();
    const double* th = thickness_.data();
    events_.prepare(nc, threads);
    active_.prepare(nc, threads);
    activeVolume_.prepare(nc, threads);
    if (bridged && !uniform) activeMobile_.prepare(nc, threads);
    tracked_.prepare(nc, threads);
    const double* given = candidates.distance2;
    if (!given) distance2_.resize(nc);
    std::uint8_t* held = heldFlags.empty() ? nullptr : heldFlags.data();
    const double equalMobile = LiquidBridge::equalSphereMobileFraction();
    // s_r(V) = c V^{1/3} (Eq. 17): c³.
    double ruptureCube = 0.0;
    if constexpr (bridged && !FilmContact) {
        const double c = model.ruptureDistance(1.0);
        ruptureCube = c * c * c;
    }

#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int t = threads > 1 ? omp_get_thread_num() : 0;
        Event* events = events_.block(t);
        ActivePair* active = active_.block(t);
        double* activeVolume = activeVolume_.block(t);
        Mobile* activeMobile = bridged && !uniform ? activeMobile_.block(t) : nullptr;
        std::uint32_t* tracked = tracked_.block(t);
        const std::size_t c0 = events_.first(t), c1 = events_.first(t + 1);
        std::size_t ne = 0, na = 0, nt = 0;
        const double* __restrict dist2 = given;
        if (!given) {
            double* __restrict own = distance2_.data();
            for (std::size_t c = c0; c < c1; ++c) {
                const std::uint32_t k = cand[c];
                own[c] = host.squaredDistance(x[rows[k]], x[nb[k]]);
            }
            dist2 = own;
        }
        for (std::size_t c = c0; c < c1; ++c) {
            const std::uint32_t k = cand[c];
            const std::uint32_t i = rows[k];
            const double ri = r[i];
            const std::uint32_t j = nb[k];
            State& h = hist[k];
            const double d2 = dist2[c];
            const double rj = r[j];
            // s_c = |d| − r_i − r_j (Eq. 18), computed for every pair (one square root costs
            // less than the branches that would skip it), is what decides within round-off of
            // a threshold; elsewhere d² is compared with the threshold's square. The tests are
            // combined without branches: contact, reach and rupture vary from pair to pair.
            const double s = std::sqrt(d2) - ri - rj;
            // |d| is clearly below / clearly above edge (neither: within round-off of it).
            const auto below = [&](double edge) { return d2 < edge * edge * (1.0 - nearMargin); };
            const auto above = [&](double edge) { return d2 > edge * edge * (1.0 + nearMargin); };
            const double sum = ri + rj;
            const bool contact = below(sum) | (!above(sum) & (s < 0.0));
            const bool hasBridge = h.hasBridge;
            bool event = false, rupture = false, formation = false;
            if constexpr (Model::exchangesAtSeparation) {
                // B1: the first step without contact after a contact (Eqs. 12–13).
                event = h.transferContact && !contact;
            } else if constexpr (bridged) {
                const double reach = th[i] + th[j];
                const double edge = sum + reach;
                const bool withinReach = below(edge) | (!above(edge) & (s <= reach));
                formation = !hasBridge & withinReach;
                // BridgeRules::Lifetime. filmContact: rupture as soon as the films no longer
                // touch. lian: rupture beyond max(s_r(V_b), h_i + h_j) (Eq. 17, docs/physics.md
                // §4 Decision); s_r = c V_b^{1/3} needs a cube root: compare cubes, and ask the
                // model only when they are within round-off of each other.
                if constexpr (FilmContact) {
                    rupture = hasBridge & !withinReach;
                } else {
                    const double vb = h.bridgeVolume;
                    const double s3 = s * s * s, r3 = ruptureCube * vb;
                    const bool beyond = s3 > r3 * (1.0 + 1e-9);
                    const bool close = !beyond & (s3 >= r3 * (1.0 - 1e-9));
                    const bool stretched = hasBridge & !withinReach;
                    rupture = stretched & beyond;
                    if (stretched & close) [[unlikely]]
                        rupture = s > model.ruptureDistance(vb);
                }
                event = formation | rupture;
            }
            if (event) [[unlikely]]
                events[ne++] = {k, i, j,
                                rupture     ? EventKind::rupture
                                : formation ? EventKind::formation
                                            : EventKind::exchange};
            // B2, C: a bridge after this step's events (one held and not ruptured, or formed).
            [[maybe_unused]] bool bridgeAfter = false;
            if constexpr (bridged) bridgeAfter = (hasBridge & !rupture) | formation;
            if constexpr (Model::continuous) {
                // The graph of exchanging pairs, frozen for the step: C the bridges after the
                // events of the step, A the touching pairs.
                const bool exchanging = bridged ? bridgeAfter : contact;
                active[na] = {k, i, j};
                activeVolume[na] = hasBridge ? h.bridgeVolume : 0.0;
                if (bridged && !uniform) {
                    // Equal spheres (r_j/(r_i + r_j) = 1/2 exactly) share one value.
                    double scale = 1.0;
                    if constexpr (requires { model.pairRateScale(ri, rj); })
                        scale = model.pairRateScale(ri, rj);
                    activeMobile[na] = {
                        ri == rj ? equalMobile : LiquidBridge::mobileFraction(ri, rj),
                        ri == rj ? equalMobile : LiquidBridge::mobileFraction(rj, ri), scale};
                }
                na += exchanging ? 1u : 0u;
            }
            // The exchange writes the rates of the active pairs, the events theirs (apply).
            h.rateI = 0.0;
            h.rateJ = 0.0;
            h.transferContact = contact;
            // Still carrying transfer state after this step's events: screened again next
            // step whatever its distance.
            const bool keeps = contact || bridgeAfter;
            if (held) held[k] = keeps ? 1 : 0;
            tracked[nt] = k;
            nt += keeps ? 1u : 0u;
        }
        events_.setCount(t, ne);
        active_.setCount(t, na);
        activeVolume_.setCount(t, na);
        if (bridged && !uniform) activeMobile_.setCount(t, na);
        tracked_.setCount(t, nt);
    }
    events_.gather();
    active_.gather();
    activeVolume_.gather();
    if (bridged && !uniform) activeMobile_.gather();
    tracked_.gather();
}

template <class State>
LiquidTransfer::Candidates LiquidTransfer::chooseCandidates(TransferPairs<State> pairs,
                                                            const neighbour::NearPairs* near,
                                                            std::span<const std::uint8_t> held,
                                                            double neededRange) {
    const std::size_t np = pairs.size();
    const auto hist = pairs.state;
    // The near pairs cover every contact and every formation (films touch within
    // h_i + h_j <= 2 max h) if their range is the model's; bridges and contacts of the last step
    // are in tracked_.
    const bool useNear = near != nullptr && near->range >= neededRange;
    // With the held pairs among them (the flags this pass keeps, and the list's change sets
    // from the history) the near pairs are the candidates, with their distances.
    const bool nearOnly = useNear && near->includesHeld && !held.empty() &&
                          near->distance2.size() == near->slots.size();
    const bool sameList = trackedList_ == pairs.identity && trackedRevision_ == pairs.revision;
    if (!sameList) {
        // New list (rebuild, import) or first step: rates carried from the old list are
        // cleared and the pairs carrying transfer state found once.
        tracked_.prepare(np, 1);
        std::uint32_t* tracked = tracked_.block(0);
        std::size_t nt = 0;
        for (std::size_t k = 0; k < np; ++k) {
            State& h = hist[k];
            h.rateI = h.rateJ = 0.0;
            tracked[nt] = static_cast<std::uint32_t>(k);
            nt += useNear && !nearOnly && h.carriesTransferState() ? 1u : 0u;
        }
        tracked_.setCount(0, nt);
        tracked_.gather();
    } else {
        // The pairs that moved liquid in the last step are candidates again (classify clears
        // their rates), except some of its events (ruptures, B1 exchanges): clear those.
        for (const std::uint32_t k : rated_) hist[k].rateI = hist[k].rateJ = 0.0;
    }
    if (nearOnly) return {near->slots, near->distance2.data()};
    candidates_.clear();
    if (useNear) {
        candidates_.resize(near->slots.size() + tracked_.size());
        const auto end = std::set_union(near->slots.begin(), near->slots.end(), tracked_.begin(),
                                        tracked_.end(), candidates_.begin());
        candidates_.resize(static_cast<std::size_t>(end - candidates_.begin()));
    } else {
        candidates_.resize(np);
        for (std::size_t k = 0; k < np; ++k) candidates_[k] = static_cast<std::uint32_t>(k);
    }
    return {candidates_, nullptr};
}

template <class Host, class State>
void LiquidTransfer::countBridgesAfterEvents(const Host& host, std::size_t n,
                                             TransferPairs<State> pairs) {
    // Every bridge after the events is tracked (classify): those held before the step and not
    // ruptured (hasBridge still set; a rupturing pair is beyond the films' reach, so not
    // tracked as a contact either), and the step's formations.
    const auto hist = pairs.state;
    const auto rows = pairs.first;
    const auto nb = pairs.second;
    bridgeCount_.assign(n, 0.0);
    for (const std::uint32_t k : tracked_.items()) {
        if (!hist[k].hasBridge) continue;
        ++bridgeCount_[rows[k]];
        ++bridgeCount_[nb[k]];
    }
    for (std::size_t e = 0; e < events_.size(); ++e) {
        const Event& ev = events_[e];
        if (ev.kind != EventKind::formation) continue;
        ++bridgeCount_[ev.i];
        ++bridgeCount_[ev.j];
    }
    host.refreshGhosts(bridgeCount_.data());
}

template <class Model, class Host, class State>
void LiquidTransfer::applyEvents(const Model& model, const Host& host, TransferParticles p,
                                 TransferPairs<State> pairs) {
    const std::size_t ne = events_.size();
    const auto hist = pairs.state;
    const auto r = p.radius;
    // B2 with sharedAmongBridges: particle i gives each forming bridge L_i φ_mobile,i /
    // (2 n_b,i), n_b,i its bridges after the step's events (BridgeRules). C's bridges start
    // empty: its sharing acts in integrate().
    bool shareFormations = false;
    if constexpr (Model::formsBridges && !Model::continuous)
        shareFormations = model.rules().sharing == BridgeRules::Sharing::sharedAmongBridges &&
                          host.globalMax(ne > 0 ? 1.0 : 0.0) > 0.0;
    if (shareFormations) countBridgesAfterEvents(host, p.size(), pairs);
    takeI_.assign(ne, 0.0);
    takeJ_.assign(ne, 0.0);
    eventMoveI_.resize(ne);
    eventMoveJ_.resize(ne);
    demandedList_.clear();

    // Takings, decided from the films at the start of the step (Eqs. 13, 22).
    for (std::size_t e = 0; e < ne; ++e) {
        const Event& ev = events_[e];
        const bool takes = ev.kind == EventKind::exchange ||
                           (ev.kind == EventKind::formation &&
                            !Model::continuous);  // B2 fills at once; C starts empty (V_b,0 = 0)
        if (!takes) continue;
        takeI_[e] = LiquidBridge::contribution(film0_[ev.i],
                                               LiquidBridge::mobileFraction(r[ev.i], r[ev.j]));
        takeJ_[e] = LiquidBridge::contribution(film0_[ev.j],
                                               LiquidBridge::mobileFraction(r[ev.j], r[ev.i]));
        if (shareFormations && ev.kind == EventKind::formation) {
            takeI_[e] /= static_cast<double>(bridgeCount_[ev.i]);
            takeJ_[e] /= static_cast<double>(bridgeCount_[ev.j]);
        }
        for (const std::uint32_t q : {ev.i, ev.j}) {
            if (!demanded_[q]) {
                demanded_[q] = 1;
                demandedList_.push_back(q);
            }
        }
        demand_[ev.i] += takeI_[e];
        demand_[ev.j] += takeJ_[e];
    }
    // A particle asked for more than its film (several bridges forming or contacts ending at
    // once) gives each of them the same fraction of what they asked, so its film ends at zero
    // instead of below.
    // (Every demanded entry is set: a ghost's limit from an earlier step is stale.)
    for (const std::uint32_t q : demandedList_) {
        if (demand_[q] > film0_[q]) {
            limit_[q] = film0_[q] > 0.0 ? film0_[q] / demand_[q] : 0.0;
            ++stats_.limitedParticles;
        } else {
            limit_[q] = 1.0;
        }
    }
    // A ghost's takings are those of all its pairs, which only its owner lists.
    host.refreshGhosts(limit_.data());

    double* film = p.scalar.data();
    for (std::size_t e = 0; e < ne; ++e) {
        const Event& ev = events_[e];
        const std::uint32_t i = ev.i, j = ev.j;
        State& h = hist[ev.pair];
        const double ti = limit_[i] * takeI_[e];
        const double tj = limit_[j] * takeJ_[e];
        double dI = 0.0, dJ = 0.0;
        switch (ev.kind) {
            case EventKind::exchange: {
                // L_i ← L_i − V_b,i + n (V_b,i + V_b,j), L_j likewise with 1 − n (Eq. 12).
                const double vb = ti + tj;
                const double gi = LiquidBridge::redistributionRatio(r[i], r[j]) * vb;
                dI = gi - ti;
                dJ = (vb - gi) - tj;
                ++stats_.exchanges;
                break;
            }
            case EventKind::formation:
                h.hasBridge = true;
                h.bridgeVolume = ti + tj;
                h.bridgeRatio = LiquidBridge::redistributionRatio(r[i], r[j]);
                dI = -ti;
                dJ = -tj;
                ++stats_.formations;
                break;
            case EventKind::rupture: {
                // n V_b back to i, (1 − n) V_b to j (Eq. 16).
                const double vb = h.bridgeVolume;
                dI = h.bridgeRatio * vb;
                dJ = vb - dI;
                h.hasBridge = false;
                h.bridgeVolume = 0.0;
                h.bridgeRatio = State{}.bridgeRatio;
                ++stats_.ruptures;
                break;
            }
        }
        film[i] += dI;
        film[j] += dJ;
        eventMoveI_[e] = 0.0 + dI;
        eventMoveJ_[e] = 0.0 + dJ;
    }
    // A film scaled to give exactly all it had can end a rounding error below zero.
    for (const std::uint32_t q : demandedList_) {
        if (limit_[q] < 1.0 && film[q] < 0.0) film[q] = 0.0;
        demand_[q] = 0.0;
        limit_[q] = 1.0;
        demanded_[q] = 0;
    }
    // The next part (exchange, next step) reads ghosts' films: those of all their events.
    host.refreshGhosts(film);
}

template <class Model, bool Uniform>
double LiquidTransfer::maxDiagonal(std::size_t n) {
    constexpr bool bridged = Model::formsBridges;
    const std::size_t na = active_.size();
    const ActivePair* __restrict act = active_.data();
    if constexpr (bridged && !Uniform) {
        // The sums only grow, so their maximum is tracked as they are formed.
        const Mobile* __restrict mob = activeMobile_.data();
        diagonal_.assign(n, 0.0);
        double maxSum = 0.0;
        for (std::size_t a = 0; a < na; ++a) {
            const double si = diagonal_[act[a].i] += mob[a].rate * mob[a].i;
            const double sj = diagonal_[act[a].j] += mob[a].rate * mob[a].j;
            maxSum = std::max(maxSum, std::max(si, sj));
        }
        return maxSum;
    } else {
        // Every term is the same (A: 1, C with equal spheres: φ_mobile of equal spheres): the
        // largest sum is that of the particle with most active pairs, added up term by term
        // as the sums of unequal terms are (the same value, bit for bit).
        pairCount_.assign(n, 0);
        std::uint32_t maxCount = 0;
        for (std::size_t a = 0; a < na; ++a) {
            const std::uint32_t ci = ++pairCount_[act[a].i];
            const std::uint32_t cj = ++pairCount_[act[a].j];
            maxCount = std::max(maxCount, std::max(ci, cj));
        }
        const double term = bridged ? LiquidBridge::equalSphereMobileFraction() : 1.0;
        double maxSum = 0.0;
        for (std::uint32_t c = 0; c < maxCount; ++c) maxSum += term;
        return maxSum;
    }
}

template <bool Uniform>
double LiquidTransfer::maxRateScale(const Mobile* mob, std::size_t na) {
    if constexpr (Uniform) {
        (void)mob;
        (void)na;
        return 1.0;
    } else {
        double s = 0.0;
        for (std::size_t a = 0; a < na; ++a) s = std::max(s, mob[a].rate);
        return s;
    }
}

template <bool Uniform, class Host>
const LiquidTransfer::Mobile* LiquidTransfer::shareMobile(const Host& host, std::size_t n) {
    const std::size_t na = active_.size();
    const ActivePair* __restrict act = active_.data();
    const Mobile* __restrict mob = Uniform ? nullptr : activeMobile_.data();
    // n_b,i: the active pairs of C are exactly the bridges after the step's events (counted
    // in doubles, exact, so that a host can refresh its ghosts' counts).
    double* __restrict count = (bridgeCount_.assign(n, 0.0), bridgeCount_.data());
    for (std::size_t a = 0; a < na; ++a) {
        ++count[act[a].i];
        ++count[act[a].j];
    }
    host.refreshGhosts(count);
    const double equalMobile = LiquidBridge::equalSphereMobileFraction();
    sharedMobile_.resize(na);
    for (std::size_t a = 0; a < na; ++a) {
        const double mi = Uniform ? equalMobile : mob[a].i;
        const double mj = Uniform ? equalMobile : mob[a].j;
        // Division, so that n_b = 1 gives φ_mobile itself, bit for bit.
        sharedMobile_[a] = {mi / count[act[a].i], mj / count[act[a].j],
                            Uniform ? 1.0 : mob[a].rate};
    }
    return sharedMobile_.data();
}

template <class Model, bool Uniform, bool Shared, class Host, class State>
void LiquidTransfer::integrate(const Model& model, const Host& host, TransferParticles p,
                               TransferPairs<State> pairs, double dt) {
    constexpr bool bridged = Model::formsBridges;
    static_assert(bridged || !Shared, "sharing concerns the bridge models only");
    // Per-pair mobile fractions: unequal spheres, or shared among a particle's bridges.
    constexpr bool perPairMobile = bridged && (!Uniform || Shared);
    const std::size_t n = p.size();
    const std::size_t na = active_.size();
    stats_.activePairs = na;
    const auto hist = pairs.state;
    const ActivePair* __restrict act = active_.data();
    const Mobile* __restrict mob = nullptr;

    // Bound on the largest diagonal rate; forward Euler keeps every volume non-negative for
    // τ λ_max <= 1 (film of i loses at most τ λ L_i; a bridge at most 2 τ k V_b). A rank
    // without active pairs takes part with 0 (every rate bound of an active pair is positive):
    // all ranks then run the same sub-steps, or, when no rank has active pairs, none.
    double maxRate = 0.0;
    if constexpr (Shared) {
        // Film i loses at the rate k Σ_j (φ_ij / n_b,i) L_i, and Σ_j φ_ij / n_b,i (the mean of
        // i's φ_ij over its n_b,i bridges) <= max φ_ij < 1 (Eq. 22); a bridge loses at 2k V_b.
        // So λ_max = k max(2, ·) = 2k: the bound of perBridge for a particle with one bridge.
        // Unequal radii: the pair rates are k_ij = k s_ij (Eq. 21), so both bounds take the
        // largest s_ij.
        mob = shareMobile<Uniform>(host, n);
        if (na > 0) maxRate = (2.0 * maxRateScale<Uniform>(mob, na)) * model.rateConstant();
    } else if (na > 0) {
        if constexpr (perPairMobile) mob = activeMobile_.data();
        const double maxSum = maxDiagonal<Model, Uniform>(n);
        if constexpr (bridged)
            maxRate = model.rateConstant() * std::max(2.0 * maxRateScale<Uniform>(mob, na), maxSum);
        else
            maxRate = model.transferCoefficient() * maxSum;
    }
    maxRate = host.globalMax(maxRate);
    if (maxRate == 0.0) return;
    const int nsub = SspRk2::subSteps(dt, maxRate, "LiquidTransfer: the transfer", "the rate");
    stats_.subSteps = nsub;

    // Events of the step that continue as exchanges (C: a bridge that formed) start from the
    // volumes they moved. Both lists are in list order; events are few.
    moveI_.assign(na, 0.0);
    moveJ_.assign(na, 0.0);
    for (std::size_t e = 0; e < events_.size(); ++e) {
        const std::uint32_t pair = events_[e].pair;
        const ActivePair* it = std::lower_bound(
            act, act + na, pair, [](const ActivePair& x, std::uint32_t k) { return x.pair < k; });
        if (it != act + na && it->pair == pair) {
            const auto a = static_cast<std::size_t>(it - act);
            moveI_[a] = eventMoveI_[e];
            moveJ_[a] = eventMoveJ_[e];
            eventContinues_[e] = 1;
        }
    }

    double* __restrict film = p.scalar.data();
    filmStage_.resize(n);
    double* __restrict stage = filmStage_.data();
    bridgeStage_.resize(na);
    q1I_.resize(na);
    q1J_.resize(na);
    double* __restrict vb = activeVolume_.data();
    double* __restrict vbStage = bridgeStage_.data();
    double* __restrict q1I = q1I_.data();
    double* __restrict q1J = q1J_.data();
    double* __restrict moveI = moveI_.data();
    double* __restrict moveJ = moveJ_.data();
    const double equalMobile = LiquidBridge::equalSphereMobileFraction();
    // Rates into i and j of active pair a from one state (films, bridge).
    struct Rates {
        double intoI, intoJ;
    };
    auto rates = [&](const double* L, double bridge, std::size_t a) {
        const ActivePair& e = act[a];
        if constexpr (bridged) {
            const double mi = perPairMobile ? mob[a].i : equalMobile;
            const double mj = perPairMobile ? mob[a].j : equalMobile;
            const auto q = model.rates(L[e.i], L[e.j], bridge, mi, mj);
            if constexpr (!Uniform) return Rates{mob[a].rate * q.intoI, mob[a].rate * q.intoJ};
            return Rates{q.intoI, q.intoJ};
        } else {
            (void)bridge;
            const double q = model.rate(L[e.i], L[e.j]);
            return Rates{q, -q};
        }
    };
    const double inv = 1.0 / dt;
    // Every film adds the changes of its pairs in list order (one serial pass per stage: the
    // result does not depend on the thread count).
    SspRk2::integrate(
        dt, nsub,
        [&](double tau) {
            // Stage 1: forward Euler from the current state.
            std::copy(film, film + n, stage);
            for (std::size_t a = 0; a < na; ++a) {
                const Rates q = rates(film, vb[a], a);
                q1I[a] = q.intoI;
                q1J[a] = q.intoJ;
                if constexpr (bridged) vbStage[a] = vb[a] - tau * (q.intoI + q.intoJ);  // Eq. 23
                stage[act[a].i] += tau * q.intoI;
                stage[act[a].j] += tau * q.intoJ;
            }
            host.refreshGhosts(stage);
        },
        [&](double tau, bool last) {
            // Stage 2 and the Heun average, as per-pair increments so that the volume each pair
            // moves is known exactly: Δ = τ (Q(stage 0) + Q(stage 1)) / 2. The last sub-step
            // writes the pair's bridge and its rates (volume moved / Δt) into its history.
            for (std::size_t a = 0; a < na; ++a) {
                const Rates q = rates(stage, bridged ? vbStage[a] : 0.0, a);
                const double dI = 0.5 * tau * (q1I[a] + q.intoI);
                const double dJ = 0.5 * tau * (q1J[a] + q.intoJ);
                if constexpr (bridged) vb[a] -= dI + dJ;
                moveI[a] += dI;
                moveJ[a] += dJ;
                film[act[a].i] += dI;
                film[act[a].j] += dJ;
                if (last) {
                    State& h = hist[act[a].pair];
                    if constexpr (bridged) h.bridgeVolume = vb[a];
                    h.rateI = moveI[a] * inv;
                    h.rateJ = moveJ[a] * inv;
                }
            }
            host.refreshGhosts(film);
        });
}

template <class Model, TransferHostType Host, LiquidPairStateType State>
void LiquidTransfer::apply(const Model& model, const Host& host, TransferParticles p,
                           TransferPairs<State> pairs, double dt, const neighbour::NearPairs* near,
                           std::span<std::uint8_t> held) {
    if (!(dt > 0.0)) throw std::invalid_argument("LiquidTransfer: time step must be positive");
    stats_ = Statistics{};
    const auto hist = pairs.state;
    if constexpr (std::is_same_v<Model, NoLiquid>) {
        for (auto& h : hist) h.rateI = h.rateJ = 0.0;
        return;
    } else {
        const std::size_t n = p.size();
        const auto film = p.scalar;
        const auto r = p.radius;
        film0_.assign(film.begin(), film.end());
        thickness_.resize(n);
        double maxThickness = 0.0;
        double rMax = -std::numeric_limits<double>::infinity();
        double rMin = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i) {
            thickness_[i] = LiquidBridge::filmThickness(film0_[i], r[i]);
            maxThickness = std::max(maxThickness, thickness_[i]);
            rMax = std::max(rMax, r[i]);
            rMin = std::min(rMin, r[i]);
        }
        // All radii equal, on every rank: every rank takes the same path.
        const bool uniform = host.globalMax(rMax) == -host.globalMax(-rMin);
        if (demand_.size() != n) {
            demand_.assign(n, 0.0);
            limit_.assign(n, 1.0);
            demanded_.assign(n, 0);
        }
        if (held.size() != pairs.size()) held = {};
        const Candidates candidates =
            chooseCandidates(pairs, near, held, Model::formsBridges ? 2.0 * maxThickness : 0.0);
        stats_.screenedPairs = candidates.slots.size();
        const int threads = passThreads_.forPairs(pairs.threads, candidates.slots.size());
        // The bridge rules (BridgeRules) are read once per step and become template
        // arguments: the pair loops see them as constants.
        bool filmContact = false, shared = false;
        if constexpr (Model::formsBridges) {
            filmContact = model.rules().lifetime == BridgeRules::Lifetime::filmContact;
            shared = model.rules().sharing == BridgeRules::Sharing::sharedAmongBridges;
        }
        if (filmContact) {
            if constexpr (Model::formsBridges)
                classify<Model, true>(model, host, p, pairs, threads, uniform, candidates, held);
        } else {
            classify<Model, false>(model, host, p, pairs, threads, uniform, candidates, held);
        }
        eventContinues_.assign(events_.size(), 0);
        if constexpr (Model::exchangesAtSeparation || Model::formsBridges)
            applyEvents(model, host, p, pairs);
        if constexpr (Model::continuous) {
            if (shared) {
                if constexpr (Model::formsBridges) {
                    if (uniform)
                        integrate<Model, true, true>(model, host, p, pairs, dt);
                    else
                        integrate<Model, false, true>(model, host, p, pairs, dt);
                }
            } else if (uniform) {
                integrate<Model, true, false>(model, host, p, pairs, dt);
            } else {
                integrate<Model, false, false>(model, host, p, pairs, dt);
            }
        }
        // Rates of the events that did not continue as exchanges.
        const double inv = 1.0 / dt;
        for (std::size_t e = 0; e < events_.size(); ++e) {
            if (eventContinues_[e]) continue;
            State& h = hist[events_[e].pair];
            h.rateI = eventMoveI_[e] * inv;
            h.rateJ = eventMoveJ_[e] * inv;
        }
        // Every exchanging pair is tracked, so a candidate of the next step.
        rated_.clear();
        for (const Event& e : events_) rated_.push_back(e.pair);
        trackedList_ = pairs.identity;
        trackedRevision_ = pairs.revision;
    }
}

template <TransferHostType Host, LiquidPairStateType State>
void LiquidTransfer::apply(const LiquidModel& model, const Host& host, TransferParticles p,
                           TransferPairs<State> pairs, double dt, const neighbour::NearPairs* near,
                           std::span<std::uint8_t> held) {
    std::visit([&](const auto& m) { apply(m, host, p, pairs, dt, near, held); }, model);
}

template <TransferHostType Host>
double LiquidTransfer::interactionRange(const LiquidModel& model, TransferParticles p,
                                        const Host& host) {
    return host.globalMax(
        std::visit([&](const auto& m) { return m.interactionRange(p.scalar, p.radius); }, model));
}

}  // namespace pendular::transfer
