// The per-step liquid transfer pass over the neighbour list (physics.md §4).
#include "transfer/LiquidTransfer.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "neighbour/PairIncidence.hpp"
#include "transfer/LiquidBridge.hpp"

namespace pendular::transfer {

namespace {
/// First element of block t of threads equal blocks of n.
std::size_t blockStart(std::size_t n, int t, int threads) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
}

/// Squared distances within this relative margin of a threshold are decided on the exact
/// separation s_c = |d| − r_i − r_j, computed as the plain pair loop always did.
constexpr double nearMargin = 1e-12;
}  // namespace

template <class Model>
void LiquidTransfer::classify(const Model& model, const core::Particles& p,
                              const core::LeesEdwardsBox& box, neighbour::VerletList& list,
                              int threads) {
    constexpr bool bridged = Model::formsBridges;
    const std::size_t n = p.size();
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    const auto hist = list.history();
    const Vec3* x = p.position().data();
    const double* r = p.radius().data();
    const double* th = thickness_.data();
    threadEvents_.resize(static_cast<std::size_t>(threads));
    threadActive_.resize(static_cast<std::size_t>(threads));
    activeCount_.assign(static_cast<std::size_t>(threads), 0);
    const double equalMobile = LiquidBridge::mobileFraction(1.0, 1.0);
    // s_r(V) = c V^{1/3} (Eq. 17): c³.
    double ruptureCube = 0.0;
    if constexpr (bridged) {
        const double c = model.ruptureDistance(1.0);
        ruptureCube = c * c * c;
    }

#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int t = threads > 1 ? omp_get_thread_num() : 0;
        auto& events = threadEvents_[static_cast<std::size_t>(t)];
        auto& active = threadActive_[static_cast<std::size_t>(t)];
        const std::size_t i0 = blockStart(n, t, threads), i1 = blockStart(n, t + 1, threads);
        // Written by index (at most one entry per pair), trimmed below.
        if (active.size() < off[i1] - off[i0]) active.resize(off[i1] - off[i0]);
        std::size_t na = 0;
        events.clear();
        for (std::size_t i = i0; i < i1; ++i) {
            const Vec3 xi = x[i];
            const double ri = r[i];
            for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
                const std::uint32_t j = nb[k];
                neighbour::PairHistory& h = hist[k];
                Vec3 d = xi - x[j];
                box.minimumImage(d);
                const double d2 = d.squaredNorm();
                const double rj = r[j];
                // s_c = |d| − r_i − r_j (Eq. 18) is compared with 0 and with h_i + h_j through
                // d²; only within round-off of a threshold, or for the rupture of a stretched
                // bridge, is s_c itself computed (as the plain loop always did).
                double s = 0.0;
                bool haveS = false;
                auto separation = [&] {
                    if (!haveS) {
                        s = std::sqrt(d2) - ri - rj;
                        haveS = true;
                    }
                    return s;
                };
                // −1: |d| clearly below edge, +1: clearly above, 0: within round-off.
                auto side = [&](double edge) {
                    const double e2 = edge * edge;
                    return d2 < e2 * (1.0 - nearMargin) ? -1
                                                        : (d2 > e2 * (1.0 + nearMargin) ? 1 : 0);
                };
                const int c0 = side(ri + rj);
                const bool contact = c0 == 0 ? separation() < 0.0 : c0 < 0;
                bool event = false;
                EventKind kind = EventKind::exchange;
                if constexpr (Model::exchangesAtSeparation) {
                    // B1: the first step without contact after a contact (Eqs. 12–13).
                    event = h.transferContact && !contact;
                } else if constexpr (bridged) {
                    const double reach = th[i] + th[j];
                    const int c1 = side(ri + rj + reach);
                    const bool withinReach = c1 == 0 ? separation() <= reach : c1 < 0;
                    if (h.hasBridge) {
                        // Rupture beyond max(s_r(V_b), h_i + h_j) (Eq. 17, physics.md §4
                        // Decision). s_r = c V_b^{1/3} needs a cube root: compare cubes, and
                        // ask the model only when they are within round-off of each other.
                        if (!withinReach) {
                            const double sc = separation();
                            const double s3 = sc * sc * sc, r3 = ruptureCube * h.bridgeVolume;
                            if (s3 > r3 * (1.0 + 1e-9) ||
                                (s3 >= r3 * (1.0 - 1e-9) &&
                                 sc > model.ruptureDistance(h.bridgeVolume))) {
                                event = true;
                                kind = EventKind::rupture;
                            }
                        }
                    } else if (withinReach) {
                        event = true;
                        kind = EventKind::formation;
                    }
                }
                if (event) events.push_back({k, static_cast<std::uint32_t>(i), j, kind});
                if constexpr (Model::continuous) {
                    // The graph of exchanging pairs, frozen for the step: C the bridges after the
                    // events of the step, A the touching pairs.
                    bool exchanging = contact;
                    if constexpr (bridged)
                        exchanging = h.hasBridge ? !(event && kind == EventKind::rupture) : event;
                    if (exchanging) {
                        ActivePair& e = active[na++];
                        e.pair = k;
                        e.i = static_cast<std::uint32_t>(i);
                        e.j = j;
                        if constexpr (bridged) {
                            // Equal spheres (r_j/(r_i + r_j) = 1/2 exactly) share one value.
                            e.mobileI =
                                ri == rj ? equalMobile : LiquidBridge::mobileFraction(ri, rj);
                            e.mobileJ =
                                ri == rj ? equalMobile : LiquidBridge::mobileFraction(rj, ri);
                        } else {
                            e.mobileI = e.mobileJ = 0.0;
                        }
                    }
                }
                h.rateI = 0.0;
                h.rateJ = 0.0;
                h.transferContact = contact;
            }
        }
        activeCount_[static_cast<std::size_t>(t)] = na;
    }
    events_.clear();
    active_.clear();
    for (int t = 0; t < threads; ++t) {
        const auto& e = threadEvents_[static_cast<std::size_t>(t)];
        events_.insert(events_.end(), e.begin(), e.end());
        const auto& a = threadActive_[static_cast<std::size_t>(t)];
        active_.insert(
            active_.end(), a.begin(),
            a.begin() + static_cast<std::ptrdiff_t>(activeCount_[static_cast<std::size_t>(t)]));
    }
}

