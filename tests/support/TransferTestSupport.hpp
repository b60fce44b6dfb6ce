// Small particle systems shared by the transfer tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "neighbour/VerletList.hpp"
#include "transfer/liquid/LiquidBridge.hpp"

namespace pendular::transfer::test {

inline constexpr double dp = 1e-3;       // particle diameter [m]
inline constexpr double rho = 1000.0;    // density [kg/m^3]
inline constexpr double epsilon = 1e-3;  // ε of Eq. 37
/// L_p,0 = (π/2) ε d_p³ (Eq. 37).
inline constexpr double lp0 = 0.5 * std::numbers::pi * epsilon * dp * dp * dp;
/// Film thickness of L_p,0 on a sphere of diameter d_p: h_0 = ε d_p / 2.
inline constexpr double h0 = 0.5 * epsilon * dp;
/// φ_mobile of equal spheres, 1 − sqrt(3)/2 (Eq. 22).
inline const double phiEqual = 1.0 - std::sqrt(3.0) / 2.0;

/// Two particles (ids 0, 1) on a line along x in the middle of a periodic box of edge H, with
/// surface separation s (negative: overlap).
struct PairSystem {
    core::Particles particles;
    core::LeesEdwardsBox box;
    neighbour::VerletList list;

    PairSystem(double ri, double rj, double separation, double boxLength = 10 * dp,
               double skin = 0.1 * dp)
        : box(boxLength, 0.0), list(skin) {
        const Vec3 c = Vec3::Constant(0.5 * boxLength);
        const double d = ri + rj + separation;
        particles.add(0, c - Vec3(0.5 * d, 0, 0), ri, rho);
        particles.add(1, c + Vec3(0.5 * d, 0, 0), rj, rho);
    }

    double separation() const {
        Vec3 d = particles.position()[0] - particles.position()[1];
        box.minimumImage(d);
        return d.norm() - particles.radius()[0] - particles.radius()[1];
    }
    /// Moves particle 1 so that the surface separation becomes s.
    void setSeparation(double s) {
        const double d = particles.radius()[0] + particles.radius()[1] + s;
        particles.position()[1] = particles.position()[0] + Vec3(d, 0, 0);
    }
    /// Rebuilds the list when needed (time 0: particles are moved by hand).
    void updateList(double range) {
        if (list.empty() || list.needsRebuild(particles, box, 0.0, range))
            list.build(particles, box, 0.0, range);
    }
    neighbour::PairHistory& pair() {
        if (list.pairCount() != 1) throw std::logic_error("PairSystem: the pair is not listed");
        return list.history()[0];
    }
};

/// A face-centred cubic block of cells^3 unit cells with nearest-neighbour distance
/// spacing·d_p, positions jittered uniformly by ±jitter·d_p, in a periodic box (its own
/// edge, or larger to make an isolated cluster). Radii d_p/2 (1 ± polydispersity).
inline core::Particles fccBlock(int cells, double spacing, double jitter, double polydispersity,
                                std::uint32_t seed, double offset = 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double a = spacing * dp * std::sqrt(2.0);
    const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
    core::Particles p;
    std::int64_t id = 0;
    for (int ix = 0; ix < cells; ++ix)
        for (int iy = 0; iy < cells; ++iy)
            for (int iz = 0; iz < cells; ++iz)
                for (const auto& b : basis) {
                    Vec3 x = a * (Vec3(ix, iy, iz) + b + Vec3::Constant(0.25));
                    x += jitter * dp * Vec3(u(rng), u(rng), u(rng));
                    x += Vec3::Constant(offset);
                    const double r = 0.5 * dp * (1.0 + polydispersity * u(rng));
                    p.add(id++, x, r, rho);
                }
    return p;
}

/// Edge of the periodic box that fits cells^3 FCC cells of nearest-neighbour distance spacing·d_p.
inline double fccBoxLength(int cells, double spacing) {
    return cells * spacing * dp * std::sqrt(2.0);
}

/// Films uniform in [0, L_p,0].
inline void randomFilms(core::Particles& p, std::uint32_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& L : p.liquid()) L = lp0 * u(rng);
}

/// Largest contact count of any particle (δ > 0) in the list.
inline int maxContacts(const core::Particles& p, const core::LeesEdwardsBox& box,
                       const neighbour::VerletList& list) {
    std::vector<int> z(p.size(), 0);
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            Vec3 d = p.position()[i] - p.position()[nb[k]];
            box.minimumImage(d);
            if (d.norm() < p.radius()[i] + p.radius()[nb[k]]) {
                ++z[i];
                ++z[nb[k]];
            }
        }
    int m = 0;
    for (int v : z) m = std::max(m, v);
    return m;
}

}  // namespace pendular::transfer::test
