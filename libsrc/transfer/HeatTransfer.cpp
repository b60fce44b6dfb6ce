// The per-step heat conduction pass over the neighbour list (physics.md §5).
#include "transfer/HeatTransfer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace pendular::transfer {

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
        const auto& x = p.position();
        const auto& r = p.radius();
        const auto& m = p.mass();
        const double cp = model.heatCapacity();

        // Freeze the contact graph (δ > 0, Eq. 1) and its conductances C K δ (Eq. 24).
        active_.clear();
        for (std::size_t i = 0; i < n; ++i) {
            for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
                const std::uint32_t j = nb[k];
                Vec3 d = x[i] - x[j];
                box.minimumImage(d);
                const double overlap = r[i] + r[j] - d.norm();
                if (overlap > 0.0)
                    active_.push_back(
                        {k, static_cast<std::uint32_t>(i), j, model.conductance(overlap)});
            }
        }
        if (active_.empty()) return;
        const std::size_t na = active_.size();

        // Largest diagonal rate Σ_j g_ij/(m_i c_p); forward Euler stays in range below 1/τ.
        diagonal_.assign(n, 0.0);
        for (const auto& a : active_) {
            diagonal_[a.i] += a.conductance;
            diagonal_[a.j] += a.conductance;
        }
        double maxRate = 0.0;
        for (std::size_t i = 0; i < n; ++i) maxRate = std::max(maxRate, diagonal_[i] / (m[i] * cp));
        const double wanted = std::ceil(dt * maxRate / stageLimit);
        if (!(wanted <= maxSubSteps))
            throw std::runtime_error("HeatTransfer: conduction would need " +
                                     std::to_string(wanted) +
                                     " sub-steps per time step; reduce the time step or K");
        const int nsub = std::max(1, static_cast<int>(wanted));
        const double tau = dt / nsub;
        subSteps_ = nsub;

        auto& theta = p.temperature();
        q1_.resize(na);
        q2_.resize(na);
        moved_.assign(na, 0.0);
        // g (θ_j − θ_i) per pair [W/K · 1], from one state.
        auto stageRates = [&](const std::vector<double>& t, std::vector<double>& q) {
            for (std::size_t a = 0; a < na; ++a)
                q[a] = active_[a].conductance * (t[active_[a].j] - t[active_[a].i]);
        };
        for (int s = 0; s < nsub; ++s) {
            stageRates(theta, q1_);
            stage_.assign(theta.begin(), theta.end());
            for (std::size_t a = 0; a < na; ++a) {
                const double e = tau * q1_[a] / cp;  // energy / (c_p T_ref) moved into i
                stage_[active_[a].i] += e / m[active_[a].i];
                stage_[active_[a].j] -= e / m[active_[a].j];
            }
            stageRates(stage_, q2_);
            for (std::size_t a = 0; a < na; ++a) {
                const double flow = 0.5 * tau * (q1_[a] + q2_[a]);  // [J/K], Heun average
                const double e = flow / cp;
                theta[active_[a].i] += e / m[active_[a].i];
                theta[active_[a].j] -= e / m[active_[a].j];
                moved_[a] += flow;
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
