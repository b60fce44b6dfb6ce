// Stress tensor, contact pressure and granular temperature of a sheared box (Eqs. 27–28).
#pragma once

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"

namespace pendular::measure {

/// σ = (1/V) Σ_i [ Σ_{j≠i} ½ r_ij ⊗ f_ij + m_i v'_i ⊗ v'_i ] (Eq. 27, docs/physics.md §3), split in
/// its contact and kinetic parts; v'_i = v_i − u(y_i) the fluctuating velocity. The contact part
/// comes from the pair loop's virial Σ_pairs r_ij ⊗ f_ij. Units: Pa (N/m²); T in m²/s².
struct StressTensor {
    Mat3 contact = Mat3::Zero();
    Mat3 kinetic = Mat3::Zero();
    /// Granular temperature T = ⟨|v'|²⟩/3.
    double granularTemperature = 0.0;

    Mat3 total() const { return contact + kinetic; }
    /// p_c = trace(σ_contact)/3 (Eq. 28).
    double contactPressure() const { return contact.trace() / 3.0; }
    double kineticPressure() const { return kinetic.trace() / 3.0; }

    static StressTensor compute(const core::Particles& p, const core::LeesEdwardsBox& box,
                                const Mat3& virial);
};

}  // namespace pendular::measure
