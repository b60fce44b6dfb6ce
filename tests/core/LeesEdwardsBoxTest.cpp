// Tests of core::LeesEdwardsBox: offset bookkeeping, wrapping and minimum images (docs/physics.md
// §2).
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>

#include "core/LeesEdwardsBox.hpp"

namespace pendular::core {
namespace {

constexpr double kH = 8e-3;      // box edge [m]
constexpr double kGamma = 10.0;  // shear rate [1/s]
constexpr double kTol = 1e-15;   // round-off on lengths of order H [m]

TEST(LeesEdwardsBox, RejectsNonPositiveLength) {
    EXPECT_THROW(LeesEdwardsBox(0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(LeesEdwardsBox(-1.0, 1.0), std::invalid_argument);
}

TEST(LeesEdwardsBox, GeometryAndMeanFlow) {
    const LeesEdwardsBox box(kH, kGamma);
    EXPECT_DOUBLE_EQ(box.length(), kH);
    EXPECT_DOUBLE_EQ(box.volume(), kH * kH * kH);
    EXPECT_DOUBLE_EQ(box.shearRate(), kGamma);
    EXPECT_DOUBLE_EQ(box.imageVelocity(), kGamma * kH);
    EXPECT_DOUBLE_EQ(box.offset(), 0.0);
    // u(y) = γ (y − H/2): zero in the middle, ±γH/2 at the walls.
    EXPECT_DOUBLE_EQ(box.meanVelocity(0.5 * kH), 0.0);
    EXPECT_DOUBLE_EQ(box.meanVelocity(kH), 0.5 * kGamma * kH);
    EXPECT_DOUBLE_EQ(box.meanVelocity(0.0), -0.5 * kGamma * kH);
}

TEST(LeesEdwardsBox, OffsetAdvancesByGammaHdtModuloH) {
    LeesEdwardsBox box(kH, kGamma);
    const double dt = 1.234e-3;
    double expected = 0.0;
    for (int n = 0; n < 1000; ++n) {
        box.advance(dt);
        expected += kGamma * kH * dt;
        ASSERT_GE(box.offset(), 0.0);
        ASSERT_LT(box.offset(), kH);
        // Δ(t) = γ H t (mod H); the sum accumulates round-off of a few ulp of γHt per step.
        const double reduced = expected - kH * std::floor(expected / kH);
        ASSERT_NEAR(box.offset(), reduced, 1e-12 * kH) << "step " << n;
    }
    // The strain covered is γ t = 12.34, so the image has gone 12 times round.
    EXPECT_NEAR(expected / kH, 12.34, 1e-9);
}

TEST(LeesEdwardsBox, NegativeShearAndSetOffsetStayInRange) {
    LeesEdwardsBox box(kH, -kGamma);
    box.advance(0.01);  // −γ H dt = −0.1 H
    EXPECT_NEAR(box.offset(), 0.9 * kH, kTol);
    box.setOffset(-0.25 * kH);
    EXPECT_NEAR(box.offset(), 0.75 * kH, kTol);
    box.setOffset(2.5 * kH);
    EXPECT_NEAR(box.offset(), 0.5 * kH, kTol);
    box.setOffset(kH);
    EXPECT_EQ(box.offset(), 0.0);
    // A tiny negative offset must not come back as H (half-open range).
    box.setOffset(-std::numeric_limits<double>::denorm_min());
    EXPECT_GE(box.offset(), 0.0);
    EXPECT_LT(box.offset(), kH);
}

TEST(LeesEdwardsBox, WrapThroughTopShiftsXAndVxByMinusOffsetAndMinusGammaH) {
    LeesEdwardsBox box(kH, kGamma);
    box.setOffset(0.4 * kH);
    Vec3 x(0.7 * kH, 1.02 * kH, 0.5 * kH);
    Vec3 v(0.1, 0.2, 0.3);
    box.wrap(x, v);
    // x − Δ = 0.3 H, y − H = 0.02 H; v_x − γH.
    EXPECT_NEAR(x.x(), 0.3 * kH, kTol);
    EXPECT_NEAR(x.y(), 0.02 * kH, kTol);
    EXPECT_NEAR(x.z(), 0.5 * kH, kTol);
    EXPECT_NEAR(v.x(), 0.1 - kGamma * kH, 1e-15);
    EXPECT_EQ(v.y(), 0.2);
    EXPECT_EQ(v.z(), 0.3);
}

TEST(LeesEdwardsBox, WrapThroughBottomShiftsXAndVxByPlusOffsetAndPlusGammaH) {
    LeesEdwardsBox box(kH, kGamma);
    box.setOffset(0.4 * kH);
    Vec3 x(0.7 * kH, -0.01 * kH, 0.5 * kH);
    Vec3 v(0.1, -0.2, 0.3);
    box.wrap(x, v);
    // x + Δ = 1.1 H → 0.1 H (periodic in x), y + H = 0.99 H; v_x + γH.
    EXPECT_NEAR(x.x(), 0.1 * kH, kTol);
    EXPECT_NEAR(x.y(), 0.99 * kH, kTol);
    EXPECT_NEAR(v.x(), 0.1 + kGamma * kH, 1e-15);
    EXPECT_EQ(v.y(), -0.2);
}

TEST(LeesEdwardsBox, WrapInXAndZIsPlainPeriodic) {
    LeesEdwardsBox box(kH, kGamma);
    box.setOffset(0.4 * kH);
    Vec3 x(-0.1 * kH, 0.5 * kH, 1.25 * kH);
    Vec3 v(0.1, 0.2, 0.3);
    const Vec3 v0 = v;
    box.wrap(x, v);
    EXPECT_NEAR(x.x(), 0.9 * kH, kTol);
    EXPECT_NEAR(x.y(), 0.5 * kH, kTol);
    EXPECT_NEAR(x.z(), 0.25 * kH, kTol);
    EXPECT_EQ(v, v0);
    // Round-off: a position a hair below zero must land in [0, H), never on H.
    Vec3 y(-1e-300, 0.5 * kH, -1e-300);
    box.wrap(y, v);
    EXPECT_GE(y.x(), 0.0);
    EXPECT_LT(y.x(), kH);
    EXPECT_GE(y.z(), 0.0);
    EXPECT_LT(y.z(), kH);
}

TEST(LeesEdwardsBox, WrappedPointIsAnImageOfTheOriginal) {
    // A point outside the box and its wrapped copy must be the same particle: their minimum
    // image separation and relative velocity (image velocity included) are zero.
    LeesEdwardsBox box(kH, kGamma);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 1.3), off(0.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        box.setOffset(off(rng) * kH);
        const Vec3 x0(u(rng) * kH, u(rng) * kH, u(rng) * kH);
        const Vec3 v0(0.1, -0.2, 0.05);
        Vec3 x = x0, v = v0;
        box.wrap(x, v);
        for (int c = 0; c < 3; ++c) {
            ASSERT_GE(x[c], 0.0);
            ASSERT_LT(x[c], kH);
        }
        Vec3 d = x0 - x;
        double dvx = v0.x() - v.x();
        box.minimumImage(d, dvx);
        ASSERT_LT(d.norm(), 1e-14 * kH) << "sample " << k;
        ASSERT_NEAR(dvx, 0.0, 1e-14 * kGamma * kH) << "sample " << k;
    }
}

TEST(LeesEdwardsBox, MinimumImageAcrossTheShearedBoundary) {
    LeesEdwardsBox box(kH, kGamma);
    const double d = 1e-3;
    box.setOffset(0.3 * kH);
    // i just below the top, j just above the bottom, placed so that the image of j above,
    // (x_j + Δ, y_j + H), sits 0.5 d above i and 0.1 d beside it.
    const Vec3 xi(0.5 * kH, kH - 0.2 * d, 0.5 * kH);
    const Vec3 xj(0.5 * kH - 0.3 * kH + 0.1 * d, 0.3 * d, 0.5 * kH);
    Vec3 sep = xi - xj;
    double dvx = 0.0;
    box.minimumImage(sep, dvx);
    EXPECT_NEAR(sep.x(), -0.1 * d, kTol);
    EXPECT_NEAR(sep.y(), -0.5 * d, kTol);
    EXPECT_NEAR(sep.z(), 0.0, kTol);
    // The image of j above moves with +γH, so v_i − v_j(image) = −γH for particles at rest.
    EXPECT_NEAR(dvx, -kGamma * kH, 1e-15);
    // And the reverse pair.
    Vec3 back = xj - xi;
    double dvxBack = 0.0;
    box.minimumImage(back, dvxBack);
    EXPECT_NEAR((back + sep).norm(), 0.0, kTol);
    EXPECT_NEAR(dvxBack, kGamma * kH, 1e-15);
    // Without the offset the same pair would be far apart in x: the offset matters.
    LeesEdwardsBox plain(kH, kGamma);
    Vec3 plainSep = xi - xj;
    plain.minimumImage(plainSep);
    EXPECT_GT(plainSep.norm(), 0.25 * kH);
}

/// The minimum image as plain branches, one image shift at a time (the reference the pair loop's
/// branch-free form must reproduce bit for bit).
void branchedImage(double h, double offset, double gamma, double& dx, double& dy, double& dz,
                   double& dvx) {
    if (dy > 0.5 * h) {
        dy -= h;
        dx -= offset;
        dvx -= gamma * h;
    } else if (dy < -0.5 * h) {
        dy += h;
        dx += offset;
        dvx += gamma * h;
    }
    for (int k = 0; k < 2; ++k) {
        if (dx > 0.5 * h)
            dx -= h;
        else if (dx < -0.5 * h)
            dx += h;
    }
    if (dz > 0.5 * h)
        dz -= h;
    else if (dz < -0.5 * h)
        dz += h;
}

TEST(LeesEdwardsBox, BranchFreeMinimumImageEqualsThePlainBranchesBitForBit) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0), o(0.0, 1.0);
    for (int k = 0; k < 20000; ++k) {
        const double gamma = k % 3 == 0 ? -kGamma : kGamma;
        LeesEdwardsBox box(kH, gamma);
        box.setOffset(o(rng) * kH);
        // Differences of positions in [0, H): every component in (−H, H), some at ±H/2 and ±0.
        double dx = u(rng) * kH, dy = u(rng) * kH, dz = u(rng) * kH;
        if (k % 7 == 0) dy = (k % 2 ? 0.5 : -0.5) * kH;
        if (k % 11 == 0) dy = k % 2 ? 0.0 : -0.0;
        double ex = dx, ey = dy, ez = dz, ev = k % 5 == 0 ? -0.0 : u(rng);
        const double v0 = ev;
        branchedImage(kH, box.offset(), gamma, ex, ey, ez, ev);
        double fx = dx, fy = dy, fz = dz, fv = v0;
        box.minimumImage(fx, fy, fz, fv);
        const double sy = box.batchMinimumImage(dx, dy, dz);
        for (const auto& [got, want] : std::initializer_list<std::pair<double, double>>{
                 {dx, ex}, {dy, ey}, {dz, ez}, {fx, ex}, {fy, ey}, {fz, ez}, {fv, ev}}) {
            ASSERT_EQ(std::signbit(got), std::signbit(want)) << k;
            ASSERT_EQ(got, want) << k;
        }
        ASSERT_EQ(v0 - sy * box.imageVelocity(), ev) << k;
    }
}

TEST(LeesEdwardsBox, MinimumImageMatchesBruteForceOverImages) {
    // Brute force over the images x_j + (k_x H + k_y Δ, k_y H, k_z H). Where the closest image
    // is nearer than H/2 it is unique and minimumImage must find it (only such pairs interact).
    LeesEdwardsBox box(kH, kGamma);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0, acrossY = 0;
    for (int k = 0; k < 20000; ++k) {
        box.setOffset(u(rng) * kH);
        const Vec3 xi(u(rng) * kH, u(rng) * kH, u(rng) * kH);
        const Vec3 xj(u(rng) * kH, u(rng) * kH, u(rng) * kH);
        Vec3 best = Vec3::Zero();
        double bestDvx = 0.0;
        double best2 = std::numeric_limits<double>::infinity();
        for (int ky = -1; ky <= 1; ++ky)
            for (int kx = -2; kx <= 2; ++kx)
                for (int kz = -1; kz <= 1; ++kz) {
                    const Vec3 image = xj + Vec3(kx * kH + ky * box.offset(), ky * kH, kz * kH);
                    const Vec3 sep = xi - image;
                    if (sep.squaredNorm() < best2) {
                        best2 = sep.squaredNorm();
                        best = sep;
                        bestDvx = -ky * kGamma * kH;
                    }
                }
        if (best2 >= 0.25 * kH * kH) continue;
        ++checked;
        if (bestDvx != 0.0) ++acrossY;
        Vec3 sep = xi - xj;
        double dvx = 0.0;
        box.minimumImage(sep, dvx);
        ASSERT_NEAR((sep - best).norm(), 0.0, 1e-14 * kH) << "sample " << k;
        ASSERT_EQ(dvx, bestDvx) << "sample " << k;
    }
    EXPECT_GT(checked, 5000);
    EXPECT_GT(acrossY, 500);  // the boundary case was exercised
}

}  // namespace
}  // namespace pendular::core

