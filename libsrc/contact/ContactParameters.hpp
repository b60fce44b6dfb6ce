// Derivation of the linear spring–dashpot coefficients from the study's inputs (Eqs. 5–10, 26).
#pragma once

namespace pendular::contact {

/// Closed forms of docs/physics.md §1 relating k_n, η_n, t_c, e_n and the dimensionless shear rate.
/// SI units throughout. m_eff = m_i m_j / (m_i + m_j), r_eff = 2 r_i r_j / (r_i + r_j).
struct ContactParameters {
    /// k_n = ρ_p d_p^3 (γ/γ*)^2, from γ* = γ d_p^{3/2} / sqrt(k_n/ρ_p) (Eq. 26).
    static double stiffnessFromShearRate(double density, double diameter, double shearRate,
                                         double gammaStar);
    /// γ* of a given stiffness (inverse of the above).
    static double gammaStarOf(double density, double diameter, double shearRate, double kn);
    /// Dimensionless damping factor β with η_n = β sqrt(m_eff k_n):
    /// β = sqrt(4 / (1 + (π/ln e_n)^2)) (Eq. 10); β = 0 for e_n = 1.
    static double dampingFactor(double restitution);
    /// η_n = sqrt(4 m_eff k_n / (1 + (π/ln e_n)^2)) (Eq. 10).
    static double normalDamping(double effectiveMass, double kn, double restitution);
    /// ω = sqrt(k_n/m_eff − η_n^2/(4 m_eff^2)) (Eq. 6).
    static double frequency(double effectiveMass, double kn, double etan);
    /// t_c = π/ω (Eq. 5).
    static double contactTime(double effectiveMass, double kn, double etan);
    /// e_n = exp(−π η_n / (2 m_eff ω)) (Eq. 7).
    static double restitution(double effectiveMass, double kn, double etan);
    /// Y_eff from k_n = (16/15)^{4/5} r_eff^{2/5} Y_eff^{4/5} m_eff^{1/5} v_char^{2/5} (Eqs. 8–9).
    static double effectiveYoungsModulus(double kn, double effectiveRadius, double effectiveMass,
                                         double characteristicVelocity);
    /// Young's modulus of the material for equal spheres, Y = 2 (1 − ν^2) Y_eff.
    static double youngsModulus(double effectiveYoungsModulus, double poissonRatio);
};

}  // namespace pendular::contact
