// The per-step heat conduction pass over the neighbour list (docs/physics.md §5).
#include "transfer/heat/HeatTransfer.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "transfer/SspRk2.hpp"

namespace pendular::transfer {

template <class Model>
void HeatTransfer::apply(const Model& model, core::Particles& p, const core::LeesEdwardsBox& box,
                         const neighbour::VerletList& list, double dt,
                         const neighbour::NearPairs* near) {
    if (!(dt > 0.0)) throw std::invalid_argument("HeatTransfer: time step must be positive");
    if (list.offsets().size() != p.size() + 1)
        throw std::logic_error("HeatTransfer: neighbour list not built for these particles");
    const std::size_t np = list.pairCount();
    rates_.assign(np, 0.0);
    subSteps_ = 0;
    if constexpr (std::is_same_v<Model, NoHeat>) {
        return;
    } else {
        const std::size_t n = p.size();
        const auto rows = list.pairRows();
        const auto nb = list.neighbours();
        const Vec3* x = p.position().data();
        const double* r = p.radius().data();
        const double* m = p.mass().data();
        const double cp = model.heatCapacity();
        // The pairs that can touch: those near contact if given (every touching pair is among
        // them), else all.
        const std::size_t nc = near ? near->slots.size() : np;
        const std::uint32_t* cand = near ? near->slots.data() : nullptr;
        const int threads = passThreads_.forPairs(list.threads(), nc);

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
                const double d2 = box.squaredDistance(x[i], x[j]);
                // Clearly apart: no square root.
                if (d2 > sum * sum * (1.0 + 1e-12)) continue;
                const double overlap = r[i] + r[j] - std::sqrt(d2);
                if (overlap > 0.0) active[na++] = {k, i, j, model.conductance(overlap)};
            }
            active_.setCount(t, na);
        }
        active_.gather();
        if (active_.empty()) return;
        const std::size_t na = active_.size();
        const ActivePair* __restrict act = active_.data();

        // Largest diagonal rate Σ_j g_ij/(m_i c_p); forward Euler stays in range below 1/τ. The
        // sums only grow: their maximum is tracked as they are formed.
        diagonal_.assign(n, 0.0);
        double maxRate = 0.0;
        for (std::size_t a = 0; a < na; ++a) {
            const ActivePair& e = act[a];
            const double si = diagonal_[e.i] += e.conductance;
            const double sj = diagonal_[e.j] += e.conductance;
            maxRate = std::max(maxRate, std::max(si / (m[e.i] * cp), sj / (m[e.j] * cp)));
        }
        const int nsub = SspRk2::subSteps(dt, maxRate, "HeatTransfer: conduction", "K");
        subSteps_ = nsub;

        double* __restrict theta = p.temperature().data();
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
            });
        const double scale = model.referenceTemperature() / dt;
        for (std::size_t a = 0; a < na; ++a) rates_[act[a].pair] = moved[a] * scale;
    }
}

void HeatTransfer::apply(const HeatModel& model, core::Particles& p,
                         const core::LeesEdwardsBox& box, const neighbour::VerletList& list,
                         double dt, const neighbour::NearPairs* near) {
    std::visit([&](const auto& m) { apply(m, p, box, list, dt, near); }, model);
}

double HeatTransfer::thermalEnergy(const core::Particles& p, double heatCapacity,
                                   double referenceTemperature) {
    double sum = 0.0, carry = 0.0;  // Neumaier
    const auto& theta = p.temperature();
    const auto& m = p.mass();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double v = m[i] * heatCapacity * theta[i] * referenceTemperature;
        const double t = sum + v;
        carry += std::abs(sum) >= std::abs(v) ? (sum - t) + v : (v - t) + sum;
        sum = t;
    }
    return sum + carry;
}

template void HeatTransfer::apply(const NoHeat&, core::Particles&, const core::LeesEdwardsBox&,
                                  const neighbour::VerletList&, double,
                                  const neighbour::NearPairs*);
template void HeatTransfer::apply(const HeatConduction&, core::Particles&,
                                  const core::LeesEdwardsBox&, const neighbour::VerletList&, double,
                                  const neighbour::NearPairs*);

}  // namespace pendular::transfer
