// What a heat model needs to know about the run to turn its case keys into coefficients.
#pragma once

#include "core/Dictionary.hpp"

namespace pendular::transfer {

/// Run quantities the caller hands to a heat model's factory (HeatModelRegistry): shear rate
/// γ [1/s] (0 for a static bed), particle diameter d_p [m] and density ρ_p [kg/m³].
///
/// The conductivity K [W/(m K)] comes from the Peclet number when the bed is sheared,
/// Pe = γ (d_p/2)² ρ_p c_p / K (Eq. 34), so K = γ (d_p/2)² ρ_p c_p / Pe. Case keys
/// (constant/transferProperties):
///  - heat.Pe > 0, required when γ > 0;
///  - heat.conductivity K [W/(m K)] > 0, required when γ = 0 (no shear rate to scale Pe with).
struct HeatContext {
    double shearRate = 0.0;  ///< γ [1/s]; 0 for a static bed
    double diameter = 0.0;   ///< d_p [m]
    double density = 0.0;    ///< ρ_p [kg/m³]

    /// Throws std::invalid_argument unless d_p > 0, ρ_p > 0 and γ is finite.
    void validate() const;
    /// K [W/(m K)] of a Peclet number (Eq. 34) at heat capacity c_p [J/(kg K)].
    double conductivityOfPeclet(double peclet, double heatCapacity) const;
    /// Reads heat.Pe (γ ≠ 0) or heat.conductivity (γ = 0) and returns K [W/(m K)].
    double readConductivity(const core::Dictionary& dict, double heatCapacity) const;
};

}  // namespace pendular::transfer
