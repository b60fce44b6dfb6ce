// Heat model "conduction": heat flows through contacts in proportion to the overlap (Eqs. 24–25).
#pragma once

#include <string_view>

#include "core/Dictionary.hpp"
#include "transfer/heat/HeatContext.hpp"

namespace pendular::transfer {

/// Heat model `conduction` (Eqs. 24–25): while the surfaces of a pair touch (δ > 0),
///   Q_i = C K δ (θ_j − θ_i) T_ref [W],  Q_j = −Q_i,
///   m_i c_p T_ref dθ_i/dt = Σ_j Q_i,
/// with θ the dimensionless temperature (Particles::temperature()), K the particle thermal
/// conductivity [W/(m K)], C a dimensionless constant, c_p [J/(kg K)] and T_ref [K] the
/// temperature scale. K follows from the Peclet number Pe = γ (d_p/2)² ρ_p c_p / K (Eq. 34,
/// HeatContext). HeatTransfer integrates it with the contact graph frozen over the step.
///
/// Case keys (constant/transferProperties):
///  - heat.model = conduction
///  - heat.Pe > 0, required when γ > 0 (Eq. 34); heat.conductivity K [W/(m K)] > 0, required
///    when γ = 0
///  - heat.conductanceConstant C > 0 (1)
///  - heat.heatCapacity c_p [J/(kg K)] > 0 (1000)
///  - heat.referenceTemperature T_ref [K] > 0 (1)
class HeatConduction {
public:
    static constexpr std::string_view typeName = "conduction";

    struct Coefficients {
        double conductivity;                ///< K [W/(m K)]
        double conductanceConstant = 1.0;   ///< C
        double heatCapacity = 1000.0;       ///< c_p [J/(kg K)]
        double referenceTemperature = 1.0;  ///< T_ref [K]
    };

    /// Throws std::invalid_argument unless all coefficients are positive.
    explicit HeatConduction(const Coefficients& c);
    /// Factory of the registry: reads the keys above.
    static HeatConduction read(const core::Dictionary& dict, const HeatContext& context);

    const Coefficients& coefficients() const { return c_; }
    double heatCapacity() const { return c_.heatCapacity; }
    double referenceTemperature() const { return c_.referenceTemperature; }

    /// Contact conductance C K δ [W/K] of an overlap δ [m] (Eq. 24).
    double conductance(double overlap) const { return ck_ * overlap; }

private:
    Coefficients c_;
    double ck_;
};

}  // namespace pendular::transfer
