// Tests of contact::LinearSpringDashpot: Eqs. 2–4, symmetry of the pair, Newton's third law for
// forces and torques, torque signs, the tangential spring in the tangent plane
// (docs/physics.md §1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include "contact/ContactParameters.hpp"
#include "contact/LinearSpringDashpot.hpp"

namespace pendular::contact {
namespace {

constexpr double kRadius = 0.5e-3;
constexpr double kDensity = 1000.0;
constexpr double kKn = 400.0;

double sphereMass(double r) { return kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r; }
double sphereInertia(double r) { return 0.4 * sphereMass(r) * r * r; }

/// One side of a pair: position, radius, velocity, angular velocity.
struct Sphere {
    Vec3 x;
    double r;
    Vec3 v;
    Vec3 w;
};

ContactGeometry geometryOf(const Sphere& i, const Sphere& j) {
    ContactGeometry g;
    const Vec3 d = i.x - j.x;
    g.distance = d.norm();
    g.normal = d / g.distance;
    g.overlap = i.r + j.r - g.distance;
    g.relativeVelocity = i.v - j.v;
    return g;
}

ContactForce forceOf(const LinearSpringDashpot& model, const Sphere& i, const Sphere& j, double dt,
                     Vec3& spring) {
    const double meff = sphereMass(i.r) * sphereMass(j.r) / (sphereMass(i.r) + sphereMass(j.r));
    return model.force(geometryOf(i, j), i.r, j.r, i.w, j.w, meff, dt, spring);
}

/// Relative velocity of the material points of i and j at the contact point, which lies at
/// distance r − δ/2 from each centre on the line of centres.
Vec3 contactPointVelocity(const Sphere& i, const Sphere& j) {
    const ContactGeometry g = geometryOf(i, j);
    const Vec3& n = g.normal;
    const Vec3 vi = i.v + i.w.cross(-(i.r - 0.5 * g.overlap) * n);
    const Vec3 vj = j.v + j.w.cross((j.r - 0.5 * g.overlap) * n);
    return vi - vj;
}

Vec3 tangentialPart(const Vec3& a, const Vec3& n) { return a - a.dot(n) * n; }

/// A random touching pair: overlap up to 2 % of d, speeds of order 0.1 m/s, spins of order
/// 100 rad/s (r w ~ 0.05 m/s), unequal radii.
struct RandomPair {
    Sphere i, j;
    Vec3 spring;
};

RandomPair randomPair(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    RandomPair p;
    const double ri = kRadius * (0.8 + 0.4 * pos(rng)), rj = kRadius * (0.8 + 0.4 * pos(rng));
    const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
    const double overlap = 0.02 * kRadius * (0.05 + pos(rng));
    p.i = {Vec3(1e-3, 2e-3, 3e-3) + (ri + rj - overlap) * n, ri, 0.1 * Vec3(u(rng), u(rng), u(rng)),
           100.0 * Vec3(u(rng), u(rng), u(rng))};
    p.j = {Vec3(1e-3, 2e-3, 3e-3), rj, 0.1 * Vec3(u(rng), u(rng), u(rng)),
           100.0 * Vec3(u(rng), u(rng), u(rng))};
    // A spring left from the previous step, slightly out of the current tangent plane.
    p.spring = 1e-6 * tangentialPart(Vec3(u(rng), u(rng), u(rng)), n) + 1e-8 * u(rng) * n;
    return p;
}

LinearSpringDashpot model(double restitution, double friction, double ratio = 1.0) {
    return LinearSpringDashpot({kKn, restitution, ratio, friction});
}

double contactTime() {
    const double meff = 0.5 * sphereMass(kRadius);
    return ContactParameters::contactTime(meff, kKn, 0.0);
}

TEST(LinearSpringDashpot, RejectsInvalidCoefficients) {
    EXPECT_THROW(LinearSpringDashpot({0.0, 0.9, 1.0, 0.1}), std::invalid_argument);
    EXPECT_THROW(LinearSpringDashpot({kKn, 0.9, 0.0, 0.1}), std::invalid_argument);
    EXPECT_THROW(LinearSpringDashpot({kKn, 0.9, 1.0, -0.1}), std::invalid_argument);
    EXPECT_THROW(LinearSpringDashpot({kKn, 0.0, 1.0, 0.1}), std::invalid_argument);
    EXPECT_THROW(LinearSpringDashpot({kKn, 1.5, 1.0, 0.1}), std::invalid_argument);
}

TEST(LinearSpringDashpot, CoefficientsFollowEq10AndStiffnessRatio) {
    const LinearSpringDashpot m = model(0.9, 0.1, 0.5);
    EXPECT_DOUBLE_EQ(m.kn(), kKn);
    EXPECT_DOUBLE_EQ(m.kt(), 0.5 * kKn);
    EXPECT_DOUBLE_EQ(m.friction(), 0.1);
    const double meff = 0.5 * sphereMass(kRadius);
    EXPECT_NEAR(m.normalDamping(meff), ContactParameters::normalDamping(meff, kKn, 0.9),
                1e-15 * m.normalDamping(meff));
}

TEST(LinearSpringDashpot, NormalForceIsSpringMinusDashpotEq2) {
    const LinearSpringDashpot m = model(0.5, 0.3);
    const double overlap = 1e-5, vn = -0.2;  // approaching
    const Vec3 n = Vec3(1, 2, 2) / 3.0;
    Sphere j{Vec3::Zero(), kRadius, Vec3::Zero(), Vec3::Zero()};
    Sphere i{(2 * kRadius - overlap) * n, kRadius, vn * n, Vec3::Zero()};
    Vec3 spring = Vec3::Zero();
    const ContactForce c = forceOf(m, i, j, 1e-6, spring);
    const double eta = m.normalDamping(0.5 * sphereMass(kRadius));
    const double fn = kKn * overlap - eta * vn;
    EXPECT_NEAR(c.normalForce, fn, 1e-12 * fn);
    EXPECT_NEAR((c.force - fn * n).norm(), 0.0, 1e-12 * fn);
    EXPECT_NEAR(c.torqueI.norm(), 0.0, 1e-20);
    EXPECT_NEAR(c.torqueJ.norm(), 0.0, 1e-20);
    EXPECT_NEAR(spring.norm(), 0.0, 1e-20);
}

TEST(LinearSpringDashpot, StickingTangentialForceIsSpringPlusDashpotEq3) {
    const LinearSpringDashpot m = model(0.9, 10.0);  // μ large: no sliding
    std::mt19937_64 rng(3);
    RandomPair p = randomPair(rng);
    const Vec3 n = geometryOf(p.i, p.j).normal;
    const double dt = contactTime() / 64.0;
    const double meff =
        sphereMass(p.i.r) * sphereMass(p.j.r) / (sphereMass(p.i.r) + sphereMass(p.j.r));
    const double etat = m.normalDamping(meff);  // η_t = η_n at stiffness ratio 1
    const Vec3 before = p.spring;
    Vec3 spring = p.spring;
    const ContactForce c = forceOf(m, p.i, p.j, dt, spring);
    // Rotated into the tangent plane with its length kept, then incremented by v_t Δt.
    Vec3 rotated = tangentialPart(before, n);
    rotated *= before.norm() / rotated.norm();
    const Vec3 vt = tangentialPart(contactPointVelocity(p.i, p.j), n);
    EXPECT_NEAR((spring - (rotated + vt * dt)).norm(), 0.0, 1e-12 * spring.norm());
    const Vec3 ft = tangentialPart(c.force, n);
    EXPECT_NEAR((ft - (-m.kt() * spring - etat * vt)).norm(), 0.0, 1e-12 * ft.norm());
}

TEST(LinearSpringDashpot, CoulombBoundTruncatesForceAndSpringEq4) {
    std::mt19937_64 rng(5);
    int sliding = 0;
    for (int k = 0; k < 2000; ++k) {
        const double mu = (k % 2 == 0) ? 0.05 : 0.5;
        const LinearSpringDashpot m = model(0.7, mu);
        RandomPair p = randomPair(rng);
        const Vec3 n = geometryOf(p.i, p.j).normal;
        Vec3 spring = p.spring;
        const ContactForce c = forceOf(m, p.i, p.j, contactTime() / 50.0, spring);
        const double fn = c.force.dot(n);
        const double ft = tangentialPart(c.force, n).norm();
        EXPECT_NEAR(fn, c.normalForce, 1e-12 * std::abs(c.force.norm()));
        ASSERT_LE(ft, mu * std::abs(fn) * (1.0 + 1e-12)) << "sample " << k;
        if (ft >= mu * std::abs(fn) * (1.0 - 1e-12)) {
            ++sliding;
            // Sliding: the spring is truncated to |k_t u_t| = μ |f_n|.
            EXPECT_NEAR(m.kt() * spring.norm(), mu * std::abs(fn), 1e-12 * mu * std::abs(fn));
        }
        EXPECT_NEAR(spring.dot(n), 0.0, 1e-12 * spring.norm());
    }
    EXPECT_GT(sliding, 200);
    EXPECT_LT(sliding, 1800);
}

TEST(LinearSpringDashpot, CoulombBoundUsesMagnitudeOfAttractiveNormalForce) {
    // Separating fast at a small overlap: k_n δ − η_n v_n < 0 (the force is not clipped).
    const LinearSpringDashpot m = model(0.3, 0.2);
    Sphere j{Vec3::Zero(), kRadius, Vec3::Zero(), Vec3::Zero()};
    Sphere i{Vec3(2 * kRadius - 1e-8, 0, 0), kRadius, Vec3(0.5, 0.3, 0), Vec3::Zero()};
    Vec3 spring(0, 2e-6, 0);
    const ContactForce c = forceOf(m, i, j, 1e-6, spring);
    ASSERT_LT(c.normalForce, 0.0);
    const double ft = Vec3(0, c.force.y(), c.force.z()).norm();
    EXPECT_GT(ft, 0.0);
    EXPECT_NEAR(ft, 0.2 * std::abs(c.normalForce), 1e-12 * ft);
}

TEST(LinearSpringDashpot, SwappingIAndJFlipsForceAndSwapsTorques) {
    std::mt19937_64 rng(17);
    for (int k = 0; k < 500; ++k) {
        const LinearSpringDashpot m = model(0.8, (k % 2 == 0) ? 0.05 : 5.0);
        RandomPair p = randomPair(rng);
        Vec3 springIJ = p.spring, springJI = -p.spring;
        const double dt = contactTime() / 50.0;
        const ContactForce ij = forceOf(m, p.i, p.j, dt, springIJ);
        const ContactForce ji = forceOf(m, p.j, p.i, dt, springJI);
        const double scale = ij.force.norm();
        const double tscale = std::max(ij.torqueI.norm(), ij.torqueJ.norm()) + 1e-300;
        ASSERT_NEAR((ji.force + ij.force).norm(), 0.0, 1e-12 * scale) << k;
        ASSERT_NEAR((ji.torqueI - ij.torqueJ).norm(), 0.0, 1e-12 * tscale) << k;
        ASSERT_NEAR((ji.torqueJ - ij.torqueI).norm(), 0.0, 1e-12 * tscale) << k;
        ASSERT_NEAR(ji.normalForce, ij.normalForce, 1e-12 * scale) << k;
        ASSERT_NEAR((springJI + springIJ).norm(), 0.0, 1e-12 * springIJ.norm()) << k;
    }
}

TEST(LinearSpringDashpot, ForcesAndTorquesConserveAngularMomentum) {
    // Newton's third law in the strong form: i gets f and τ_i, j gets −f and τ_j, so about any
    // origin the pair adds x_i × f − x_j × f + τ_i + τ_j = d × f + τ_i + τ_j, which must vanish.
    // It does when the tangential force acts at one contact point, r_i − δ/2 from x_i and
    // r_j − δ/2 from x_j; lever arms r_i, r_j would leave −δ n × f_t.
    std::mt19937_64 rng(23);
    for (int k = 0; k < 500; ++k) {
        const LinearSpringDashpot m = model(0.8, (k % 2 == 0) ? 0.05 : 5.0);
        RandomPair p = randomPair(rng);
        Vec3 spring = p.spring;
        const ContactForce c = forceOf(m, p.i, p.j, contactTime() / 50.0, spring);
        const Vec3 d = p.i.x - p.j.x;
        const Vec3 ft = tangentialPart(c.force, d.normalized());
        ASSERT_GT(ft.norm(), 0.0);
        const Vec3 total = d.cross(c.force) + c.torqueI + c.torqueJ;
        ASSERT_LT(total.norm(), 1e-12 * d.norm() * ft.norm()) << "sample " << k;
    }
}

TEST(LinearSpringDashpot, FrictionPowerIsNeverPositive) {
    // With no normal relative motion the contact forces can only dissipate: the power
    // f·(v_i − v_j) + τ_i·w_i + τ_j·w_j equals f_t · (slip at the contact point), and a freshly
    // sliding contact (no stored spring) has f_t antiparallel to the slip.
    std::mt19937_64 rng(29);
    for (int k = 0; k < 500; ++k) {
        const LinearSpringDashpot m = model((k % 3 == 0) ? 1.0 : 0.8, 0.1);
        RandomPair p = randomPair(rng);
        const Vec3 n = geometryOf(p.i, p.j).normal;
        p.i.v -= (p.i.v - p.j.v).dot(n) * n;  // v_n = 0
        Vec3 spring = Vec3::Zero();
        const ContactForce c = forceOf(m, p.i, p.j, contactTime() / 50.0, spring);
        const double power =
            c.force.dot(p.i.v - p.j.v) + c.torqueI.dot(p.i.w) + c.torqueJ.dot(p.j.w);
        const Vec3 slip = tangentialPart(contactPointVelocity(p.i, p.j), n);
        const Vec3 ft = tangentialPart(c.force, n);
        ASSERT_LT(power, 0.0) << "sample " << k;
        ASSERT_NEAR(power, ft.dot(slip), 1e-12 * ft.norm() * slip.norm()) << "sample " << k;
        ASSERT_NEAR(power, -ft.norm() * slip.norm(), 1e-12 * ft.norm() * slip.norm()) << k;
    }
}

/// Advances both spheres by the contact force and torques for a short time τ (explicit Euler;
/// τ is 1/1000 of a contact time, so the change of the slip is first order in τ).
void impulse(const ContactForce& c, Sphere& i, Sphere& j, double tau) {
    i.v += tau / sphereMass(i.r) * c.force;
    j.v -= tau / sphereMass(j.r) * c.force;
    i.w += tau / sphereInertia(i.r) * c.torqueI;
    j.w += tau / sphereInertia(j.r) * c.torqueJ;
}

TEST(LinearSpringDashpot, SphereSlidingOnAnotherLosesRelativeTangentialVelocity) {
    // i rests on top of j (n = +y) and slides in +x: friction on i points along −x and spins it
    // about −z (rolling forward); friction on j points along +x at its top and spins j about −z
    // too. Both changes shrink the slip at the contact point.
    const LinearSpringDashpot m = model(0.9, 0.3);
    const double overlap = 1e-5;
    Sphere j{Vec3::Zero(), kRadius, Vec3::Zero(), Vec3::Zero()};
    Sphere i{Vec3(0, 2 * kRadius - overlap, 0), kRadius, Vec3(0.1, 0, 0), Vec3::Zero()};
    Vec3 spring = Vec3::Zero();
    const double tau = contactTime() / 1000.0;
    const ContactForce c = forceOf(m, i, j, tau, spring);
    EXPECT_LT(c.force.x(), 0.0);
    EXPECT_LT(c.torqueI.z(), 0.0);
    EXPECT_LT(c.torqueJ.z(), 0.0);  // the bottom sphere is dragged forward at its top
    const double slipBefore = tangentialPart(contactPointVelocity(i, j), Vec3::UnitY()).norm();
    impulse(c, i, j, tau);
    const double slipAfter = tangentialPart(contactPointVelocity(i, j), Vec3::UnitY()).norm();
    EXPECT_LT(slipAfter, slipBefore);
}

TEST(LinearSpringDashpot, SpinningSphereIsBrakedByFriction) {
    // i spins about +z on top of j: its bottom point moves along +x, friction on i points
    // along −x and its torque opposes the spin.
    const LinearSpringDashpot m = model(0.9, 0.3);
    const double overlap = 1e-5;
    Sphere j{Vec3::Zero(), kRadius, Vec3::Zero(), Vec3::Zero()};
    Sphere i{Vec3(0, 2 * kRadius - overlap, 0), kRadius, Vec3::Zero(), Vec3(0, 0, 200.0)};
    Vec3 spring = Vec3::Zero();
    const double tau = contactTime() / 1000.0;
    const ContactForce c = forceOf(m, i, j, tau, spring);
    EXPECT_LT(c.force.x(), 0.0);
    EXPECT_LT(c.torqueI.z(), 0.0);
    const double slipBefore = tangentialPart(contactPointVelocity(i, j), Vec3::UnitY()).norm();
    const double energyBefore = 0.5 * sphereInertia(kRadius) * i.w.squaredNorm();
    impulse(c, i, j, tau);
    const double slipAfter = tangentialPart(contactPointVelocity(i, j), Vec3::UnitY()).norm();
    EXPECT_LT(slipAfter, slipBefore);
    EXPECT_LT(i.w.z(), 200.0);
    const double energyAfter =
        0.5 * sphereMass(kRadius) * (i.v.squaredNorm() + j.v.squaredNorm()) +
        0.5 * sphereInertia(kRadius) * (i.w.squaredNorm() + j.w.squaredNorm());
    EXPECT_LT(energyAfter, energyBefore);
}

TEST(LinearSpringDashpot, SpringStaysInTangentPlaneAsTheNormalTurns) {
    // Two spheres rolling round each other without slip: the normal turns, the spring must be
    // carried in the current tangent plane with its length unchanged (no slip, no increment).
    const LinearSpringDashpot m = model(0.9, 10.0);
    const double overlap = 1e-5, dist = 2 * kRadius - overlap;
    Vec3 spring(0, 0, 3e-7);  // along z, tangent to the first normal (x)
    spring += Vec3(0, 2e-7, 0);
    const double length = spring.norm();
    for (int k = 0; k <= 100; ++k) {
        const double phi = 0.01 * k;  // normal turning in the x-y plane
        const Vec3 n(std::cos(phi), std::sin(phi), 0.0);
        Sphere j{Vec3::Zero(), kRadius, Vec3::Zero(), Vec3::Zero()};
        Sphere i{dist * n, kRadius, Vec3::Zero(), Vec3::Zero()};
        const ContactForce c = forceOf(m, i, j, 1e-6, spring);
        ASSERT_NEAR(spring.dot(n), 0.0, 1e-15 * length) << k;
        ASSERT_NEAR(spring.norm(), length, 1e-13 * length) << k;
        ASSERT_NEAR(c.force.dot(n), kKn * overlap, 1e-12 * kKn * overlap) << k;
        ASSERT_NEAR(tangentialPart(c.force, n).norm(), m.kt() * length, 1e-12 * m.kt() * length);
    }
}

// ---------------------------------------------------------------------------------------------
// The kernel (LinearSpringDashpot::Kernel): the law on components that force() and the SIMD
// lanes of solver::ContactBatch both run.
// ---------------------------------------------------------------------------------------------

TEST(LinearSpringDashpot, KernelTakesTheModelsCoefficients) {
    // k_n, k_t = ratio k_n, β_n of Eq. 10, β_t = ratio β_n and μ come from the model object:
    // η_n = β_n sqrt(m_eff k_n) is the model's normalDamping() exactly.
    const LinearSpringDashpot m = model(0.7, 0.25, 0.4);
    const LinearSpringDashpot::Kernel k = m.kernel();
    EXPECT_EQ(k.kn, kKn);
    EXPECT_EQ(k.kt, m.kt());
    EXPECT_EQ(k.kt, 0.4 * kKn);
    EXPECT_EQ(k.friction, 0.25);
    EXPECT_EQ(k.betaN, ContactParameters::dampingFactor(0.7));
    EXPECT_EQ(k.betaT, 0.4 * k.betaN);
    for (const double meff : {1e-7, 2.6e-7, 1e-5})
        EXPECT_EQ(k.betaN * std::sqrt(meff * k.kn), m.normalDamping(meff)) << meff;
    EXPECT_EQ(model(1.0, 0.1).kernel().betaN, 0.0);  // elastic: no dashpot
}

/// The law in vector form (Eigen products, branches for the rotation and the Coulomb cut), as
/// LinearSpringDashpot::force was written before the kernel: an independent formulation of
/// Eqs. 2–4 with the contact-point lever arms of the class comment.
ContactForce vectorForm(const LinearSpringDashpot& m, const ContactGeometry& g, double ri,
                        double rj, const Vec3& wi, const Vec3& wj, double meff, double dt,
                        Vec3& springT) {
    const Vec3& n = g.normal;
    const double armI = ri - 0.5 * g.overlap, armJ = rj - 0.5 * g.overlap;
    const Vec3 vrel = g.relativeVelocity - (armI * wi + armJ * wj).cross(n);
    const double vn = vrel.dot(n);
    const Vec3 vt = vrel - vn * n;
    const double etan = m.normalDamping(meff);
    const double etat = m.kt() / m.kn() * etan;
    const double fn = m.kn() * g.overlap - etan * vn;
    const double len2 = springT.squaredNorm();
    if (len2 > 0.0) {
        springT -= springT.dot(n) * n;
        const double newLen2 = springT.squaredNorm();
        if (newLen2 > 0.0) springT *= std::sqrt(len2 / newLen2);
    }
    springT += vt * dt;
    Vec3 ft = -m.kt() * springT - etat * vt;
    const double ftMax = m.friction() * std::abs(fn);
    if (ft.squaredNorm() > ftMax * ftMax) {
        ft *= ftMax / ft.norm();
        springT = -ft / m.kt();
    }
    ContactForce out;
    out.force = fn * n + ft;
    out.torqueI = -armI * n.cross(ft);
    out.torqueJ = -armJ * n.cross(ft);
    out.normalForce = fn;
    return out;
}

TEST(LinearSpringDashpot, KernelMatchesTheVectorFormOfTheLaw) {
    // Sticking and sliding contacts, fresh and tilted springs, unequal spheres, e_n < 1 and = 1,
    // k_t/k_n != 1: force, torques, normal force and spring to round-off.
    std::mt19937_64 rng(31);
    int sliding = 0;
    double worst = 0.0;
    for (int k = 0; k < 3000; ++k) {
        const LinearSpringDashpot m =
            model((k % 5 == 0) ? 1.0 : 0.75, (k % 3 == 0) ? 5.0 : 0.08, (k % 2 == 0) ? 1.0 : 0.6);
        RandomPair p = randomPair(rng);
        if (k % 7 == 0) p.spring = Vec3::Zero();  // a fresh contact
        const ContactGeometry g = geometryOf(p.i, p.j);
        const double meff =
            sphereMass(p.i.r) * sphereMass(p.j.r) / (sphereMass(p.i.r) + sphereMass(p.j.r));
        const double dt = contactTime() / 50.0;
        Vec3 springKernel = p.spring, springVector = p.spring;
        const ContactForce a = m.force(g, p.i.r, p.j.r, p.i.w, p.j.w, meff, dt, springKernel);
        const ContactForce b = vectorForm(m, g, p.i.r, p.j.r, p.i.w, p.j.w, meff, dt, springVector);
        const double scale = b.force.norm(), tscale = b.torqueI.norm() + b.torqueJ.norm() + 1e-300;
        const double e =
            std::max({(a.force - b.force).norm() / scale, (a.torqueI - b.torqueI).norm() / tscale,
                      (a.torqueJ - b.torqueJ).norm() / tscale,
                      std::abs(a.normalForce - b.normalForce) / scale,
                      (springKernel - springVector).norm() / (springVector.norm() + 1e-300)});
        worst = std::max(worst, e);
        ASSERT_LT(e, 1e-13) << "sample " << k;
        const Vec3 ft = b.force - b.normalForce * g.normal;
        if (ft.norm() >= (1.0 - 1e-12) * m.friction() * std::abs(b.normalForce)) ++sliding;
    }
    std::printf("[ info     ] %d of 3000 sliding, worst relative difference %.1e\n", sliding,
                worst);
    EXPECT_GT(sliding, 300);
    EXPECT_LT(sliding, 2700);
}

TEST(LinearSpringDashpot, KernelOnComponentsGivesTheClosedForms) {
    // The kernel called on components as ContactBatch calls it: a head-on approach with spin
    // and a spring in the tangent plane; normal force k_n δ − η_n v_n (Eq. 2), sticking
    // tangential force −k_t u − η_t v_t (Eq. 3) with u = u_0 + v_t Δt, torques
    // −(r − δ/2) n × f_t.
    const LinearSpringDashpot m = model(0.8, 10.0, 0.5);
    const double delta = 2e-5, vn = -0.3, dt = 1e-6, meff = 0.5 * sphereMass(kRadius);
    const ContactLane::Geometry g{0.0, 1.0, 0.0, delta};  // n = +y
    // Slip at the contact point: v_i − v_j − ((r − δ/2)(w_i + w_j)) × n; w along z gives a
    // slip along x: −(arm (w_i + w_j)) ẑ × ŷ = +arm (w_i + w_j) x̂.
    const double arm = kRadius - 0.5 * delta, wz = 40.0;
    const ContactLane::Motion motion{0.0, vn,  0.0, 0.0,     0.0,     wz,
                                     0.0, 0.0, wz,  kRadius, kRadius, meff};
    ContactLane::Spring u{1e-7, 0.0, -2e-7};
    const ContactLane::Force f = m.kernel()(g, motion, dt, u);
    const double etan = m.normalDamping(meff), etat = 0.5 * etan;
    const double vt = 2.0 * arm * wz;
    EXPECT_NEAR(f.normalForce, kKn * delta - etan * vn, 1e-14 * kKn * delta);
    EXPECT_NEAR(f.fy, f.normalForce, 1e-14 * std::abs(f.normalForce));
    EXPECT_NEAR(u.ux, 1e-7 + vt * dt, 1e-20);
    EXPECT_EQ(u.uy, 0.0);
    EXPECT_EQ(u.uz, -2e-7);
    const double ftx = -m.kt() * u.ux - etat * vt, ftz = -m.kt() * u.uz;
    EXPECT_NEAR(f.fx, ftx, 1e-13 * std::abs(ftx));
    EXPECT_NEAR(f.fz, ftz, 1e-13 * std::abs(ftz));
    // n × f_t = ŷ × (ftx, 0, ftz) = (ftz, 0, −ftx).
    EXPECT_NEAR(f.tix, -arm * ftz, 1e-13 * arm * std::abs(ftz));
    EXPECT_NEAR(f.tiz, arm * ftx, 1e-13 * arm * std::abs(ftx));
    EXPECT_EQ(f.tjx, f.tix);  // equal radii: equal arms
    EXPECT_EQ(f.tjz, f.tiz);
    EXPECT_EQ(f.tiy, 0.0);
}

TEST(LinearSpringDashpot, KernelCutsAtTheCoulombLimit) {
    // A large stored spring at small friction: |f_t| = μ |f_n| and u = −f_t/k_t (Eq. 4).
    const LinearSpringDashpot m = model(0.9, 0.1);
    const double delta = 1e-5, meff = 0.5 * sphereMass(kRadius);
    const ContactLane::Geometry g{1.0, 0.0, 0.0, delta};  // n = +x, v_n = 0
    const ContactLane::Motion motion{0.0, 0.0, 0.0, 0.0,     0.0,     0.0,
                                     0.0, 0.0, 0.0, kRadius, kRadius, meff};
    ContactLane::Spring u{0.0, 3e-5, 4e-5};  // |k_t u| = 0.02 N against μ k_n δ = 4e-4 N
    const ContactLane::Force f = m.kernel()(g, motion, 1e-6, u);
    const double fn = kKn * delta;
    EXPECT_EQ(f.normalForce, fn);
    EXPECT_NEAR(std::hypot(f.fy, f.fz), 0.1 * fn, 1e-15 * fn);
    EXPECT_NEAR(f.fy / f.fz, 0.75, 1e-14);  // along −u
    EXPECT_LT(f.fy, 0.0);
    EXPECT_EQ(u.uy, -f.fy / m.kt());
    EXPECT_EQ(u.uz, -f.fz / m.kt());
    EXPECT_EQ(u.ux, 0.0);
}

TEST(LinearSpringDashpot, ElasticEnergyIsHalfKDeltaSquaredPlusHalfKtUSquared) {
    const LinearSpringDashpot m = model(0.9, 0.1, 0.5);
    const Vec3 u(1e-6, -2e-6, 0.5e-6);
    EXPECT_NEAR(m.elasticEnergy(3e-5, u), 0.5 * kKn * 9e-10 + 0.25 * kKn * u.squaredNorm(),
                1e-15 * kKn * 9e-10);
    EXPECT_EQ(m.elasticEnergy(0.0, Vec3::Zero()), 0.0);
}

}  // namespace
}  // namespace pendular::contact
