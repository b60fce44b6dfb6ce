// The liquid bridge forces a case asks for, read once and handed to the pair loop.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "io/CaseDictionary.hpp"
#include "solver/BridgePass.hpp"
#include "solver/DemSolver.hpp"
#include "transfer/liquid/LiquidContext.hpp"
#include "transfer/liquid/LiquidModel.hpp"

namespace pendular::run {

/// The bridge force laws of a case (docs/physics.md §14): liquid.bridgeForce (none | willett |
/// rabinovich) and liquid.viscousForce (none | pitois) with σ_l, μ_l and s_min
/// (cohesion::BridgeForceParameters; σ_l or μ_l derived from t_ref by Eq. 21), read against the
/// run's liquid model: a law other than none with a model without bridges (none, A, B1) is
/// refused naming the key (exit status 2). The keys of laws not chosen may stay in the case.
/// Used by every application that moves liquid; a frozen bed (staticBed) reads and checks them
/// but applies no force (nothing moves).
struct BridgeForceInput {
    solver::BridgePass pass;
    cohesion::BridgeForceParameters parameters{std::nullopt, std::nullopt, 0.0, 1.0};

    static BridgeForceInput read(const io::CaseDictionary& dict, const transfer::LiquidModel& model,
                                 const transfer::LiquidContext& context);

    /// The step the forces are checked against (docs/physics.md §11).
    struct Step {
        double timeStep;           ///< Δt [s]
        long stepsPerContactTime;  ///< N_tc (run.stepsPerContactTime)
        double density;            ///< ρ_p [kg/m³]
        double diameter;           ///< d_p [m]
        double smallestDiameter;   ///< d_min [m] (d_p for equal spheres)
        double stiffness;          ///< k_n [N/m]
        const char* stiffer;       ///< how the case makes k_n larger, for the message
    };
    /// Refuses (io::InputError, naming liquid.viscosity or liquid.surfaceTension, or the key
    /// given when the other is derived by Eq. 21) forces that the step does not resolve:
    /// the Pitois dashpot beyond cohesion::BridgeForceResolution::maxViscousPerStep, a capillary
    /// force beyond maxCapillaryOverlap. Nothing to check without bridge forces.
    void checkResolved(const io::CaseDictionary& dict, const Step& step) const;
    /// The keys that set the forces, with their values, for the message of a run that diverged
    /// ("" without bridge forces).
    std::string forceKeys() const;

    /// The laws, σ_l and μ_l (and whether derived), and with a capillary law the dimensionless
    /// cohesion F_cap/(ρ_p d_p⁴ γ²) (shear only) and F_cap/(k_n d_p), F_cap = 2π σ_l r_eff
    /// (cohesion::CohesionNumbers; kn > 0 only): summary.json's "bridgeForces".
    nlohmann::json toJson(double density, double diameter, double shearRate, double kn) const;
    /// F_cap = 2π σ_l r_eff [N] of the reference pair (0 without a capillary law).
    double capillaryScale() const;
    /// F_cap/(ρ_p d_p⁴ γ²), if there is a capillary law and a shear rate γ > 0.
    std::optional<double> cohesionOverInertia(double density, double diameter,
                                              double shearRate) const;
};

}  // namespace pendular::run
