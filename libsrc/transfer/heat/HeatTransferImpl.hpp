// The heat conduction pass for any host (HeatTransfer.hpp): included by the sources that
// instantiate it (HeatTransfer.cpp for pendular's BoxHost, a host's own source for its host).
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "transfer/SspRk2.hpp"
#include "transfer/heat/HeatTransfer.hpp"

namespace pendular::transfer {

template <class Model, TransferHostType Host>
void HeatTransfer::apply(const Model& model, const Host& host, TransferParticles p, PairSlots pairs,
                         double dt, const neighbour::NearPairs* near) {
    if (!(dt > 0.0)) throw std::invalid_argument("HeatTransfer: time step must be positive");
    const std::size_t np = pairs.size();
    rates_.assign(np, 0.0);
    subSteps_ = 0;
    if constexpr (std::is_same_v<Model, NoHeat>) {
        return;
    } else {
        const std::size_t n = p.size();
        const auto rows = pairs.first;
        const auto nb = pairs.second;
        const Vec3* x = p.position.data();
        const double* r = p.radius.data();
        const double* m = p.mass.data();
        const double cp = model.heatCapacity();
        // The pairs that can touch: those near contact if given (every touching pair is among
        // them), else all.
        const std::size_t nc = near ? near->slots.size() : np;
        const std::uint32_t* cand = near ? near->slots.data() : nullptr;
        const int threads = passThreads_.forPairs(pairs.threads, nc);

        // Freeze the contact graph (δ > 0, Eq. 1) and its conductances C K δ (Eq. 24); blocks
        // of candidates per thread, concatenated in list order.
        active_.prepare(nc, threads);
#pragma omp parallel num_threads(threads) if (threads > 1)
        {
            const int t = threads > 1 ? omp_get_thread_num() : 0;
            ActivePair* active = active_.block(t);
            std::size_t na = 0;
            const std::size_t c1 = active_.first(t + 1);
            for (std::size_t c = active_.first(t); c < c1; ++c) {
                const auto k = cand ? cand[c] : static_cast<std::uint32_t>(c);
                const std::uint32_t i = rows[k], j = nb[k];
                const double sum = r[i] + r[j];
                const double d2 = host.squaredDistance(x[i], x[j]);
                // Clearly apart: no square root.
                if (d2 > sum * sum * (1.0 + 1e-12)) continue;
                const double overlap = r[i] + r[j] - std::sqrt(d2);
                if (overlap > 0.0) active[na++] = {k, i, j, model.conductance(overlap)};
            }
            active_.setCount(t, na);
        }
        active_.gather();
        const std::size_t na = active_.size();
        const ActivePair* __restrict act = active_.data();

        // Largest diagonal rate Σ_j g_ij/(m_i c_p); forward Euler stays in range below 1/τ. The
        // sums only grow: their maximum is tracked as they are formed. A rank without contacts
        // takes part with 0 (a contact's rate is positive): all ranks run the same sub-steps,
        // or, when no rank has a contact, none.
        if (na > 0) diagonal_.assign(n, 0.0);
        double maxRate = 0.0;
        for (std::size_t a = 0; a < na; ++a) {
            const ActivePair& e = act[a];
            const double si = diagonal_[e.i] += e.conductance;
            const double sj = diagonal_[e.j] += e.conductance;
            maxRate = std::max(maxRate, std::max(si / (m[e.i] * cp), sj / (m[e.j] * cp)));
        }
        maxRate = host.globalMax(maxRate);
        if (maxRate == 0.0) return;
        const int nsub = SspRk2::subSteps(dt, maxRate, "HeatTransfer: conduction", "K");
        subSteps_ = nsub;

        double* __restrict theta = p.scalar.data();
        stage_.resize(n);
        double* __restrict stage = stage_.data();
        q1_.resize(na);
        moved_.assign(na, 0.0);
        double* __restrict q1 = q1_.data();
        double* __restrict moved = moved_.data();
        // Every temperature adds the energy of its contacts in list order (one serial pass per
        // stage: the same result for every thread count).
        SspRk2::integrate(
            dt, nsub,
            [&](double tau) {
                // Stage 1: g (θ_j − θ_i) per pair [W/K · 1] from the current state.
                std::copy(theta, theta + n, stage);
                for (std::size_t a = 0; a < na; ++a) {
                    const ActivePair& e = act[a];
                    q1[a] = e.conductance * (theta[e.j] - theta[e.i]);
                    const double de = tau * q1[a] / cp;  // energy into i / (c_p T_ref)
                    stage[e.i] += de / m[e.i];
                    stage[e.j] -= de / m[e.j];
                }
                host.refreshGhosts(stage);
            },
            [&](double tau, bool) {
                // Stage 2 and the Heun average.
                for (std::size_t a = 0; a < na; ++a) {
                    const ActivePair& e = act[a];
                    const double q2 = e.conductance * (stage[e.j] - stage[e.i]);
                    const double flow = 0.5 * tau * (q1[a] + q2);  // [J/K]
                    moved[a] += flow;
                    theta[e.i] += flow / cp / m[e.i];
                    theta[e.j] -= flow / cp / m[e.j];
                }
                host.refreshGhosts(theta);
            });
        const double scale = model.referenceTemperature() / dt;
        for (std::size_t a = 0; a < na; ++a) rates_[act[a].pair] = moved[a] * scale;
    }
}

template <TransferHostType Host>
void HeatTransfer::apply(const HeatModel& model, const Host& host, TransferParticles p,
                         PairSlots pairs, double dt, const neighbour::NearPairs* near) {
    std::visit([&](const auto& m) { apply(m, host, p, pairs, dt, near); }, model);
}

}  // namespace pendular::transfer
