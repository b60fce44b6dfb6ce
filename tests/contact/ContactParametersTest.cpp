// Tests of contact::ContactParameters against the closed forms of docs/physics.md §1
// (Eqs. 5–10, 26).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "contact/ContactParameters.hpp"

namespace pendular::contact {
namespace {

constexpr double kDiameter = 1e-3;
constexpr double kDensity = 1000.0;
constexpr double kPi = std::numbers::pi;

double effectiveMass() {
    const double m = kDensity * kPi / 6.0 * kDiameter * kDiameter * kDiameter;
    return 0.5 * m;  // equal spheres
}

TEST(ContactParameters, StiffnessFromDimensionlessShearRateEq26) {
    // k_n = ρ d³ (γ/γ*)²: 1000 · 1e-9 · (10/0.1)² = 1e-2 N/m.
    EXPECT_NEAR(ContactParameters::stiffnessFromShearRate(kDensity, kDiameter, 10.0, 0.1), 1e-2,
                1e-17);
    for (double gs : {1e-3, 0.01, 0.1, 1.0}) {
        const double kn = ContactParameters::stiffnessFromShearRate(kDensity, kDiameter, 10.0, gs);
        // γ* = γ d^{3/2} / sqrt(k_n/ρ) recovers the input.
        EXPECT_NEAR(ContactParameters::gammaStarOf(kDensity, kDiameter, 10.0, kn), gs, 1e-14 * gs);
        EXPECT_NEAR(10.0 * std::pow(kDiameter, 1.5) / std::sqrt(kn / kDensity), gs, 1e-14 * gs);
    }
}

TEST(ContactParameters, DampingFromRestitutionEq10) {
    const double meff = effectiveMass(), kn = 400.0;
    EXPECT_EQ(ContactParameters::dampingFactor(1.0), 0.0);
    for (double e : {0.05, 0.5, 0.9, 0.99}) {
        const double q = kPi / std::log(e);
        const double eta = std::sqrt(4.0 * meff * kn / (1.0 + q * q));  // Eq. 10 as printed
        EXPECT_NEAR(ContactParameters::normalDamping(meff, kn, e), eta, 1e-14 * eta);
        EXPECT_NEAR(ContactParameters::dampingFactor(e) * std::sqrt(meff * kn), eta, 1e-14 * eta);
    }
    EXPECT_THROW(ContactParameters::dampingFactor(0.0), std::invalid_argument);
    EXPECT_THROW(ContactParameters::dampingFactor(1.01), std::invalid_argument);
    EXPECT_THROW(ContactParameters::dampingFactor(-0.5), std::invalid_argument);
}

TEST(ContactParameters, ContactTimeAndRestitutionEqs5To7) {
    const double meff = effectiveMass(), kn = 400.0;
    // Undamped: t_c = π sqrt(m_eff/k_n), e = 1.
    EXPECT_NEAR(ContactParameters::contactTime(meff, kn, 0.0), kPi * std::sqrt(meff / kn),
                1e-15 * kPi * std::sqrt(meff / kn));
    EXPECT_EQ(ContactParameters::restitution(meff, kn, 0.0), 1.0);
    for (double e : {0.05, 0.5, 0.9, 0.99, 1.0}) {
        const double eta = ContactParameters::normalDamping(meff, kn, e);
        const double w = std::sqrt(kn / meff - eta * eta / (4.0 * meff * meff));
        EXPECT_NEAR(ContactParameters::frequency(meff, kn, eta), w, 1e-14 * w);
        EXPECT_NEAR(ContactParameters::contactTime(meff, kn, eta), kPi / w, 1e-14 * kPi / w);
        // Eq. 10 is the inverse of Eq. 7.
        EXPECT_NEAR(ContactParameters::restitution(meff, kn, eta), e, 1e-13);
    }
    // Critically damped and beyond: no oscillation, no contact time.
    EXPECT_THROW(ContactParameters::frequency(meff, kn, 2.0 * std::sqrt(meff * kn)),
                 std::invalid_argument);
}

TEST(ContactParameters, ClosedFormsDescribeTheDampedOscillator) {
    // Integrate m δ'' = −k δ − η δ' from δ = 0, δ' = v0 with RK4 at a tiny step until δ comes
    // back to zero; the duration is t_c (Eq. 5) and −δ'/v0 there is e_n (Eq. 7).
    const double meff = effectiveMass(), kn = 400.0, v0 = 1.0;
    for (double e : {0.3, 0.5, 0.9, 1.0}) {
        const double eta = ContactParameters::normalDamping(meff, kn, e);
        const double tc = ContactParameters::contactTime(meff, kn, eta);
        const double h = tc / 20000.0;
        auto acc = [&](double x, double v) { return -(kn * x + eta * v) / meff; };
        double x = 0.0, v = v0, t = 0.0;
        for (;;) {
            const double k1x = v, k1v = acc(x, v);
            const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
            const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
            const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
            const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
            const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
            if (t > 0.5 * tc && xn <= 0.0) {
                // Crossing inside the last step: linear in time to O(h²), ample here.
                const double s = x / (x - xn);
                t += s * h;
                v += s * (vn - v);
                break;
            }
            x = xn;
            v = vn;
            t += h;
        }
        EXPECT_NEAR(t / tc, 1.0, 1e-6) << "e_n = " << e;
        EXPECT_NEAR(-v / v0, ContactParameters::restitution(meff, kn, eta), 1e-6) << "e_n = " << e;
        EXPECT_NEAR(-v / v0, e, 1e-6) << "e_n = " << e;
    }
}

TEST(ContactParameters, EffectiveYoungsModulusInvertsEqs8To9) {
    const double reff = 0.5 * kDiameter, meff = effectiveMass();
    for (double vchar : {0.1, 1.0, 3.0}) {
        for (double kn : {1.0, 400.0, 1e5}) {
            const double y = ContactParameters::effectiveYoungsModulus(kn, reff, meff, vchar);
            const double back = std::pow(16.0 / 15.0, 0.8) * std::pow(reff, 0.4) *
                                std::pow(y, 0.8) * std::pow(meff, 0.2) * std::pow(vchar, 0.4);
            EXPECT_NEAR(back, kn, 1e-12 * kn);
        }
    }
    // Y = 2 (1 − ν²) Y_eff for equal spheres of one material.
    EXPECT_NEAR(ContactParameters::youngsModulus(1e6, 0.45), 2.0 * (1.0 - 0.45 * 0.45) * 1e6, 1e-6);
}

}  // namespace
}  // namespace pendular::contact
