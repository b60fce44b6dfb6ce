// How well a time step resolves the bridge forces: the bounds of docs/physics.md §11.
#pragma once

namespace pendular::cohesion {

/// The resolution of the bridge force laws by an explicit step Δt (docs/physics.md §11), on a
/// pair of equal spheres of diameter d (r_eff = d/2, R* = d/4, m_eff = ρ π d³/12).
///
/// **Viscous (Pitois).** F_v = −6π μ_l R*² v_n X²/h with X <= 1 is a dashpot of coefficient
/// c(h) = 6π μ_l R*² X²/h, largest at h = s_min = c_min r_eff: c_max = (3π/4) μ_l d/c_min. One
/// step changes the relative velocity by c_max Δt/m_eff = 9 μ_l Δt/(c_min ρ d²), which must stay
/// <= maxViscousPerStep, the bound of the contact's dashpot (η_n Δt/m_eff <= 0.1); beyond 2 the
/// explicit step amplifies the velocity instead of damping it. Smaller spheres are worse (∝
/// 1/d²), and a pair of the smallest spheres is the worst pair of a polydisperse bed (r_eff/m_eff
/// of an unequal pair lies between 1.5 and 2 over r_small², the equal pair's 2).
///
/// **Capillary (Willett, Rabinovich).** The largest force is the contact value of a bridge,
/// about F_cap = 2π σ_l r_eff (cos θ and the volume change it by a few tens of % at most). The
/// contact spring balances it at the overlap F_cap/k_n; in units of d it is F_cap/(k_n d) =
/// π σ_l/k_n for any d, which must stay <= maxCapillaryOverlap: a bridge formed at contact
/// overshoots to twice that, and many bridges press a contact further (the cohesive tutorial,
/// F_cap/(k_n d_p) = 0.031, reaches overlaps of 0.14 d_p). It bounds the acceleration as well:
/// from rest a bridge moves a sphere by F_cap Δt²/m_eff = (F_cap/k_n)(k_n/m_eff)Δt² ≈
/// (F_cap/k_n)(π/N_tc)² per step, at most 0.1 d (π/10)² = 0.01 d at N_tc >= 10.
struct BridgeForceResolution {
    /// Largest c_max Δt/m_eff of the viscous law.
    static constexpr double maxViscousPerStep = 0.1;
    /// Largest F_cap/(k_n d) of the capillary law.
    static constexpr double maxCapillaryOverlap = 0.1;

    /// c_max Δt/m_eff = 9 μ_l Δt/(c_min ρ d²) of two spheres of diameter d.
    static double viscousPerStep(double viscosity, double minSeparation, double density,
                                 double diameter, double timeStep);
    /// F_cap/(k_n d) = 2π σ_l r_eff/(k_n d) (cohesion::CohesionNumbers::overStiffness).
    static double capillaryOverlap(double surfaceTension, double effectiveRadius, double stiffness,
                                   double diameter);
};

}  // namespace pendular::cohesion
