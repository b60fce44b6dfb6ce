// One pair's contact inputs and outputs in components, the form every contact kernel works on.
#pragma once

#include <cmath>

namespace pendular::contact {

/// One touching pair in components (SI units), as a contact model's kernel sees it: the same
/// code then serves a scalar pair (the model's force(), with Vec3 in and out) and a SIMD lane
/// of solver::ContactBatch (columns in and out, several pairs at once without a branch). A
/// kernel is a struct of the model's coefficients with
///   ContactLane::Force operator()(const ContactLane::Geometry&, const ContactLane::Motion&,
///                                 double dt, ContactLane::Spring&) const,
/// written with selects rather than branches where it must vectorise, and always inlined
/// (ContactBatch's loop vectorises only when the whole kernel is inlined into it).
struct ContactLane {
    /// Geometry of the pair (ContactGeometry in components).
    struct Geometry {
        double nx, ny, nz;  ///< n = d/|d|, d = x_i − x_j (minimum image): from j to i
        double overlap;     ///< δ = r_i + r_j − |d| (Eq. 1) [m]
    };
    /// Motion and inertia of the two spheres.
    struct Motion {
        double rvx, rvy, rvz;  ///< v_i − v_j (Lees–Edwards image included) [m/s]
        double wix, wiy, wiz;  ///< ω_i [rad/s]
        double wjx, wjy, wjz;  ///< ω_j [rad/s]
        double ri, rj;         ///< radii [m]
        double meff;           ///< m_i m_j / (m_i + m_j) [kg]
    };
    /// Tangential spring u_t [m] (the pair history's springT), updated by the kernel.
    struct Spring {
        double ux, uy, uz;
    };
    /// What the kernel returns.
    struct Force {
        double fx, fy, fz;     ///< on i [N]; j gets −f
        double tix, tiy, tiz;  ///< torque on i [N m]
        double tjx, tjy, tjz;  ///< torque on j [N m]
        double normalForce;    ///< signed normal part f·n [N]
    };

    /// The geometry from d = x_i − x_j, |d|² and r_i + r_j: |d| = sqrt(|d|²), n = d/|d|,
    /// δ = r_i + r_j − |d| (the operations of ContactGeometry as the tests and the pair loop
    /// compute it).
    [[gnu::always_inline]] static inline Geometry geometry(double dx, double dy, double dz,
                                                           double r2, double sumOfRadii) {
        const double dist = std::sqrt(r2);
        return {dx / dist, dy / dist, dz / dist, sumOfRadii - dist};
    }
};

}  // namespace pendular::contact