namespace pendular::core {
namespace {

// The wrap of a point one image away, as a loop over images (what wrap() did before it became
// constant time): the normal case must stay bit-identical to it.
void wrapByLoop(const LeesEdwardsBox& box, Vec3& x, Vec3& v) {
    const double h = box.length();
    while (x.y() >= h) {
        x.y() -= h;
        x.x() -= box.offset();
        v.x() -= box.imageVelocity();
    }
    while (x.y() < 0.0) {
        x.y() += h;
        x.x() += box.offset();
        v.x() += box.imageVelocity();
    }
    for (int k : {0, 2}) {
        x[k] = std::fmod(x[k], h);
        if (x[k] < 0.0) x[k] += h;
        if (x[k] >= h) x[k] -= h;
    }
}

TEST(LeesEdwardsBox, WrapWithinOneBoxLengthIsBitIdenticalToTheLoopOverImages) {
    LeesEdwardsBox box(kH, kGamma);
    box.setOffset(0.37 * kH);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-kH, 2.0 * kH);
    for (int k = 0; k < 100000; ++k) {
        Vec3 x(u(rng), u(rng), u(rng)), v(u(rng), u(rng), u(rng));
        if (k % 7 == 0) x.y() = -1e-300;  // rounds to y = H, as before
        Vec3 xr = x, vr = v;
        EXPECT_TRUE(box.wrap(x, v));
        wrapByLoop(box, xr, vr);
        for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(x[c], xr[c]) << k << " " << c;
            ASSERT_EQ(v[c], vr[c]) << k << " " << c;
        }
    }
}

