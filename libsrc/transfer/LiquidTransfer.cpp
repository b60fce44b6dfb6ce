// The per-step liquid transfer pass over the neighbour list (physics.md §4).
#include "transfer/LiquidTransfer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "transfer/LiquidBridge.hpp"

namespace pendular::transfer {

namespace {
enum Event : std::uint8_t { noEvent, exchangeEvent, formationEvent, ruptureEvent };
}  // namespace

void LiquidTransfer::geometry(const core::Particles& p, const core::LeesEdwardsBox& box,
                              const neighbour::VerletList& list) {
    const std::size_t n = p.size();
    const std::size_t np = list.pairCount();
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    const auto& x = p.position();
    const auto& r = p.radius();
    pairI_.resize(np);
    separation_.resize(np);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            const std::uint32_t j = nb[k];
            Vec3 d = x[i] - x[j];
            box.minimumImage(d);
            pairI_[k] = static_cast<std::uint32_t>(i);
            separation_[k] = d.norm() - r[i] - r[j];  // s_c = −δ (Eqs. 1, 18)
        }
    }
    const auto& film = p.liquid();
    film0_.assign(film.begin(), film.end());
    thickness_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        thickness_[i] = LiquidBridge::filmThickness(film0_[i], r[i]);
}

template <class Model>
void LiquidTransfer::events(const Model& model, core::Particles& p, neighbour::VerletList& list) {
    const std::size_t n = p.size();
    const std::size_t np = list.pairCount();
    const auto nb = list.neighbours();
    const auto hist = list.history();
    const auto& r = p.radius();
    event_.assign(np, noEvent);
    takeI_.assign(np, 0.0);
    takeJ_.assign(np, 0.0);
    demand_.assign(n, 0.0);

    // Decide every event from the state at the start of the step.
    for (std::size_t k = 0; k < np; ++k) {
        const std::uint32_t i = pairI_[k], j = nb[k];
        const neighbour::PairHistory& h = hist[k];
        const double s = separation_[k];
        bool takes = false;
        if constexpr (Model::exchangesAtSeparation) {
            // B1: the first step without contact after a contact (Eqs. 12–13).
            if (h.transferContact && !(s < 0.0)) {
                event_[k] = exchangeEvent;
                takes = true;
            }
        } else if constexpr (Model::formsBridges) {
            const double reach = thickness_[i] + thickness_[j];
            if (h.hasBridge) {
                // Rupture beyond max(s_r(V_b), h_i + h_j) (Eq. 17, physics.md §4 Decision).
                if (s > std::max(model.ruptureDistance(h.bridgeVolume), reach))
                    event_[k] = ruptureEvent;
            } else if (s <= reach) {
                event_[k] = formationEvent;
                takes = !Model::continuous;  // B2 fills at once; C starts empty (V_b,0 = 0)
            }
        }
        if (takes) {
            // V_b,i = L_i φ_mobile,i / 2 (Eqs. 13, 22), from the films at the start of the step.
            takeI_[k] =
                LiquidBridge::contribution(film0_[i], LiquidBridge::mobileFraction(r[i], r[j]));
            takeJ_[k] =
                LiquidBridge::contribution(film0_[j], LiquidBridge::mobileFraction(r[j], r[i]));
            demand_[i] += takeI_[k];
            demand_[j] += takeJ_[k];
        }
    }

    // A particle asked for more than its film (several bridges forming or contacts ending at
    // once) gives each of them the same fraction of what they asked, so its film ends at zero
    // instead of below.
    limit_.assign(n, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (demand_[i] > film0_[i]) {
            limit_[i] = film0_[i] > 0.0 ? film0_[i] / demand_[i] : 0.0;
            ++stats_.limitedParticles;
        }
    }

    auto& film = p.liquid();
    for (std::size_t k = 0; k < np; ++k) {
        if (event_[k] == noEvent) continue;
        const std::uint32_t i = pairI_[k], j = nb[k];
        neighbour::PairHistory& h = hist[k];
        const double ti = limit_[i] * takeI_[k];
        const double tj = limit_[j] * takeJ_[k];
        double dI = 0.0, dJ = 0.0;
        switch (event_[k]) {
            case exchangeEvent: {
                // L_i ← L_i − V_b,i + n (V_b,i + V_b,j), L_j likewise with 1 − n (Eq. 12).
                const double vb = ti + tj;
                const double gi = LiquidBridge::redistributionRatio(r[i], r[j]) * vb;
                dI = gi - ti;
                dJ = (vb - gi) - tj;
                ++stats_.exchanges;
                break;
            }
            case formationEvent:
                h.hasBridge = true;
                h.bridgeVolume = ti + tj;
                h.bridgeRatio = LiquidBridge::redistributionRatio(r[i], r[j]);
                dI = -ti;
                dJ = -tj;
                ++stats_.formations;
                break;
            case ruptureEvent: {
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
            default:
                break;
        }
        film[i] += dI;
        film[j] += dJ;
        moveI_[k] += dI;
        moveJ_[k] += dJ;
    }
    // A film scaled to give exactly all it had can end a rounding error below zero.
    for (std::size_t i = 0; i < n; ++i)
        if (limit_[i] < 1.0 && film[i] < 0.0) film[i] = 0.0;
}

template <class Model>
void LiquidTransfer::integrate(const Model& model, core::Particles& p, neighbour::VerletList& list,
                               double dt) {
    constexpr bool bridged = Model::formsBridges;
    const std::size_t n = p.size();
    const std::size_t np = list.pairCount();
    const auto nb = list.neighbours();
    const auto hist = list.history();
    const auto& r = p.radius();

    // Freeze the graph of exchanging pairs for the step.
    active_.clear();
    for (std::size_t k = 0; k < np; ++k) {
        const std::uint32_t i = pairI_[k], j = nb[k];
        ActivePair a{static_cast<std::uint32_t>(k), i, j, 0.0, 0.0};
        if constexpr (bridged) {
            if (!hist[k].hasBridge) continue;
            a.mobileI = LiquidBridge::mobileFraction(r[i], r[j]);
            a.mobileJ = LiquidBridge::mobileFraction(r[j], r[i]);
        } else {
            if (!(separation_[k] < 0.0)) continue;
        }
        active_.push_back(a);
    }
    stats_.activePairs = active_.size();
    if (active_.empty()) return;
    const std::size_t na = active_.size();

    // Bound on the largest diagonal rate; forward Euler keeps every volume non-negative for
    // τ λ_max <= 1 (film of i loses at most τ λ L_i; a bridge at most 2 τ k V_b).
    diagonal_.assign(n, 0.0);
    for (const auto& a : active_) {
        if constexpr (bridged) {
            diagonal_[a.i] += a.mobileI;
            diagonal_[a.j] += a.mobileJ;
        } else {
            diagonal_[a.i] += 1.0;
            diagonal_[a.j] += 1.0;
        }
    }
    const double maxDiagonal = *std::max_element(diagonal_.begin(), diagonal_.end());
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
    bridge_.resize(na);
    bridgeStage_.resize(na);
    q1I_.resize(na);
    q1J_.resize(na);
    q2I_.resize(na);
    q2J_.resize(na);
    if constexpr (bridged)
        for (std::size_t a = 0; a < na; ++a) bridge_[a] = hist[active_[a].pair].bridgeVolume;

    // Rates of every active pair from one state (films, bridges).
    auto stageRates = [&](const std::vector<double>& L, const std::vector<double>& vb,
                          std::vector<double>& qI, std::vector<double>& qJ) {
        for (std::size_t a = 0; a < na; ++a) {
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
        }
    };

    for (int s = 0; s < nsub; ++s) {
        // Stage 1: forward Euler from the current state.
        stageRates(film, bridge_, q1I_, q1J_);
        filmStage_.assign(film.begin(), film.end());
        if constexpr (bridged) bridgeStage_ = bridge_;
        for (std::size_t a = 0; a < na; ++a) {
            const ActivePair& e = active_[a];
            filmStage_[e.i] += tau * q1I_[a];
            filmStage_[e.j] += tau * q1J_[a];
            if constexpr (bridged) bridgeStage_[a] -= tau * (q1I_[a] + q1J_[a]);  // Eq. 23
        }
        // Stage 2 and the Heun average, written as per-pair increments so that the volume each
        // pair moves is known exactly: Δ = τ (Q(stage 0) + Q(stage 1)) / 2.
        stageRates(filmStage_, bridgeStage_, q2I_, q2J_);
        for (std::size_t a = 0; a < na; ++a) {
            const ActivePair& e = active_[a];
            const double dI = 0.5 * tau * (q1I_[a] + q2I_[a]);
            const double dJ = 0.5 * tau * (q1J_[a] + q2J_[a]);
            film[e.i] += dI;
            film[e.j] += dJ;
            if constexpr (bridged) bridge_[a] -= dI + dJ;
            moveI_[e.pair] += dI;
            moveJ_[e.pair] += dJ;
        }
    }
    if constexpr (bridged)
        for (std::size_t a = 0; a < na; ++a) hist[active_[a].pair].bridgeVolume = bridge_[a];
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
        const std::size_t np = list.pairCount();
        geometry(p, box, list);
        moveI_.assign(np, 0.0);
        moveJ_.assign(np, 0.0);
        if constexpr (Model::exchangesAtSeparation || Model::formsBridges) events(model, p, list);
        if constexpr (Model::continuous) integrate(model, p, list, dt);
        const double inv = 1.0 / dt;
        for (std::size_t k = 0; k < np; ++k) {
            hist[k].rateI = moveI_[k] * inv;
            hist[k].rateJ = moveJ_[k] * inv;
            hist[k].transferContact = separation_[k] < 0.0;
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
