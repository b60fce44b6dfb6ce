// The tangential spring after a slide (docs/physics.md §13, decision 41): pendular resets it to
// u_t = −f_t/k_t with f_t the cut force, dashpot share included; LAMMPS's gran/hooke/history
// stores u_t = −(f_t + η_t v_t)/k_t. Both are run here on one sphere against a flat wall with
// pendular's kernel; the LAMMPS reset is the kernel plus a correction of the spring after a slide
// (nothing in the engine changes). The tests check what must hold for both resets, and print the
// tangential restitution of oblique impacts and the effective friction of a reciprocating slide.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "contact/ContactLane.hpp"
#include "contact/LinearSpringDashpot.hpp"

namespace pendular::contact {
namespace {

enum class Reset { pendular, lammps };

constexpr double pi = 3.14159265358979323846;
constexpr double radius = 0.5e-3;                                            // [m]
constexpr double mass = 2500.0 * 4.0 / 3.0 * pi * radius * radius * radius;  // [kg]
constexpr double inertia = 0.4 * mass * radius * radius;  // solid sphere [kg m²]
constexpr double kn = 1e3;                                // [N/m]
constexpr double friction = 0.1;

const LinearSpringDashpot law({kn, 0.9, 1.0, friction});
const double contactTime = pi * std::sqrt(mass / kn);
const double dt = contactTime / 50.0;

// The sphere touches the wall y = 0 (normal n = e_y, so the kernel's tangential force is its
// x and z components exactly); the wall does not move or spin.
struct Sphere {
    double x = 0.0, y = radius, vx = 0.0, vy = 0.0, wz = 0.0;
    double fx = 0.0, fy = 0.0, tz = 0.0;
    ContactLane::Spring spring{0.0, 0.0, 0.0};
};

// The force on s with velocities (vx, vy, wz): pendular's kernel, then, for Reset::lammps, the
// dashpot share taken out of a spring that the kernel has just reset (u_t = −f_t/k_t).
ContactLane::Force contactForce(Sphere& s, double vx, double vy, double wz, Reset reset) {
    const auto kernel = law.kernel();
    const ContactLane::Geometry g{0.0, 1.0, 0.0, radius - s.y};
    const ContactLane::Motion m{vx, vy, 0.0, 0.0, 0.0, wz, 0.0, 0.0, 0.0, radius, radius, mass};
    const ContactLane::Force f = kernel(g, m, dt, s.spring);
    const ContactLane::Slip v = ContactLane::slip(g, m);
    const bool slid = s.spring.ux == -f.fx / kernel.kt && s.spring.uz == -f.fz / kernel.kt &&
                      (v.vtx != 0.0 || v.vtz != 0.0);
    if (reset == Reset::lammps && slid) {
        const double etat = kernel.betaT * std::sqrt(mass * kernel.kn);
        s.spring.ux -= etat * v.vtx / kernel.kt;
        s.spring.uz -= etat * v.vtz / kernel.kt;
    }
    return f;
}

struct Impact {
    double en, beta;     // normal restitution; tangential restitution of the contact point
    double slidImpulse;  // μ Σ |f_n| Δt [N s]: the tangential impulse if it slid throughout
};

// One oblique impact: velocity-Verlet steps with the dashpots seeing the predicted end-of-step
// velocities, as DemSolver does (docs/physics.md §1, decision 3), until the sphere leaves.
Impact impact(double vt0, double vn0, Reset reset) {
    Sphere s;
    s.vx = vt0;
    s.vy = -vn0;
    double slidImpulse = 0.0;
    const auto halfKick = [&s] {
        s.vx += 0.5 * dt * s.fx / mass;
        s.vy += 0.5 * dt * s.fy / mass;
        s.wz += 0.5 * dt * s.tz / inertia;
    };
    for (int step = 0; step < 100000; ++step) {
        halfKick();
        s.x += dt * s.vx;
        s.y += dt * s.vy;
        if (s.y >= radius) {
            if (step > 0) break;  // left the wall
            s.fx = s.fy = s.tz = 0.0;
            continue;
        }
        const ContactLane::Force f =
            contactForce(s, s.vx + 0.5 * dt * s.fx / mass, s.vy + 0.5 * dt * s.fy / mass,
                         s.wz + 0.5 * dt * s.tz / inertia, reset);
        s.fx = f.fx;
        s.fy = f.fy;
        s.tz = f.tiz;
        slidImpulse += friction * std::abs(f.normalForce) * dt;
        halfKick();
    }
    // Contact point −r e_y: v_cp = v_x + r ω_z.
    return {s.vy / vn0, -(s.vx + radius * s.wz) / vt0, slidImpulse};
}

// Walton's normalised incidence ψ = v_t/(μ (1 + e_n) v_n): gross sliding throughout an impact
// for ψ large, sticking at the end for ψ small.
TEST(TangentialReset, ObliqueImpactsAgreeWhileTheContactSlidesThroughout) {
    const double vn0 = 0.1;
    std::printf("oblique sphere-wall impact, e_n = 0.9, mu = 0.1, k_t = k_n, dt = t_c/50\n");
    std::printf("%8s %12s %12s %12s %12s\n", "psi", "e_t pendular", "e_t LAMMPS", "difference",
                "e_n");
    for (const double psi : {0.25, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 6.0, 10.0, 20.0}) {
        const double vt0 = psi * friction * 1.9 * vn0;
        const Impact p = impact(vt0, vn0, Reset::pendular);
        const Impact l = impact(vt0, vn0, Reset::lammps);
        std::printf("%8.2f %12.6f %12.6f %12.2e %12.6f\n", psi, p.beta, l.beta, l.beta - p.beta,
                    p.en);
        // The reset does not touch the normal force.
        EXPECT_EQ(p.en, l.en) << psi;
        // Each contact point only slows down (friction dissipates), whatever the reset.
        EXPECT_LE(std::abs(p.beta), 1.0) << psi;
        EXPECT_LE(std::abs(l.beta), 1.0) << psi;
        if (psi >= 10.0) {
            // Sliding at every step: the spring never sets the force, so both resets give the
            // same impact, and the contact point's slip changes by the Coulomb impulse times
            // 1/m + r²/I = 3.5/m (the lever arm r − δ/2 instead of r: a relative 1e-3).
            EXPECT_NEAR(l.beta, p.beta, 1e-12) << psi;
            EXPECT_NEAR(p.beta, -1.0 + 3.5 * p.slidImpulse / (mass * vt0), 2e-3) << psi;
        }
    }
}

// A sphere pressed onto the wall (overlap held, no rolling) dragged to and fro,
// x(t) = A sin(2π t/T): μ_eff = dissipated work per cycle / (f_n × path per cycle), over the
// second cycle. The tangential force never exceeds μ f_n, so μ_eff <= μ for any spring; the
// elastic length ℓ = μ f_n/k_t stored at each reversal makes it smaller for short strokes.
double effectiveFriction(double strokeOverElastic, double period, Reset reset) {
    const double overlap = 2e-6;
    const double fn = kn * overlap;
    const double amplitude = strokeOverElastic * friction * fn / law.kt();
    Sphere s;
    s.y = radius - overlap;
    const int steps = static_cast<int>(std::lround(period / dt));
    double work = 0.0, path = 0.0;
    for (int step = 0; step < 2 * steps; ++step) {
        const double t = (step + 0.5) * dt;
        const double v = amplitude * 2.0 * pi / period * std::cos(2.0 * pi * t / period);
        const ContactLane::Force f = contactForce(s, v, 0.0, 0.0, reset);
        if (step >= steps) {
            work -= f.fx * v * dt;
            path += std::abs(v) * dt;
        }
    }
    return work / (fn * path);
}

TEST(TangentialReset, EffectiveFrictionOfAReciprocatingSlideIsAtMostMu) {
    std::printf("reciprocating slide, f_n const, stroke A in elastic lengths l = mu f_n/k_t\n");
    std::printf("%8s %10s %14s %14s %12s\n", "A/l", "T/t_c", "mu_eff pend.", "mu_eff LAMMPS",
                "difference");
    for (const double periodOverContactTime : {2.0, 20.0}) {
        for (const double stroke : {1.0, 2.0, 5.0, 20.0, 100.0}) {
            const double period = periodOverContactTime * contactTime;
            const double p = effectiveFriction(stroke, period, Reset::pendular);
            const double l = effectiveFriction(stroke, period, Reset::lammps);
            std::printf("%8.0f %10.0f %14.6f %14.6f %12.2e\n", stroke, periodOverContactTime, p, l,
                        l - p);
            EXPECT_LE(p, friction * (1.0 + 1e-12)) << stroke;
            EXPECT_LE(l, friction * (1.0 + 1e-12)) << stroke;
            EXPECT_GT(p, 0.0) << stroke;
            EXPECT_GT(l, 0.0) << stroke;
            // Long strokes slide nearly all the way: within ~2ℓ/(πA/2)·μ of μ.
            if (stroke >= 100.0) {
                EXPECT_GT(p, 0.95 * friction) << stroke;
                EXPECT_GT(l, 0.95 * friction) << stroke;
            }
        }
    }
}

}  // namespace
}  // namespace pendular::contact
