// Test helper: regime maps drawn from a known two-branch collapse, as points or a sweep table.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace pendular::test {

/// The collapse the synthetic maps are drawn from (close to the study's thin-film liquid case):
/// q* = |φ − φ_c|^a k(Γ) (γ*/|φ − φ_c|^b)^s with k_inert = 0.3 Γ^-1.1, k_qs = 0.05 Γ^-0.45.
struct CollapseTruth {
    double phic = 0.59, a = 1.0 / 6.0, b = 1.8, sInertial = 1.25, sQuasiStatic = 0.1;
    double kInertial(double g) const { return 0.3 * std::pow(g, -1.1); }
    double kQuasiStatic(double g) const { return 0.05 * std::pow(g, -0.45); }
    double flux(double phi, double gammaStar, double g) const {
        const double d = std::abs(phi - phic);
        const double x = gammaStar / std::pow(d, b);
        const double y = phi < phic ? kInertial(g) * std::pow(x, sInertial)
                                    : kQuasiStatic(g) * std::pow(x, sQuasiStatic);
        return y * std::pow(d, a);
    }
};

struct SyntheticPoint {
    double phi, gammaStar, group, flux, fluxError;
};

/// φ_p on both sides of φ_c (0.30 … 0.64), γ* over four decades (10⁻⁴ … 1), one block per
/// group; log-normal noise of sigma decades (fixed seed), each error bar the true one
/// (q* σ ln 10).
inline std::vector<SyntheticPoint> syntheticCollapseMap(const CollapseTruth& t, double sigma,
                                                        std::uint64_t seed,
                                                        const std::vector<double>& groups = {
                                                            1e-3, 1e-2, 1e-1, 1}) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<SyntheticPoint> points;
    for (double g : groups) {
        for (double phi : {0.30, 0.40, 0.50, 0.55, 0.57, 0.61, 0.62, 0.63, 0.64}) {
            for (double gs : {1e-4, 1e-3, 1e-2, 1e-1, 1.0}) {
                const double q = t.flux(phi, gs, g) * std::pow(10.0, noise(rng));
                points.push_back({phi, gs, g, q, q * sigma * std::log(10.0)});
            }
        }
    }
    return points;
}

inline std::string exactText(double v) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

/// The points as a regime-map sweep table (status done, steadyState converged, model C; the
/// group in column groupColumn), numbers written exactly. Extra rows go at the end as they are.
inline std::string syntheticSweepTable(const std::vector<SyntheticPoint>& points,
                                       const std::string& groupColumn = "Gamma",
                                       const std::string& extraRows = "") {
    std::string s = "status,steadyState,model,phi,gammaStar," + groupColumn +
                    ",epsilon,qcondStar,qcondStarError,Zc,ZcError\n";
    for (const auto& p : points) {
        s += "done,converged,C," + exactText(p.phi) + "," + exactText(p.gammaStar) + "," +
             exactText(p.group) + ",2.6e-06," + exactText(p.flux) + "," + exactText(p.fluxError) +
             ",5,0.1\n";
    }
    return s + extraRows;
}

}  // namespace pendular::test
