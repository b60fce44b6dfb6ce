// The per-step heat conduction pass over the neighbour list (physics.md §5).
#include "transfer/HeatTransfer.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace pendular::transfer {

namespace {
std::size_t blockStart(std::size_t n, int t, int threads) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
}
}  // namespace

template <class Model>
void HeatTransfer::apply(const Model& model, core::Particles& p, const core::LeesEdwardsBox& box,
                         const neighbour::VerletList& list, double dt) {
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
        const auto off = list.offsets();
        const auto nb = list.neighbours();
        const Vec3* x = p.position().data();
        const double* r = p.radius().data();
        const auto& m = p.mass();
        const double cp = model.heatCapacity();
        const int threads =
            std::max(1, std::min<int>(list.threads(), static_cast<int>(n / 64) + 1));

        // Freeze the contact graph (δ > 0, Eq. 1) and its conductances C K δ (Eq. 24); rows in
        // blocks per thread, concatenated in list order.
        threadActive_.resize(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads) if (threads > 1)
        {
            const int t = threads > 1 ? omp_get_thread_num() : 0;
            auto& active = threadActive_[static_cast<std::size_t>(t)];
            active.clear();
            const std::size_t i1 = blockStart(n, t + 1, threads);
            for (std::size_t i = blockStart(n, t, threads); i < i1; ++i) {
                const Vec3 xi = x[i];
                for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
                    const std::uint32_t j = nb[k];
                    Vec3 d = xi - x[j];
                    box.minimumImage(d);
                    const double sum = r[i] + r[j];
                    const double d2 = d.squaredNorm();
                    // Clearly apart: no square root.
                    if (d2 > sum * sum * (1.0 + 1e-12)) continue;
                    const double overlap = r[i] + r[j] - std::sqrt(d2);
                    if (overlap > 0.0)
                        active.push_back(
                            {k, static_cast<std::uint32_t>(i), j, model.conductance(overlap)});
                }
            }
        }
        active_.clear();
        for (const auto& a : threadActive_) active_.insert(active_.end(), a.begin(), a.end());
        if (active_.empty()) return;
        const std::size_t na = active_.size();
        slots_.resize(na);
        for (std::size_t a = 0; a < na; ++a) slots_[a] = active_[a].pair;
        incidence_.build(list, slots_, threads);
        const neighbour::PairIncidence& inc = incidence_;

        // Largest diagonal rate Σ_j g_ij/(m_i c_p); forward Euler stays in range below 1/τ.
        double maxRate = 0.0;
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static) \
    reduction(max                                                               \
              : maxRate)
        for (std::size_t q = 0; q < n; ++q) {
            double sum = 0.0;
            for (std::uint32_t a = inc.rowBegin(q); a < inc.rowEnd(q); ++a)
                sum += active_[a].conductance;
            for (const std::uint32_t a : inc.column(q)) sum += active_[a].conductance;
            maxRate = std::max(maxRate, sum / (m[q] * cp));
        }
        const double wanted = std::ceil(dt * maxRate / stageLimit);
        if (!(wanted <= maxSubSteps))
            throw std::runtime_error("HeatTransfer: conduction would need " +
                                     std::to_string(wanted) +
                                     " sub-steps per time step; reduce the time step or K");
        const int nsub = std::max(1, static_cast<int>(wanted));
        const double tau = dt / nsub;
        subSteps_ = nsub;

        auto& theta = p.temperature();
        stage_.resize(n);
        q1_.resize(na);
        q2_.resize(na);
        moved_.assign(na, 0.0);
        // θ ← base + Σ over the particle's contacts of the energy it receives / (m c_p), in a
        // fixed order (its row, then its column); dE[a] is the energy into the pair's i.
        auto gather = [&](const std::vector<double>& base, std::vector<double>& out,
                          const std::vector<double>& e, std::size_t q) {
            double v = base[q];
            for (std::uint32_t a = inc.rowBegin(q); a < inc.rowEnd(q); ++a) v += e[a] / m[q];
            for (const std::uint32_t a : inc.column(q)) v -= e[a] / m[q];
            out[q] = v;
        };
#pragma omp parallel num_threads(threads) if (threads > 1)
        {
            for (int s = 0; s < nsub; ++s) {
                // g (θ_j − θ_i) per pair [W/K · 1], from one state; e = energy / (c_p T_ref).
#pragma omp for schedule(static)
                for (std::size_t a = 0; a < na; ++a) {
                    q1_[a] = active_[a].conductance * (theta[active_[a].j] - theta[active_[a].i]);
                    q2_[a] = tau * q1_[a] / cp;
                }
#pragma omp for schedule(static)
                for (std::size_t q = 0; q < n; ++q) gather(theta, stage_, q2_, q);
#pragma omp for schedule(static)
                for (std::size_t a = 0; a < na; ++a) {
                    const double q2 =
                        active_[a].conductance * (stage_[active_[a].j] - stage_[active_[a].i]);
                    const double flow = 0.5 * tau * (q1_[a] + q2);  // [J/K], Heun average
                    moved_[a] += flow;
                    q2_[a] = flow / cp;
                }
#pragma omp for schedule(static)
                for (std::size_t q = 0; q < n; ++q) gather(theta, theta, q2_, q);
            }
        }
        const double scale = model.referenceTemperature() / dt;
        for (std::size_t a = 0; a < na; ++a) rates_[active_[a].pair] = moved_[a] * scale;
    }
}

void HeatTransfer::apply(const HeatModel& model, core::Particles& p,
                         const core::LeesEdwardsBox& box, const neighbour::VerletList& list,
                         double dt) {
    std::visit([&](const auto& m) { apply(m, p, box, list, dt); }, model);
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
                                  const neighbour::VerletList&, double);
template void HeatTransfer::apply(const HeatConduction&, core::Particles&,
                                  const core::LeesEdwardsBox&, const neighbour::VerletList&,
                                  double);

}  // namespace pendular::transfer