TEST(LeesEdwardsBox, WrapOfAFarPointIsOneShiftIntoTheBoxAndEnds) {
    // A diverged run: the loop over images never ended on these.
    LeesEdwardsBox box(kH, kGamma);
    box.setOffset(0.25 * kH);
    for (const double y : {1e300, -1e300, 1e20, -3.5e12, 1e6 * kH + 0.5 * kH}) {
        Vec3 x(0.5 * kH, y, 0.5 * kH), v(0.0, 0.0, 0.0);
        EXPECT_TRUE(box.wrap(x, v)) << y;
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(x[c], 0.0) << y;
            EXPECT_LT(x[c], kH) << y;
        }
        // v_x shifted by k images' γH, k = floor(y/H).
        EXPECT_NEAR(v.x(), -std::floor(y / kH) * box.imageVelocity(),
                    1e-12 * std::abs(std::floor(y / kH) * box.imageVelocity()))
            << y;
    }
    // 10⁶ images up: y mod H exactly, x moved by 10⁶ Δ (mod H).
    Vec3 x(0.5 * kH, 1e6 * kH + 0.5 * kH, 0.5 * kH), v(0.0, 0.0, 0.0);
    box.wrap(x, v);
    EXPECT_NEAR(x.y(), std::fmod(1e6 * kH + 0.5 * kH, kH), 1e-18);
    EXPECT_NEAR(x.x(), 0.5 * kH, 1e-9);  // 10⁶ quarter boxes: a whole number of boxes
}

TEST(LeesEdwardsBox, WrapOfANonFinitePointEndsAndSaysSo) {
    const LeesEdwardsBox box(kH, kGamma);
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const Vec3& bad : {Vec3(0.0, inf, 0.0), Vec3(0.0, -inf, 0.0), Vec3(0.0, nan, 0.0),
                            Vec3(inf, 0.5 * kH, 0.0), Vec3(0.0, 0.5 * kH, nan)}) {
        Vec3 x = bad, v(0.0, 0.0, 0.0);
        EXPECT_FALSE(box.wrap(x, v)) << bad.x() << " " << bad.y() << " " << bad.z();
    }
    Vec3 x(0.5 * kH, 0.5 * kH, 0.5 * kH), v(nan, 0.0, 0.0);
    EXPECT_FALSE(box.wrap(x, v));  // a non-finite velocity too
}

}  // namespace
}  // namespace pendular::core