template <class Model>
void LiquidTransfer::applyEvents(const Model& /*model*/, core::Particles& p,
                                 neighbour::VerletList& list) {
    const std::size_t ne = events_.size();
    const auto hist = list.history();
    const auto& r = p.radius();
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
    for (const std::uint32_t q : demandedList_) {
        if (demand_[q] > film0_[q]) {
            limit_[q] = film0_[q] > 0.0 ? film0_[q] / demand_[q] : 0.0;
            ++stats_.limitedParticles;
        }
    }

    auto& film = p.liquid();
    for (std::size_t e = 0; e < ne; ++e) {
        const Event& ev = events_[e];
        const std::uint32_t i = ev.i, j = ev.j;
        neighbour::PairHistory& h = hist[ev.pair];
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
                h.bridgeRatio = neighbour::PairHistory{}.bridgeRatio;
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
}

template <class Model>
void LiquidTransfer::integrate(const Model& model, core::Particles& p, neighbour::VerletList& list,
                               double dt, int threads) {
    constexpr bool bridged = Model::formsBridges;
    const std::size_t n = p.size();
    const std::size_t na = active_.size();
    stats_.activePairs = na;
    if (na == 0) return;
    const auto hist = list.history();
    activeSlots_.resize(na);
    for (std::size_t a = 0; a < na; ++a) activeSlots_[a] = active_[a].pair;
    incidence_.build(list, activeSlots_, threads);
    const neighbour::PairIncidence& inc = incidence_;

    bridge_.resize(na);
    moveI_.assign(na, 0.0);
    moveJ_.assign(na, 0.0);
    double maxDiagonal = 0.0;
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
#pragma omp for schedule(static)
        for (std::size_t a = 0; a < na; ++a)
            if constexpr (bridged) bridge_[a] = hist[active_[a].pair].bridgeVolume;
                // Bound on the largest diagonal rate; forward Euler keeps every volume non-negative
                // for τ λ_max <= 1 (film of i loses at most τ λ L_i; a bridge at most 2 τ k V_b).
#pragma omp for schedule(static) reduction(max : maxDiagonal)
        for (std::size_t q = 0; q < n; ++q) {
            double sum = 0.0;
            for (std::uint32_t a = inc.rowBegin(q); a < inc.rowEnd(q); ++a)
                sum += bridged ? active_[a].mobileI : 1.0;
            for (const std::uint32_t a : inc.column(q)) sum += bridged ? active_[a].mobileJ : 1.0;
            maxDiagonal = std::max(maxDiagonal, sum);
        }
    }
    // Events of the step that continue as exchanges (C: a bridge that formed) start from the
    // volumes they moved.
    // Both lists are in list order: merge.
    for (std::size_t e = 0, a = 0; e < events_.size(); ++e) {
        while (a < na && active_[a].pair < events_[e].pair) ++a;
        if (a < na && active_[a].pair == events_[e].pair) {
            moveI_[a] = eventMoveI_[e];
            moveJ_[a] = eventMoveJ_[e];
            eventContinues_[e] = 1;
        }
    }

    double maxRate;
    if constexpr (bridged)
        maxRate = model.rateConstant() * std::max(2.0, maxDiagonal);
    else
        maxRate = model.transferCoefficient() * maxDiagonal;
    const double wanted = std::ceil(dt * maxRate / stageLimit);
    if (!(wanted <= maxSubSteps))
        throw std::runtime_error("LiquidTransfer: the transfer would need " +
                                 std::to_string(wanted) +
                                 " sub-steps per time step; reduce the time step or the rate");
    const int nsub = std::max(1, static_cast<int>(wanted));
    const double tau = dt / nsub;
    stats_.subSteps = nsub;

    auto& film = p.liquid();
    filmStage_.resize(n);
    bridgeStage_.resize(na);
    q1I_.resize(na);
    q1J_.resize(na);
    q2I_.resize(na);
    q2J_.resize(na);
    // Rates of every active pair from one state (films, bridges).
    auto stageRates = [&](const std::vector<double>& L, const std::vector<double>& vb,
                          std::vector<double>& qI, std::vector<double>& qJ, std::size_t a) {
        const ActivePair& e = active_[a];
        if constexpr (bridged) {
            const auto q = model.rates(L[e.i], L[e.j], vb[a], e.mobileI, e.mobileJ);
            qI[a] = q.intoI;
            qJ[a] = q.intoJ;
        } else {
            const double q = model.rate(L[e.i], L[e.j]);
            qI[a] = q;
            qJ[a] = -q;
        }
    };
    // L ← base + Σ over the particle's pairs of scale·dL, in the particle's fixed order.
    auto gather = [&](const std::vector<double>& base, std::vector<double>& out,
                      const std::vector<double>& dI, const std::vector<double>& dJ, double scale,
                      std::size_t q) {
        double v = base[q];
        for (std::uint32_t a = inc.rowBegin(q); a < inc.rowEnd(q); ++a) v += scale * dI[a];
        for (const std::uint32_t a : inc.column(q)) v += scale * dJ[a];
        out[q] = v;
    };

#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        for (int s = 0; s < nsub; ++s) {
            // Stage 1: forward Euler from the current state.
#pragma omp for schedule(static)
            for (std::size_t a = 0; a < na; ++a) {
                stageRates(film, bridge_, q1I_, q1J_, a);
                if constexpr (bridged)
                    bridgeStage_[a] = bridge_[a] - tau * (q1I_[a] + q1J_[a]);  // Eq. 23
            }
#pragma omp for schedule(static)
            for (std::size_t q = 0; q < n; ++q) gather(film, filmStage_, q1I_, q1J_, tau, q);
                // Stage 2 and the Heun average, written as per-pair increments so that the volume
                // each pair moves is known exactly: Δ = τ (Q(stage 0) + Q(stage 1)) / 2.
#pragma omp for schedule(static)
            for (std::size_t a = 0; a < na; ++a) {
                stageRates(filmStage_, bridgeStage_, q2I_, q2J_, a);
                const double dI = 0.5 * tau * (q1I_[a] + q2I_[a]);
                const double dJ = 0.5 * tau * (q1J_[a] + q2J_[a]);
                if constexpr (bridged) bridge_[a] -= dI + dJ;
                moveI_[a] += dI;
                moveJ_[a] += dJ;
                q2I_[a] = dI;
                q2J_[a] = dJ;
            }
#pragma omp for schedule(static)
            for (std::size_t q = 0; q < n; ++q) gather(film, film, q2I_, q2J_, 1.0, q);
        }
        const double inv = 1.0 / dt;
