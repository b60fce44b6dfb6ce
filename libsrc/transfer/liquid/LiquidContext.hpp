// What a liquid model needs to know about the run to turn its case keys into coefficients.
#pragma once

#include "core/Dictionary.hpp"

namespace pendular::transfer {

/// Run quantities the caller hands to a liquid model's factory (LiquidModelRegistry), so the
/// model can derive its own coefficients from the dimensionless case keys (docs/physics.md §4, §7).
///
/// Units: shear rate γ [1/s] (0 for a static bed), diameter d_p [m], effective radius
/// r_eff [m] (Eq. 21; d_p/2 for equal spheres, Eq. 42).
///
/// Shared case keys (constant/transferProperties), read by the helpers below:
///  - liquid.epsilon ε, required, 0 < ε <= 0.1: L_p,0 = π d_p² h_0 with h_0 = ε r_eff, i.e.
///    (π/2) ε d_p³ for r_eff = d_p/2 (Eq. 37).
///  - liquid.Gamma Γ > 0, required when γ > 0: t_ref = Γ/γ (Eq. 36; for model A h_c = γ/Γ).
///  - liquid.referenceTime t_ref [s] > 0, required when γ = 0 (static beds, where Γ = γ t_ref
///    carries no time scale), unless contactTime > 0 and liquid.referenceTimeOverContactTime
///    t_ref/t_c is given.
struct LiquidContext {
    double shearRate = 0.0;        ///< γ [1/s]; 0 for a static bed
    double diameter = 0.0;         ///< d_p [m]
    double effectiveRadius = 0.0;  ///< r_eff [m]
    /// Contact time t_c [s] of a collision run; > 0 lets a static case give t_ref in units of
    /// t_c (liquid.referenceTimeOverContactTime, the study's Fig. 6 and Table 4).
    double contactTime = 0.0;

    /// Throws std::invalid_argument unless d_p > 0, r_eff > 0 and γ is finite.
    void validate() const;
    /// L_p,0 [m³] of a dimensionless film thickness ε (Eq. 37).
    double referenceFilm(double epsilon) const;
    /// Reads liquid.epsilon and returns L_p,0 [m³] (Eq. 37).
    double readReferenceFilm(const core::Dictionary& dict) const;
    /// Reads the transfer time scale t_ref [s]: Γ/|γ| from liquid.Gamma when γ ≠ 0 (Eq. 36),
    /// else liquid.referenceTime.
    double readReferenceTime(const core::Dictionary& dict) const;
};

}  // namespace pendular::transfer
