// Geometry of films and pendular bridges between two wetted spheres (Eqs. 13, 17, 22).
#pragma once

#include <cmath>
#include <numbers>
#include <span>

namespace pendular::transfer {

/// Closed forms shared by the liquid models (docs/physics.md §4), inline so that the pair loop
/// inlines them. SI units: radii [m], volumes [m³], lengths [m].
///
/// Redistribution ratio (**Decision** of docs/physics.md §4, made precise here): the share of a
/// bridge that goes to particle i is n_i = V_b,i/(V_b,i + V_b,j) evaluated for films of equal
/// thickness, i.e. n_i = r_i² φ_i / (r_i² φ_i + r_j² φ_j). It is 0.5 for equal spheres (Eqs. 12,
/// 16) and depends on the radii only. Evaluating it with the actual films instead would return
/// to each particle exactly what it gave, so models B1 and B2 would never move liquid between
/// particles (and equal spheres with unequal films would not have n = 0.5).
class LiquidBridge {
public:
    /// Film thickness h = L/(4π r²) (§4).
    static double filmThickness(double film, double radius) {
        return film / (4.0 * std::numbers::pi * radius * radius);
    }

    /// Mobile fraction of particle i's film facing j, φ_mobile,i = 1 − sqrt(1 − r_j²/(r_i + r_j)²)
    /// (Eq. 22, Shi & McCarthy); 1 − sqrt(3)/2 for equal spheres.
    static double mobileFraction(double ri, double rj) {
        const double q = rj / (ri + rj);
        return 1.0 - std::sqrt(1.0 - q * q);
    }

    /// φ_mobile of two equal spheres, 1 − sqrt(3)/2 (what mobileFraction(r, r) gives).
    static double equalSphereMobileFraction() { return mobileFraction(1.0, 1.0); }
    /// Liquid particle i contributes to a bridge, V_b,i = L_i φ_mobile,i / 2 (Eq. 13).
    static double contribution(double film, double mobileFraction) {
        return 0.5 * film * mobileFraction;
    }

    /// Share n_i of a bridge returned to particle i (see the class comment).
    static double redistributionRatio(double ri, double rj) {
        const double wi = ri * ri * mobileFraction(ri, rj);
        const double wj = rj * rj * mobileFraction(rj, ri);
        return wi / (wi + wj);
    }

    /// Rupture distance s_r = (1 + θ_c/2) V_b^{1/3} (Eq. 17, Lian et al. 1993), θ_c [rad].
    static double ruptureDistance(double bridgeVolume, double contactAngle) {
        return (1.0 + 0.5 * contactAngle) * std::cbrt(bridgeVolume);
    }

    /// Largest film thickness max_i h_i [m]; films of two particles can touch only within a
    /// surface separation of twice this. Films L_i [m³] and radii r_i [m] of the particles
    /// (Particles, or the entries of a host, TransferParticles).
    static double maxFilmThickness(std::span<const double> films, std::span<const double> radii);
};

}  // namespace pendular::transfer