#pragma omp for schedule(static)
        for (std::size_t a = 0; a < na; ++a) {
            neighbour::PairHistory& h = hist[active_[a].pair];
            if constexpr (bridged) h.bridgeVolume = bridge_[a];
            h.rateI = moveI_[a] * inv;
            h.rateJ = moveJ_[a] * inv;
        }
    }
}

template <class Model>
void LiquidTransfer::apply(const Model& model, core::Particles& p, const core::LeesEdwardsBox& box,
                           neighbour::VerletList& list, double dt) {
    if (!(dt > 0.0)) throw std::invalid_argument("LiquidTransfer: time step must be positive");
    if (list.offsets().size() != p.size() + 1)
        throw std::logic_error("LiquidTransfer: neighbour list not built for these particles");
    stats_ = Statistics{};
    const auto hist = list.history();
    if constexpr (std::is_same_v<Model, NoLiquid>) {
        for (auto& h : hist) h.rateI = h.rateJ = 0.0;
        return;
    } else {
        const std::size_t n = p.size();
        const int threads =
            std::max(1, std::min<int>(list.threads(), static_cast<int>(n / 64) + 1));
        const auto& film = p.liquid();
        const auto& r = p.radius();
        film0_.assign(film.begin(), film.end());
        thickness_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            thickness_[i] = LiquidBridge::filmThickness(film0_[i], r[i]);
        if (demand_.size() != n) {
            demand_.assign(n, 0.0);
            limit_.assign(n, 1.0);
            demanded_.assign(n, 0);
        }
        classify(model, p, box, list, threads);
        eventContinues_.assign(events_.size(), 0);
        if constexpr (Model::exchangesAtSeparation || Model::formsBridges)
            applyEvents(model, p, list);
        if constexpr (Model::continuous) integrate(model, p, list, dt, threads);
        // Rates of the events that did not continue as exchanges.
        const double inv = 1.0 / dt;
        for (std::size_t e = 0; e < events_.size(); ++e) {
            if (eventContinues_[e]) continue;
            neighbour::PairHistory& h = hist[events_[e].pair];
            h.rateI = eventMoveI_[e] * inv;
            h.rateJ = eventMoveJ_[e] * inv;
        }
    }
}

void LiquidTransfer::apply(const LiquidModel& model, core::Particles& p,
                           const core::LeesEdwardsBox& box, neighbour::VerletList& list,
                           double dt) {
    std::visit([&](const auto& m) { apply(m, p, box, list, dt); }, model);
}

double LiquidTransfer::interactionRange(const LiquidModel& model, const core::Particles& p) {
    return std::visit([&](const auto& m) { return m.interactionRange(p); }, model);
}

template void LiquidTransfer::apply(const NoLiquid&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double);
template void LiquidTransfer::apply(const ModelA&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double);
template void LiquidTransfer::apply(const ModelB1&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double);
template void LiquidTransfer::apply(const ModelB2&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double);
template void LiquidTransfer::apply(const ModelC&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double);

}  // namespace pendular::transfer
