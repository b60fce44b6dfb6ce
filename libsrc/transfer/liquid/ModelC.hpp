// Liquid model "C": bridges that fill at a finite rate, with backflow (Eqs. 19–23).
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "core/Dictionary.hpp"
#include "core/Particles.hpp"
#include "transfer/liquid/BridgeRules.hpp"
#include "transfer/liquid/LiquidBridge.hpp"
#include "transfer/liquid/LiquidContext.hpp"

namespace pendular::transfer {

/// Liquid model `C` (Eqs. 19–23):
///  - formation, at the first step at which the films touch (s_c <= h_i + h_j): an empty bridge
///    (V_b,0 = 0) with redistribution ratio n_i (LiquidBridge);
///  - while it exists, with k = c_f/t_ref [1/s]:
///      Q_i = −k (L_i φ_mobile,i − V_b),  Q_j = −k (L_j φ_mobile,j − V_b)   (Eqs. 19–20, 22)
///      dV_b/dt = −(Q_i + Q_j)   (Eq. 23);
///    Q is positive when liquid flows back from the bridge to the film; with
///    liquid.mobileSharing = sharedAmongBridges, L_i φ_mobile,i becomes L_i φ_mobile,i / n_b,i,
///    n_b,i the bridges i holds in the step (BridgeRules);
///  - rupture and redistribution as in model B2 (Eqs. 16–17, docs/physics.md §4 Decision; the rule
///    liquid.bridgeLifetime, BridgeRules).
/// Volumes in m³, rates in m³/s. Time scale t_ref = r_eff μ_l/σ_l (Eq. 21) enters through
/// Γ = γ t_ref (Eq. 36) as that of the reference pair, r_eff = r_ref (d_p/2, two spheres of the
/// mean diameter); a pair of other radii fills on its own t_ref,ij = t_ref r_eff,ij/r_ref,
/// r_eff,ij = 2 r_i r_j/(r_i + r_j) (Eq. 21 with unequal radii, docs/physics.md §15), i.e. at
/// k_ij = k r_ref/r_eff,ij (pairRateScale). Interaction range: 2 max_i h_i.
///
/// Case keys (constant/transferProperties):
///  - liquid.model = C
///  - liquid.Gamma Γ > 0, required when γ > 0: t_ref = Γ/γ (Eq. 36)
///  - liquid.referenceTime t_ref [s] > 0, required when γ = 0 (static bed)
///  - liquid.epsilon ε, required, 0 < ε <= 0.1: L_p,0 = (π/2) ε d_p³ (Eq. 37)
///  - liquid.fillingRate c_f > 0 (1)
///  - liquid.contactAngle θ_c [rad], 0 <= θ_c <= π/2 (0) (Eq. 17; only with `lian`)
///  - liquid.bridgeLifetime = lian | filmContact (lian), liquid.mobileSharing = perBridge |
///    sharedAmongBridges (perBridge): BridgeRules
class ModelC {
public:
    static constexpr std::string_view typeName = "C";
    static constexpr bool continuous = true;
    static constexpr bool formsBridges = true;
    static constexpr bool exchangesAtSeparation = false;

    struct Coefficients {
        double referenceFilm;       ///< L_p,0 [m³] (Eq. 37)
        double referenceTime;       ///< t_ref [s] (Eqs. 21, 36)
        double fillingRate = 1.0;   ///< c_f (Eqs. 19–20)
        double contactAngle = 0.0;  ///< θ_c [rad] (Eq. 17)
        BridgeRules rules{};        ///< lifetime and sharing (defaults: lian, perBridge)
        /// r_ref [m], the r_eff whose pair has t_ref (read(): d_p/2). Empty: every pair has
        /// t_ref, whatever its radii.
        std::optional<double> referenceRadius = std::nullopt;
    };

    /// Rates into the two films of a bridged pair [m³/s].
    struct PairRates {
        double intoI;
        double intoJ;
    };

    /// Throws std::invalid_argument unless L_p,0 >= 0, t_ref > 0, c_f > 0, 0 <= θ_c <= π/2.
    explicit ModelC(const Coefficients& c);
    /// Factory of the registry: reads the keys above.
    static ModelC read(const core::Dictionary& dict, const LiquidContext& context);

    const Coefficients& coefficients() const { return c_; }
    double referenceFilm() const { return c_.referenceFilm; }
    const BridgeRules& rules() const { return c_.rules; }
    /// k = c_f/t_ref [1/s] of the reference pair.
    double rateConstant() const { return k_; }
    /// k_ij/k = t_ref/t_ref,ij = r_ref/r_eff,ij = r_ref (r_i + r_j)/(2 r_i r_j) (Eq. 21); 1
    /// without a reference radius.
    double pairRateScale(double ri, double rj) const {
        return c_.referenceRadius ? *c_.referenceRadius * (ri + rj) / (2.0 * ri * rj) : 1.0;
    }
    /// 2 max_i h_i [m]: surface separation up to which films can touch and bridges form.
    double interactionRange(const core::Particles& particles) const;
    /// The same over a host's films [m³] and radii [m] (LiquidTransfer::interactionRange).
    double interactionRange(std::span<const double> films, std::span<const double> radii) const;
    /// q* = (1 − 1/N_p) c_f φ_mobile/2 of the steady flux through a static ordered chain of N_p
    /// touching particles, φ_mobile = 1 − √3/2 (Eq. 47, docs/physics.md §8).
    double chainFlux(double chainLength) const;

    /// s_r(V_b) [m] (Eq. 17).
    double ruptureDistance(double bridgeVolume) const {
        return LiquidBridge::ruptureDistance(bridgeVolume, c_.contactAngle);
    }

    /// Q_i, Q_j of Eqs. 19–20 at k for films L_i, L_j, bridge V_b and mobile fractions φ_i, φ_j
    /// (with sharedAmongBridges the pass hands φ_i / n_b,i and φ_j / n_b,j; the pass scales
    /// them by pairRateScale for unequal radii).
    PairRates rates(double filmI, double filmJ, double bridgeVolume, double mobileI,
                    double mobileJ) const {
        return {-k_ * (filmI * mobileI - bridgeVolume), -k_ * (filmJ * mobileJ - bridgeVolume)};
    }

private:
    Coefficients c_;
    double k_;
};

}  // namespace pendular::transfer
