// Liquid bridge forces on the bridged pairs of the pair loop, in contact and beyond it.
#include "solver/BridgePass.hpp"

#include <cmath>
#include <type_traits>
#include <variant>

#include "cohesion/BridgeForce.hpp"

namespace pendular::solver {

BridgePass::BridgePass(const cohesion::CapillaryModel& capillary,
                       const cohesion::ViscousModel& viscous)
    : capillary_(capillary), viscous_(viscous) {
    const bool none = std::holds_alternative<cohesion::NoCapillaryForce>(capillary) &&
                      std::holds_alternative<cohesion::NoViscousForce>(viscous);
    if (none) return;
    run_ = std::visit(
        [](const auto& c, const auto& v) -> Run {
            return &run<std::decay_t<decltype(c)>, std::decay_t<decltype(v)>>;
        },
        capillary_, viscous_);
}

template <class Capillary, class Viscous>
void BridgePass::run(const BridgePass& pass, const Input& in, const std::uint32_t* slots,
                     std::size_t n, Vec3* f, Vec3* bf, std::uint32_t ownEnd, Sums* sums) {
    const auto capillary = std::get<Capillary>(pass.capillary_).kernel();
    const auto viscous = std::get<Viscous>(pass.viscous_).kernel();
    for (std::size_t c = 0; c < n; ++c) {
        const std::uint32_t k = slots[c];
        const neighbour::PairHistory& h = in.hist[k];
        if (!h.hasBridge) continue;
        const std::uint32_t a = in.rows[k], b = in.nb[k];
        double dx = in.x[3 * a] - in.x[3 * b], dy = in.x[3 * a + 1] - in.x[3 * b + 1],
               dz = in.x[3 * a + 2] - in.x[3 * b + 2];
        const double sy = in.box.batchMinimumImage(dx, dy, dz);
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        const Vec3 d(dx, dy, dz);
        const Vec3 normal = d / dist;
        Vec3 rv = in.vp[a] - in.vp[b];
        rv.x() -= sy * in.box.imageVelocity();
        const cohesion::BridgeLane lane{.separation = dist - in.r[a] - in.r[b],
                                        .bridgeVolume = h.bridgeVolume,
                                        .ri = in.r[a],
                                        .rj = in.r[b],
                                        .normalVelocity = rv.dot(normal)};
        const cohesion::BridgeForce bridge = cohesion::BridgeForce::of(capillary, viscous, lane);
        if (!bridge.acts()) continue;
        const Vec3 force = bridge.normal() * normal;
        f[a] += force;
        if (b < ownEnd)
            f[b] -= force;
        else
            bf[b - ownEnd] -= force;
        if (sums) {
            sums->virial += d * force.transpose();
            sums->capillary += bridge.capillary;
            ++sums->bridges;
        }
    }
}

}  // namespace pendular::solver
