// A random bed with its Verlet list, for the tests of the pair loop's parts (PairScreening,
// RowBlocks, InnerList, NearPairCollector).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "core/Vector.hpp"
#include "neighbour/VerletList.hpp"
#include "solver/PairScreening.hpp"

namespace pendular::solver::test {

constexpr double kD = 1e-3;  // d_p [m]
constexpr double kDensity = 1000.0;

/// n spheres of radii in [0.4, 0.6] d_p at uniform random positions (overlaps of any depth:
/// the parts do not care) in a Lees–Edwards box of edge h, γ = 20 1/s, offset 0.3 h, with
/// random velocities and spins; spatially sorted as the solver sorts, then listed with skin
/// 0.2 d_p and interaction range `range`.
struct RandomBed {
    RandomBed(std::size_t n, double h, double range, std::uint64_t seed)
        : box(h, 20.0), list(0.2 * kD), range(range) {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3 x(u(rng) * h, u(rng) * h, u(rng) * h);
            particles.add(static_cast<std::int64_t>(i), x, (0.4 + 0.2 * u(rng)) * kD, kDensity);
            particles.velocity()[i] = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
            particles.angularVelocity()[i] = 1e3 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        }
        box.setOffset(0.3 * h);
        list.build(particles, box, 0.0, range);
        particles.reorder(list.cellOrder(particles, box));
        list.build(particles, box, 0.0, range);
        touched.assign(list.pairCount(), 0);
        held.assign(list.pairCount(), 0);
        nearDistance2.assign(list.pairCount(), 0.0);
        force.assign(n, Vec3::Zero());
        torque.assign(n, Vec3::Zero());
    }

    /// The screening's input on this bed (predicted velocities = the velocities).
    PairScreening::Input input(std::uint32_t* near = nullptr) {
        return {.x = particles.position().data()->data(),
                .r = particles.radius().data(),
                .nb = list.neighbours().data(),
                .rows = list.pairRows().data(),
                .touched = touched.data(),
                .hist = list.history().data(),
                .box = box,
                .near = near,
                .nearDistance2 = nearDistance2.data(),
                .range = range,
                .held = held.data(),
                .vp = particles.velocity().data(),
                .wp = particles.angularVelocity().data(),
                .f = force.data(),
                .t = torque.data(),
                .im = particles.inverseMass().data(),
                .pairEnd = static_cast<std::uint32_t>(list.pairCount()),
                .ownEnd = static_cast<std::uint32_t>(particles.size())};
    }

    /// The minimum-image separation of listed pair k, x_i − x_j, by core::LeesEdwardsBox, and
    /// the image's velocity correction of (v_i − v_j)_x.
    Vec3 separation(std::size_t k, double* dvx = nullptr) const {
        const auto& x = particles.position();
        Vec3 d = x[list.pairRows()[k]] - x[list.neighbours()[k]];
        double dv = 0.0;
        box.minimumImage(d, dv);
        if (dvx) *dvx = dv;
        return d;
    }
    double radiusSum(std::size_t k) const {
        const auto& r = particles.radius();
        return r[list.pairRows()[k]] + r[list.neighbours()[k]];
    }

    core::Particles particles;
    core::LeesEdwardsBox box;
    neighbour::VerletList list;
    double range;
    std::vector<std::uint8_t> touched;  // the solver's copy of PairHistory::touched
    std::vector<std::uint8_t> held;     // the solver's held pairs (none here)
    std::vector<double> nearDistance2;  // the near pairs' |d|²
    std::vector<Vec3> force, torque;
};

}  // namespace pendular::solver::test
