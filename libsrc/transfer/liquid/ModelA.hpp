// Liquid model "A": conduction-like exchange between touching particles (Eq. 11).
#pragma once

#include <span>
#include <string_view>

#include "core/Dictionary.hpp"
#include "core/Particles.hpp"
#include "transfer/liquid/LiquidContext.hpp"

namespace pendular::transfer {

/// Liquid model `A`, the conduction analogue of the study (Eq. 11): while the surfaces of a
/// pair touch (δ > 0, Eq. 1) liquid flows down the film difference,
///   Q_i = h_c (L_j − L_i),  Q_j = −Q_i   [m³/s],
/// with a transfer coefficient h_c [1/s]; time scale t_ref = 1/h_c, Γ = γ/h_c. No bridge, no
/// rupture distance, nothing beyond contact (interaction range 0). The pass integrates it over
/// the step with the contact graph frozen (LiquidTransfer; docs/physics.md §4 "Stiffness").
///
/// Case keys (constant/transferProperties):
///  - liquid.model = A
///  - liquid.Gamma Γ > 0, required when γ > 0: h_c = γ/Γ
///  - liquid.referenceTime t_ref [s] > 0, required when γ = 0 (static bed): h_c = 1/t_ref
///  - liquid.epsilon ε, required, 0 < ε <= 0.1: L_p,0 = (π/2) ε d_p³ (Eq. 37)
class ModelA {
public:
    static constexpr std::string_view typeName = "A";
    static constexpr bool continuous = true;
    static constexpr bool formsBridges = false;
    static constexpr bool exchangesAtSeparation = false;

    struct Coefficients {
        double referenceFilm;        ///< L_p,0 [m³] (Eq. 37)
        double transferCoefficient;  ///< h_c [1/s] (Eq. 11)
    };

    /// Throws std::invalid_argument unless L_p,0 >= 0 and h_c > 0.
    explicit ModelA(const Coefficients& c);
    /// Factory of the registry: reads the keys above.
    static ModelA read(const core::Dictionary& dict, const LiquidContext& context);

    const Coefficients& coefficients() const { return c_; }
    double referenceFilm() const { return c_.referenceFilm; }
    double transferCoefficient() const { return c_.transferCoefficient; }
    /// Only touching pairs exchange: 0.
    double interactionRange(const core::Particles& particles) const;
    /// The same over a host's films and radii (LiquidTransfer::interactionRange with a host).
    double interactionRange(std::span<const double>, std::span<const double>) const { return 0.0; }
    /// q* = 1 − 1/N_p of the steady flux through a static ordered chain of N_p particles
    /// (Eq. 45, docs/physics.md §8).
    double chainFlux(double chainLength) const;

    /// Q_i [m³/s] into i from a touching pair (Eq. 11); Q_j = −Q_i.
    double rate(double filmI, double filmJ) const {
        return c_.transferCoefficient * (filmJ - filmI);
    }

private:
    Coefficients c_;
};

}  // namespace pendular::transfer
