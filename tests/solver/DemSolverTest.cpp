// Tests of solver::DemSolver against exact results: binary collisions (Eqs. 5–7,
// docs/physics.md §8), conservation laws with friction, the Verlet/Lees–Edwards pair loop against
// an all-pairs computation, the steady shear profile and energy conservation of an elastic gas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <ostream>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cohesion/PitoisViscous.hpp"
#include "cohesion/WillettCapillary.hpp"
#include "contact/ContactParameters.hpp"
#include "contact/HertzMindlin.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::solver {
namespace {

using contact::ContactParameters;
using contact::HertzMindlin;
using contact::LinearSpringDashpot;

constexpr double kD = 1e-3;  // d_p [m]
constexpr double kR = 0.5 * kD;
constexpr double kDensity = 1000.0;  // ρ_p [kg/m³]
constexpr double kPi = std::numbers::pi;

/// Threads of the solver under test: ctest runs this binary once with 1 and once with 2
/// (PENDULAR_TEST_THREADS, tests/solver/CMakeLists.txt); results must hold for both.
int testThreads() {
    const char* s = std::getenv("PENDULAR_TEST_THREADS");
    return s ? std::max(1, std::atoi(s)) : 1;
}

double sphereMass() { return kDensity * kPi / 6.0 * kD * kD * kD; }
double sphereInertia() { return 0.4 * sphereMass() * kR * kR; }

/// Index of the particle with the given id (the solver may reorder particles at list builds).
std::size_t indexOf(const DemSolver& s, std::int64_t id) {
    const auto& ids = s.particles().id();
    return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
}

// ---------------------------------------------------------------------------------------------
// Binary collisions
// ---------------------------------------------------------------------------------------------

/// Two equal spheres in a box large enough that nothing wraps (H = 20 d, γ = 0). Sphere 0
/// approaches sphere 1 along +x with velocity `approach` (+ transverse parts), both get a common
/// `drift` velocity so that total momentum and angular momentum about the origin are not zero.
/// k_n = 400 N/m: what Eqs. 8–9 give for Y = 5 MPa, ν = 0.45 at 1 m/s (largest overlap 2.6 % d).
struct CollisionCase {
    const char* name;
    double restitution;
    double friction;
    int stepsPerContactTime;
    Vec3 approach;  // velocity of sphere 0 relative to sphere 1 [m/s]
    Vec3 spin0 = Vec3::Zero();
    Vec3 spin1 = Vec3::Zero();
    bool expectSliding = false;
};

constexpr double kKn = 400.0;

void PrintTo(const CollisionCase& c, std::ostream* os) { *os << c.name; }

struct Collision {
    explicit Collision(const CollisionCase& c)
        : meff(0.5 * sphereMass()),
          model({kKn, c.restitution, 1.0, c.friction}),
          etan(model.normalDamping(meff)),
          tc(ContactParameters::contactTime(meff, kKn, etan)),
          dt(tc / c.stepsPerContactTime),
          solver(makeSolver(c)) {}

    DemSolver makeSolver(const CollisionCase& c) const {
        const double h = 20.0 * kD;
        const Vec3 centre(0.5 * h, 0.5 * h, 0.5 * h);
        // Contact starts 10.37 steps in: the first touching step is not aligned with a step.
        const double gap = 10.37 * dt * c.approach.x();
        const Vec3 drift(0.3, -0.2, 0.1);
        core::Particles p;
        p.add(0, centre - Vec3(2.0 * kR + gap, 0, 0), kR, kDensity);
        p.add(1, centre, kR, kDensity);
        p.velocity()[0] = c.approach + drift;
        p.velocity()[1] = drift;
        p.angularVelocity()[0] = c.spin0;
        p.angularVelocity()[1] = c.spin1;
        return DemSolver(
            std::move(p), core::LeesEdwardsBox(h, 0.0), model,
            DemSettings{.timeStep = dt,
                        .skin = 0.1 * kD,
                        .sortInterval = 1,
                        .threads = testThreads(),
                        .minParticlesPerThread = 1});  // sort at every build: reorders too
    }

    /// δ = 2r − |x_0 − x_1|.
    double overlap() const {
        const auto& x = solver.particles().position();
        Vec3 d = x[indexOf(solver, 0)] - x[indexOf(solver, 1)];
        solver.box().minimumImage(d);
        return 2.0 * kR - d.norm();
    }
    Vec3 normal() const {
        const auto& x = solver.particles().position();
        Vec3 d = x[indexOf(solver, 0)] - x[indexOf(solver, 1)];
        solver.box().minimumImage(d);
        return d.normalized();
    }
    Vec3 relativeVelocity() const {
        const auto& v = solver.particles().velocity();
        return v[indexOf(solver, 0)] - v[indexOf(solver, 1)];
    }

    double meff;
    LinearSpringDashpot model;
    double etan, tc, dt;
    DemSolver solver;
};

class HeadOnCollision : public ::testing::TestWithParam<std::pair<double, int>> {};

TEST_P(HeadOnCollision, RestitutionAndContactTimeMatchEqs5To7) {
    const auto [en, stepsPerTc] = GetParam();
    Collision c({"headOn", en, 0.0, stepsPerTc, Vec3(1.0, 0.0, 0.0)});
    const double eTheory = ContactParameters::restitution(c.meff, kKn, c.etan);
    ASSERT_NEAR(eTheory, en, 1e-12);

    const double vnBefore = c.relativeVelocity().dot(c.normal());  // < 0: approaching
    ASSERT_LT(vnBefore, 0.0);
    // Contact start and end: the zero crossings of δ(t), interpolated linearly between steps.
    double previous = c.overlap(), tStart = -1.0, tEnd = -1.0;
    ASSERT_LT(previous, 0.0);
    for (int n = 1; n <= 20 * stepsPerTc && tEnd < 0.0; ++n) {
        c.solver.step();
        const double now = c.overlap();
        const double t = c.solver.time();
        if (tStart < 0.0 && now > 0.0) tStart = t - c.dt * now / (now - previous);
        if (tStart >= 0.0 && previous > 0.0 && now <= 0.0)
            tEnd = t - c.dt + c.dt * previous / (previous - now);
        previous = now;
    }
    ASSERT_GT(tStart, 0.0);
    ASSERT_GT(tEnd, tStart);
    c.solver.step();  // separated: velocities no longer change
    const double vnAfter = c.relativeVelocity().dot(c.normal());
    const double e = -vnAfter / vnBefore;
    const double duration = tEnd - tStart;
    std::printf(
        "[ info     ] e_n = %.2f, t_c/dt = %d: restitution %.6f (error %+.3f %%), "
        "contact time error %+.3f %%\n",
        en, stepsPerTc, e, 100.0 * (e / eTheory - 1.0), 100.0 * (duration / c.tc - 1.0));
    EXPECT_NEAR(e / eTheory, 1.0, 0.01);
    EXPECT_NEAR(duration / c.tc, 1.0, 0.01);
    // Head-on without friction: no transverse motion and no spin.
    EXPECT_LT(c.relativeVelocity().cross(c.normal()).norm(), 1e-12);
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(c.solver.particles().angularVelocity()[i], Vec3::Zero());
}

INSTANTIATE_TEST_SUITE_P(
    Eqs5To7, HeadOnCollision,
    ::testing::Values(std::pair{0.5, 64}, std::pair{0.9, 64}, std::pair{1.0, 64},
                      std::pair{0.5, 50}, std::pair{0.9, 50}, std::pair{1.0, 50}),
    [](const auto& info) {
        return "e" + std::to_string(static_cast<int>(std::lround(100 * info.param.first))) + "_tc" +
               std::to_string(info.param.second);
    });

/// Head-on collisions with contact::HertzMindlin: the restitution is e_n (Tsuji damping with the
/// force not clipped), the contact time Hertz's closed form for e_n = 1, and its damped value
/// (HertzMindlin::dampedCollision) otherwise. Y = 5 MPa, ν = 0.45, 1 m/s; Δt = t_c/N_tc with
/// Hertz's t_c at that speed.
class HertzHeadOnCollision : public ::testing::TestWithParam<std::pair<double, int>> {};

TEST_P(HertzHeadOnCollision, RestitutionAndContactTimeMatchHertz) {
    const auto [en, stepsPerTc] = GetParam();
    const HertzMindlin model(HertzMindlin::ofMaterial(5e6, 0.45, en, 0.0));
    const double meff = 0.5 * sphereMass();
    const double v = 1.0;
    const double ystar = model.coefficients().effectiveYoungsModulus;
    const double tc =
        HertzMindlin::contactTime(meff, HertzMindlin::reducedRadius(kR, kR), ystar, v);
    const double dt = tc / stepsPerTc;
    const double h = 20.0 * kD;
    const Vec3 centre(0.5 * h, 0.5 * h, 0.5 * h);
    core::Particles p;
    p.add(0, centre - Vec3(2.0 * kR + 10.37 * dt * v, 0, 0), kR, kDensity);
    p.add(1, centre, kR, kDensity);
    p.velocity()[0] = Vec3(v, 0.0, 0.0);
    DemSolver s(std::move(p), core::LeesEdwardsBox(h, 0.0), model,
                DemSettings{.timeStep = dt,
                            .skin = 0.1 * kD,
                            .sortInterval = 1,
                            .threads = testThreads(),
                            .minParticlesPerThread = 1});
    auto gap = [&] {
        const auto& x = s.particles().position();
        return 2.0 * kR - (x[indexOf(s, 0)] - x[indexOf(s, 1)]).norm();
    };
    auto vx = [&] {
        const auto& u = s.particles().velocity();
        return u[indexOf(s, 0)].x() - u[indexOf(s, 1)].x();
    };
    double previous = gap(), tStart = -1.0, tEnd = -1.0, maxOverlap = 0.0;
    for (int n = 1; n <= 20 * stepsPerTc && tEnd < 0.0; ++n) {
        s.step();
        const double now = gap();
        const double t = s.time();
        maxOverlap = std::max(maxOverlap, now);
        if (tStart < 0.0 && now > 0.0) tStart = t - dt * now / (now - previous);
        if (tStart >= 0.0 && previous > 0.0 && now <= 0.0)
            tEnd = t - dt + dt * previous / (previous - now);
        previous = now;
    }
    ASSERT_GT(tStart, 0.0);
    ASSERT_GT(tEnd, tStart);
    s.step();
    const double e = -vx() / v;
    const auto damped = HertzMindlin::dampedCollision(en);
    const double duration = tEnd - tStart;
    std::printf(
        "[ info     ] Hertz e_n = %.2f, t_c/dt = %d: restitution %.6f (error %+.3f %%), "
        "contact time / Hertz %.5f (damped theory %.5f), max overlap / theory %.5f\n",
        en, stepsPerTc, e, 100.0 * (e / en - 1.0), duration / tc, damped.durationFactor,
        maxOverlap / HertzMindlin::maxOverlap(meff, 0.5 * kR, ystar, v));
    EXPECT_NEAR(e / en, 1.0, 0.01);
    EXPECT_NEAR(duration / (damped.durationFactor * tc), 1.0, 0.01);
    if (en == 1.0) {
        EXPECT_NEAR(duration / tc, 1.0, 0.01);
        EXPECT_NEAR(maxOverlap / HertzMindlin::maxOverlap(meff, 0.5 * kR, ystar, v), 1.0, 0.01);
    }
}

INSTANTIATE_TEST_SUITE_P(Hertz, HertzHeadOnCollision,
                         ::testing::Values(std::pair{0.5, 50}, std::pair{0.9, 50},
                                           std::pair{1.0, 50}, std::pair{0.5, 64}),
                         [](const auto& info) {
                             return "e" +
                                    std::to_string(
                                        static_cast<int>(std::lround(100 * info.param.first))) +
                                    "_tc" + std::to_string(info.param.second);
                         });

class ObliqueCollision : public ::testing::TestWithParam<CollisionCase> {};

TEST_P(ObliqueCollision, CoulombBoundEnergyAndMomentaOverTheCollision) {
    const CollisionCase& cc = GetParam();
    Collision c(cc);
    DemSolver& s = c.solver;
    const double mu = cc.friction;
    s.computeForces();

    const double k0 = s.kineticEnergy();
    const Vec3 p0 = s.momentum(), l0 = s.angularMomentum();
    auto momentumScale = [&] {
        double sp = 0.0, sl = 0.0;
        const auto& p = s.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            sp += p.mass()[i] * p.velocity()[i].norm();
            sl += p.mass()[i] * p.position()[i].norm() * p.velocity()[i].norm() +
                  sphereInertia() * p.angularVelocity()[i].norm();
        }
        return std::pair{sp, sl};
    };
    // Velocity Verlet keeps a shadow energy; for a linear spring of frequency ω the true energy
    // differs from it by (ωΔt)²/4 times the energy in the spring. The stiffest mode here is the
    // tangential one: k_t = k_n acting on the effective slip mass m/7 = (2/7) m_eff (rotation
    // included), ω_t² = 3.5 ω_0², ω_0² = k_n/m_eff. So E may rise above an earlier value by at
    // most about 3.5 (ω_0Δt)²/4 times the largest elastic energy (2.1e-3 at t_c/64); a torque
    // or dashpot of the wrong sign gains energy at O(1) of the elastic energy instead.
    const double w0dt = std::sqrt(kKn / c.meff) * c.dt;
    const double riseFactor = 3.5 * w0dt * w0dt / 4.0;

    double energyMin = s.kineticEnergy() + s.elasticEnergy();
    double maxRise = 0.0, maxElastic = 0.0, maxRatio = 0.0, maxDp = 0.0, maxDl = 0.0;
    int slidingSteps = 0, contactSteps = 0;
    bool touched = false;
    int n = 0;
    for (; n < 20 * cc.stepsPerContactTime; ++n) {
        s.step();
        const double delta = c.overlap();
        const double elastic = s.elasticEnergy();
        const double energy = s.kineticEnergy() + elastic;
        maxRise = std::max(maxRise, energy - energyMin);
        energyMin = std::min(energyMin, energy);
        maxElastic = std::max(maxElastic, elastic);

        // Coulomb on the pair force, read back as the total force on sphere 0.
        const Vec3 f = s.particles().force()[indexOf(s, 0)];
        const Vec3 nrm = c.normal();
        const double fn = f.dot(nrm);
        const double ft = (f - fn * nrm).norm();
        if (delta > 0.0) {
            ++contactSteps;
            touched = true;
            ASSERT_LE(ft, mu * std::abs(fn) + 1e-12 * f.norm()) << "step " << n;
            maxRatio = std::max(maxRatio, ft / (mu * std::abs(fn)));
            if (ft >= mu * std::abs(fn) * (1.0 - 1e-9)) ++slidingSteps;
        } else {
            ASSERT_EQ(f, Vec3::Zero());
        }
        const auto [sp, sl] = momentumScale();
        maxDp = std::max(maxDp, (s.momentum() - p0).norm() / sp);
        maxDl = std::max(maxDl, (s.angularMomentum() - l0).norm() / sl);
        if (touched && delta < 0.0) break;
    }
    ASSERT_TRUE(touched);
    ASSERT_LT(n, 20 * cc.stepsPerContactTime) << "collision did not end";
    const double k1 = s.kineticEnergy();
    std::printf(
        "[ info     ] %s: %d contact steps, %d sliding, max |f_t|/(mu|f_n|) %.4f, "
        "energy rise %.2e of max elastic (bound %.2e), K1/K0 %.6f, "
        "|dP|/P %.1e, |dL|/L %.1e\n",
        cc.name, contactSteps, slidingSteps, maxRatio, maxRise / maxElastic, riseFactor, k1 / k0,
        maxDp, maxDl);
    EXPECT_LE(maxRise, riseFactor * maxElastic);
    EXPECT_LE(k1, k0);
    EXPECT_LT(maxDp, 1e-12);
    EXPECT_LT(maxDl, 1e-12);
    if (cc.expectSliding) {
        EXPECT_GT(slidingSteps, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(
    WithFriction, ObliqueCollision,
    ::testing::Values(
        // The study's Table 1 collision (v_x = 1 m/s, v_y = 0.01 m/s).
        CollisionCase{"table1_mu01", 0.9, 0.1, 64, Vec3(1.0, 0.01, 0.0), Vec3::Zero(), Vec3::Zero(),
                      true},
        CollisionCase{"table1_mu05", 0.9, 0.5, 64, Vec3(1.0, 0.01, 0.0), Vec3::Zero(), Vec3::Zero(),
                      true},
        // Elastic normal part: only friction (and the discarded spring) can take energy.
        CollisionCase{"elastic_mu05", 1.0, 0.5, 64, Vec3(1.0, 0.01, 0.0)},
        // Strongly oblique: sliding during most of the contact.
        CollisionCase{"oblique_mu01", 0.9, 0.1, 64, Vec3(1.0, 0.3, -0.2), Vec3::Zero(),
                      Vec3::Zero(), true},
        CollisionCase{"oblique_mu05_tc50", 0.9, 0.5, 50, Vec3(1.0, 0.3, -0.2), Vec3::Zero(),
                      Vec3::Zero(), true},
        // Spin: r w = 1 m/s on sphere 0, a tumbling sphere 1.
        CollisionCase{"spin_mu01", 0.9, 0.1, 64, Vec3(1.0, 0.01, 0.0), Vec3(0, 0, -2000.0),
                      Vec3(300.0, 0.0, 500.0), true},
        CollisionCase{"spin_mu05_elastic", 1.0, 0.5, 64, Vec3(1.0, 0.01, 0.0),
                      Vec3(0, 1000.0, -2000.0), Vec3::Zero(), true}),
    [](const auto& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------------------------------------
// Sheared and periodic boxes
// ---------------------------------------------------------------------------------------------

/// Box of edge H = 8 d with N = round(φ H³/(π d³/6)) equal spheres on randomly chosen sites of
/// a body-centred cubic lattice of cells³ cells, each jittered by up to ±0.02 d per component.
/// With 7 cells the nearest sites are 0.99 d apart (φ up to 0.67, overlaps of about 1 % of d),
/// with 6 cells 1.15 d (φ up to 0.44, no overlaps). Velocities: the imposed shear flow
/// u(y) = γ (y − H/2) plus Gaussian fluctuations of σ per component.
core::Particles latticeBox(double volumeFraction, double h, double gamma, double sigma, int cells,
                           std::uint64_t seed) {
    const double a = h / cells;
    std::vector<Vec3> sites;
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j)
            for (int k = 0; k < cells; ++k) {
                sites.emplace_back((i + 0.25) * a, (j + 0.25) * a, (k + 0.25) * a);
                sites.emplace_back((i + 0.75) * a, (j + 0.75) * a, (k + 0.75) * a);
            }
    const auto n = static_cast<std::size_t>(
        std::lround(volumeFraction * h * h * h / (kPi / 6.0 * kD * kD * kD)));
    EXPECT_LE(n, sites.size());
    std::mt19937_64 rng(seed);
    std::shuffle(sites.begin(), sites.end(), rng);
    std::uniform_real_distribution<double> jitter(-0.02 * kD, 0.02 * kD);
    std::normal_distribution<double> thermal(0.0, sigma);
    core::Particles p;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 x = sites[i] + Vec3(jitter(rng), jitter(rng), jitter(rng));
        p.add(static_cast<std::int64_t>(i), x, kR, kDensity);
        p.velocity()[i] =
            Vec3(gamma * (x.y() - 0.5 * h) + thermal(rng), thermal(rng), thermal(rng));
    }
    return p;
}

/// Shear case inputs: γ = 10 1/s, k_n = ρ d³ (γ/γ*)² (Eq. 26), Δt = t_c/50. The imposed shear
/// rate of the box may be 0 (no shear); velocity fluctuations are σ = 0.5 d · 10 1/s.
struct ShearCase {
    double gammaStar;
    double restitution;
    double friction;
    double skinInDiameters;
    bool hertz = false;  ///< HertzMindlin with the largest overlap of k_n at γ d_p
    /// Liquid bridges (Willett capillary and Pitois viscous forces) on the pairs closer than
    /// half their rupture distance at the start, held for the whole run (no transfer pass).
    bool bridges = false;
};

/// The bridges of the LeesEdwardsPairLoop cases: V_b = 10⁻⁴ d³ (rupture at s_r = 0.046 d),
/// σ_l and μ_l chosen so that the bridge forces are of the order of the contact forces
/// (k_n = 4.4·10⁻⁶ N/m at γ* = 0.15), contact angle 0.
constexpr double kBridgeVolume = 1e-4 * kD * kD * kD;
BridgePass bridgeLaws() {
    return BridgePass(cohesion::WillettCapillary({.surfaceTension = 2e-9, .contactAngle = 0.0}),
                      cohesion::PitoisViscous({.viscosity = 1e-8}));
}

/// Gives the solver bridgeLaws() and a bridge of kBridgeVolume on every listed pair closer than
/// half the rupture distance, with the near range reaching every bridge to its rupture (no
/// transfer pass: the bridges stay). Returns the number of bridges.
int addBridges(DemSolver& s) {
    const double rupture = std::cbrt(kBridgeVolume);
    s.setInteractionRange(rupture);
    s.setBridgeForces(bridgeLaws());
    s.updateNeighbours();
    const auto& x = s.particles().position();
    const auto off = s.neighbours().offsets();
    const auto nb = s.neighbours().neighbours();
    auto hist = s.neighbours().history();
    int bridges = 0;
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            Vec3 d = x[i] - x[nb[k]];
            s.box().minimumImage(d);
            if (d.norm() - kD < 0.5 * rupture) {
                hist[k].hasBridge = true;
                hist[k].bridgeVolume = kBridgeVolume;
                ++bridges;
            }
        }
    return bridges;
}

DemSolver shearSolver(const ShearCase& c, double volumeFraction, double gamma, std::uint64_t seed,
                      int latticeCells = 7) {
    const double h = 8.0 * kD;
    const double shearRate = 10.0;
    const double kn =
        ContactParameters::stiffnessFromShearRate(kDensity, kD, shearRate, c.gammaStar);
    const LinearSpringDashpot linear({kn, c.restitution, 1.0, c.friction});
    const double meff = 0.5 * sphereMass();
    const double tc = ContactParameters::contactTime(meff, kn, linear.normalDamping(meff));
    contact::ContactModel model = linear;
    if (c.hertz) {
        const double ystar =
            HertzMindlin::effectiveYoungsModulusOf(kn, meff, 0.5 * kR, shearRate * kD);
        model = HertzMindlin({ystar, 0.4 * ystar, c.restitution, c.friction});
    }
    return DemSolver(latticeBox(volumeFraction, h, gamma, 0.5 * shearRate * kD, latticeCells, seed),
                     core::LeesEdwardsBox(h, gamma), model,
                     DemSettings{.timeStep = tc / 50.0,
                                 .skin = c.skinInDiameters * kD,
                                 .sortInterval = 20,
                                 .threads = testThreads(),
                                 .minParticlesPerThread = 32});
}

void PrintTo(const ShearCase& c, std::ostream* os) {
    *os << (c.hertz ? "hertzMindlin, " : "") << (c.bridges ? "bridges, " : "") << "gamma* "
        << c.gammaStar << ", e_n " << c.restitution << ", mu " << c.friction << ", skin "
        << c.skinInDiameters << " d";
}

using IdPair = std::pair<std::int64_t, std::int64_t>;

/// Listed pairs (by id) whose history satisfies `has`.
template <class Has>
std::set<IdPair> solverPairs(const DemSolver& s, Has has) {
    std::set<IdPair> pairs;
    const auto& id = s.particles().id();
    const auto off = s.neighbours().offsets();
    const auto nb = s.neighbours().neighbours();
    const auto hist = s.neighbours().history();
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
            if (has(hist[k]))
                pairs.insert({std::min(id[i], id[nb[k]]), std::max(id[i], id[nb[k]])});
    return pairs;
}

/// Pairs with δ > 0 as the solver saw them in its last force evaluation.
std::set<IdPair> solverContacts(const DemSolver& s) {
    return solverPairs(s, [](const neighbour::PairHistory& h) { return h.touched; });
}

struct AllPairsContacts {
    std::set<IdPair> pairs;
    std::vector<Vec3> force;  // by id: Σ_j (k_n δ − η_n v_n) n (μ = 0)
    // by id: Σ_j of the magnitudes of the terms of f_ij (spring, dashpot, capillary, viscous),
    // for the round-off tolerance: terms that nearly cancel (a contact held by a bridge) leave
    // their round-off in a small sum
    std::vector<double> scale;
    int acrossBoundary = 0;  // contacts whose minimum image crosses y = 0 / y = H
    int bridgeForces = 0;    // bridged pairs whose laws give a force
};

/// Pairs holding a bridge in the solver's history (by id).
std::set<IdPair> solverBridges(const DemSolver& s) {
    return solverPairs(s, [](const neighbour::PairHistory& h) { return h.hasBridge; });
}

/// All N(N−1)/2 pairs by minimum Lees–Edwards image, forces from the normal contact law of
/// the solver's model (Eq. 2 for the linear spring, Hertz's for hertzMindlin) with the given
/// velocities (by id).
AllPairsContacts allPairs(const DemSolver& s, const std::vector<Vec3>& velocityById,
                          const std::set<IdPair>& bridged = {}) {
    const auto& p = s.particles();
    const auto& box = s.box();
    const double meff = 0.5 * sphereMass();
    const auto normalForce = [&](double delta, double vn, double ri, double rj) {
        return std::visit([&](const auto& m) { return m.normalForce(delta, vn, ri, rj, meff); },
                          s.contactModel());
    };
    AllPairsContacts out;
    out.force.assign(p.size(), Vec3::Zero());
    out.scale.assign(p.size(), 0.0);
    for (std::size_t a = 0; a < p.size(); ++a)
        for (std::size_t b = a + 1; b < p.size(); ++b) {
            Vec3 d = p.position()[a] - p.position()[b];
            const bool crosses = std::abs(d.y()) > 0.5 * box.length();
            const auto ia = static_cast<std::size_t>(p.id()[a]);
            const auto ib = static_cast<std::size_t>(p.id()[b]);
            double dvx = velocityById[ia].x() - velocityById[ib].x();
            box.minimumImage(d, dvx);
            const double dist = d.norm();
            const double delta = p.radius()[a] + p.radius()[b] - dist;
            const IdPair key{std::min(p.id()[a], p.id()[b]), std::max(p.id()[a], p.id()[b])};
            if (bridged.count(key)) {
                // The bridge laws of the solver on this pair, by the minimum image.
                const Vec3 n = d / dist;
                Vec3 dv = velocityById[ia] - velocityById[ib];
                dv.x() = dvx;
                const cohesion::BridgeLane lane{.separation = dist - p.radius()[a] - p.radius()[b],
                                                .bridgeVolume = kBridgeVolume,
                                                .ri = p.radius()[a],
                                                .rj = p.radius()[b],
                                                .normalVelocity = dv.dot(n)};
                const auto& laws = s.bridgeForces();
                const double fc =
                    std::get<cohesion::WillettCapillary>(laws.capillary()).kernel()(lane);
                const double fv = std::get<cohesion::PitoisViscous>(laws.viscous()).kernel()(lane);
                const Vec3 f = (fv - fc) * n;
                out.force[ia] += f;
                out.force[ib] -= f;
                out.scale[ia] += std::abs(fc) + std::abs(fv);
                out.scale[ib] += std::abs(fc) + std::abs(fv);
                if (fc != 0.0 || fv != 0.0) ++out.bridgeForces;
            }
            if (!(delta > 0.0)) continue;
            out.pairs.insert(key);
            if (crosses) ++out.acrossBoundary;
            const Vec3 n = d / dist;
            Vec3 dv = velocityById[ia] - velocityById[ib];
            dv.x() = dvx;
            const double fn = normalForce(delta, dv.dot(n), p.radius()[a], p.radius()[b]);
            const double spring = normalForce(delta, 0.0, p.radius()[a], p.radius()[b]);
            const Vec3 f = fn * n;
            out.force[ia] += f;
            out.force[ib] -= f;
            const double terms = std::abs(spring) + std::abs(fn - spring);
            out.scale[ia] += terms;
            out.scale[ib] += terms;
        }
    return out;
}

class LeesEdwardsPairLoop : public ::testing::TestWithParam<ShearCase> {};

TEST_P(LeesEdwardsPairLoop, MatchesAllPairsMinimumImageEveryStep) {
    // φ = 0.6, γ* = 0.15: the strain per step is γΔt = 1.61 γ*/50 (γ t_c = π sqrt(π/12) γ*),
    // so 2000 steps shear the box by γt = 9.6: the boundary offset goes round almost ten times.
    const ShearCase& c = GetParam();
    const double gamma = 10.0;
    DemSolver s = shearSolver(c, 0.6, gamma, 2024);
    const std::size_t n = s.particles().size();
    const double h = s.box().length();
    const double dt = s.timeStep();
    // The linked-cell path needs 3 cells of at least the cut-off d + skin per side.
    const int cells = static_cast<int>(std::floor(h / (kD + c.skinInDiameters * kD)));
    const bool frictionless = c.friction == 0.0;

    if (c.bridges) addBridges(s);
    s.computeForces();
    std::vector<Vec3> velocity(n), force(n);
    auto byId = [&](const std::vector<Vec3>& a, std::vector<Vec3>& out) {
        for (std::size_t i = 0; i < n; ++i)
            out[static_cast<std::size_t>(s.particles().id()[i])] = a[i];
    };
    int crossings = 0, maxContacts = 0, maxBridgeForces = 0;
    double maxForceError = 0.0;
    const int steps = 2000;
    for (int step = 1; step <= steps; ++step) {
        // The pair loop sees the velocities predicted for the end of the step,
        // v_n + Δt f_n/m (two half kicks of f_n), with v_x − γH / + γH for particles that
        // crossed the top / bottom during the drift.
        byId(s.particles().velocity(), velocity);
        byId(s.particles().force(), force);
        std::vector<double> yBefore(n);
        for (std::size_t i = 0; i < n; ++i)
            yBefore[static_cast<std::size_t>(s.particles().id()[i])] =
                s.particles().position()[i].y();
        s.step();
        std::vector<Vec3> predicted(n);
        for (std::size_t id = 0; id < n; ++id) {
            // As the solver rounds it: two half kicks of (Δt/2)/m.
            const double hm = 0.5 * dt * (1.0 / sphereMass());
            predicted[id] = (velocity[id] + hm * force[id]) + hm * force[id];
            const double yAfter =
                s.particles().position()[indexOf(s, static_cast<std::int64_t>(id))].y();
            if (yAfter - yBefore[id] < -0.5 * h) {
                predicted[id].x() -= gamma * h;
                ++crossings;
            } else if (yAfter - yBefore[id] > 0.5 * h) {
                predicted[id].x() += gamma * h;
                ++crossings;
            }
        }
        const AllPairsContacts ref =
            allPairs(s, predicted, c.bridges ? solverBridges(s) : std::set<IdPair>{});
        maxBridgeForces = std::max(maxBridgeForces, ref.bridgeForces);
        maxContacts = std::max(maxContacts, static_cast<int>(ref.pairs.size()));
        const std::set<IdPair> got = solverContacts(s);
        ASSERT_EQ(got, ref.pairs) << "step " << step << ", offset " << s.box().offset() / kD
                                  << " d";
        if (frictionless) {
            for (std::size_t i = 0; i < n; ++i) {
                const auto id = static_cast<std::size_t>(s.particles().id()[i]);
                const double err = (s.particles().force()[i] - ref.force[id]).norm();
                ASSERT_LE(err, 1e-10 * ref.scale[id])
                    << "step " << step << ", id " << id << ", solver "
                    << s.particles().force()[i].transpose() << ", reference "
                    << ref.force[id].transpose();
                if (ref.scale[id] > 0.0)
                    maxForceError = std::max(maxForceError, err / ref.scale[id]);
            }
        }
        if (step == 1) {
            EXPECT_GT(ref.acrossBoundary, 0);
        }
    }
    char forceNote[64] = "not compared (friction)";
    if (frictionless) std::snprintf(forceNote, sizeof forceNote, "%.1e", maxForceError);
    std::printf(
        "[ info     ] %s%s%d cells/side, mu = %.1f: strain %.1f, %zu list builds, %d boundary "
        "crossings, up to %d contacts, max relative force error %s\n",
        c.hertz ? "hertzMindlin, " : "", c.bridges ? "bridges, " : "", cells, c.friction,
        s.strain(), s.neighbours().buildCount(), crossings, maxContacts, forceNote);
    EXPECT_GT(s.strain(), 9.0);
    EXPECT_GT(s.neighbours().buildCount(), 20u);  // so particles were also reordered
    EXPECT_GT(crossings, 100);
    if (c.bridges) {
        std::printf("[ info     ] up to %d bridged pairs with a force\n", maxBridgeForces);
        EXPECT_GT(maxBridgeForces, 50);  // bridges beyond contact were exercised
    }
}

INSTANTIATE_TEST_SUITE_P(
    Phi06, LeesEdwardsPairLoop,
    ::testing::Values(ShearCase{0.15, 0.9, 0.0, 0.1},        // 7 cells per side, forces compared
                      ShearCase{0.15, 0.9, 0.0, 1.6},        // 3 cells per side, forces compared
                      ShearCase{0.15, 0.9, 0.0, 2.0},        // 2: all-pairs fallback
                      ShearCase{0.15, 0.9, 0.1, 0.2},        // friction: pair sets compared
                      ShearCase{0.15, 0.9, 0.0, 0.1, true},  // Hertz: forces compared
                      ShearCase{0.15, 0.9, 0.1, 0.2, true},  // Hertz with friction
                      ShearCase{0.15, 0.9, 0.0, 0.1, false, true},  // bridges: forces compared
                      ShearCase{0.15, 0.9, 0.0, 0.1, true, true}),  // bridges with Hertz
    [](const auto& info) {
        const int cells = static_cast<int>(std::floor(8.0 / (1.0 + info.param.skinInDiameters)));
        return std::string(info.param.hertz ? "Hertz" : "") +
               (info.param.bridges ? "Bridges" : "") +
               (info.param.friction > 0.0 ? "Friction" : "Frictionless") + std::to_string(cells) +
               "Cells";
    });

TEST(DemSolver, SteadyShearProfileHasTheImposedSlope) {
    // φ = 0.5, γ* = 0.1, e_n = 0.9, μ = 0.1 in H = 8 d: shear to γt = 10 to forget the lattice,
    // then average v_x over 8 bins in y until γt = 40 and fit a line by least squares.
    const double gamma = 10.0;
    DemSolver s = shearSolver({0.1, 0.9, 0.1, 0.2}, 0.5, gamma, 7);
    const double h = s.box().length();
    const int bins = 8;
    std::vector<double> sum(bins, 0.0);
    std::vector<long> count(bins, 0);
    while (s.strain() < 10.0) s.step();
    int step = 0;
    while (s.strain() < 40.0) {
        s.step();
        if (++step % 10 != 0) continue;
        const auto& p = s.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            const int b = std::min(bins - 1, static_cast<int>(p.position()[i].y() / h * bins));
            sum[b] += p.velocity()[i].x();
            ++count[b];
        }
    }
    double sy = 0, sv = 0, syy = 0, syv = 0;
    for (int b = 0; b < bins; ++b) {
        ASSERT_GT(count[b], 1000);
        const double y = (b + 0.5) * h / bins, v = sum[b] / count[b];
        sy += y;
        sv += v;
        syy += y * y;
        syv += y * v;
    }
    const double slope = (bins * syv - sy * sv) / (bins * syy - sy * sy);
    const double intercept = (sv - slope * sy) / bins;
    std::printf(
        "[ info     ] steady shear: fitted slope / gamma = %.4f (error %+.2f %%), "
        "v_x(H/2) = %.3f gamma d\n",
        slope / gamma, 100.0 * (slope / gamma - 1.0), (intercept + slope * 0.5 * h) / (gamma * kD));
    EXPECT_NEAR(slope / gamma, 1.0, 0.05);
}

/// An elastic frictionless gas with the linear spring or Hertz's law (elasticEnergy of each).
void elasticGasConservesEnergy(bool hertz) {
    // e_n = 1, μ = 0, no shear, φ = 0.3 (no initial overlaps), Δt = t_c/50, 10⁴ steps.
    // Velocities σ = 0.005 m/s per component: the Enskog collision rate is about 10 σ/d = 50/s;
    // k_n from γ* = 0.005 at γ = 10 1/s gives t_c = 0.8 ms, so a particle spends about 4 % of
    // the time in contact and has about 8 collisions in the run (a gas, not a soft fluid).
    // Velocity Verlet's energy oscillates by (ωΔt)²/4 = 1e-3 of the energy in the springs, so
    // by about 4e-5 here; a secular drift (wrong contact onset, inconsistent pair loop) grows.
    DemSolver s = shearSolver({0.005, 1.0, 0.0, 0.2, hertz}, 0.3, 0.0, 99, 6);
    s.computeForces();
    const double e0 = s.kineticEnergy() + s.elasticEnergy();
    double maxDev = 0.0, maxElasticShare = 0.0;
    const int steps = 10000;
    for (int n = 0; n < steps; ++n) {
        s.step();
        const double el = s.elasticEnergy();
        const double e = s.kineticEnergy() + el;
        maxDev = std::max(maxDev, std::abs(e - e0) / e0);
        maxElasticShare = std::max(maxElasticShare, el / e);
    }
    const double e1 = s.kineticEnergy() + s.elasticEnergy();
    std::printf(
        "[ info     ] elastic gas (%s): %d steps, %zu particles, final drift %.2e, "
        "max deviation %.2e, max elastic share %.3f, %zu list builds\n",
        hertz ? "hertzMindlin" : "linearSpringDashpot", steps, s.particles().size(), (e1 - e0) / e0,
        maxDev, maxElasticShare, s.neighbours().buildCount());
    EXPECT_GT(maxElasticShare, 1e-3);  // contacts did happen
    EXPECT_LT(maxDev, 1e-4);
    EXPECT_LT(std::abs(e1 - e0) / e0, 1e-4);
}

TEST(DemSolver, BridgeForcesConserveMomentum) {
    // A periodic box at rest on average (γ = 0), φ = 0.5, bridges on every pair within half
    // their rupture distance, capillary and viscous forces, friction: every force is a pair's,
    // so Σ m v stays what it was, to round-off, over 2000 steps.
    DemSolver s = shearSolver({0.15, 0.7, 0.3, 0.1}, 0.5, 0.0, 7);
    const int bridges = addBridges(s);
    s.computeForces();
    const Vec3 p0 = s.momentum();
    double scale = 0.0;
    for (std::size_t i = 0; i < s.particles().size(); ++i)
        scale += s.particles().mass()[i] * s.particles().velocity()[i].norm();
    double drift = 0.0;
    for (int n = 0; n < 2000; ++n) {
        s.step();
        drift = std::max(drift, (s.momentum() - p0).norm() / scale);
    }
    std::printf("[ info     ] %d bridges, largest momentum drift %.2e of sum m|v|\n", bridges,
                drift);
    EXPECT_GT(bridges, 100);
    EXPECT_LT(drift, 1e-12);
}

TEST(DemSolver, ElasticFrictionlessGasConservesEnergy) { elasticGasConservesEnergy(false); }

TEST(DemSolver, ElasticFrictionlessHertzGasConservesEnergy) { elasticGasConservesEnergy(true); }

/// The body force pass (gravity) with the contact pass: two spheres collide head-on along x
/// while falling along z. The pair forces cancel, so the total momentum gains (m_0 + m_1) g t
/// and the centre of mass falls by g t²/2 (velocity Verlet is exact for a constant force), both
/// to round-off, only if every half kick (the first step's included) sees the body force.
TEST(DemSolver, BodyForceAcceleratesEveryParticleThroughACollision) {
    const LinearSpringDashpot model({kKn, 0.7, 1.0, 0.3});
    const double meff = 0.5 * sphereMass();
    const double tc = ContactParameters::contactTime(meff, kKn, model.normalDamping(meff));
    const double dt = tc / 50.0;
    const double h = 20.0 * kD;
    const Vec3 g(0.0, 0.0, -9.81);
    const Vec3 centre(0.5 * h, 0.5 * h, 0.5 * h);
    core::Particles p;
    p.add(0, centre - Vec3(2.0 * kR + 10.37 * dt, 0.0, 0.1 * kR), kR, kDensity);
    p.add(1, centre, kR, kDensity);
    p.velocity()[0] = Vec3(1.0, 0.0, 0.2);
    DemSolver s(std::move(p), core::LeesEdwardsBox(h, 0.0), model,
                DemSettings{.timeStep = dt,
                            .skin = 0.1 * kD,
                            .sortInterval = 1,
                            .threads = testThreads(),
                            .minParticlesPerThread = 1});
    s.setBodyAcceleration(g);
    const double m = sphereMass();
    const Vec3 p0 = s.momentum();
    const auto& x = s.particles().position();
    const Vec3 c0 = 0.5 * (x[0] + x[1]);
    const Vec3 u0 = p0 / (2.0 * m);
    std::size_t contacts = 0;
    for (int n = 0; n < 200; ++n) {
        s.step();
        s.requestStatistics();
        contacts += s.statistics().contacts;
    }
    ASSERT_GT(contacts, 0u);  // they collided
    const double t = s.time();
    const Vec3 expected = p0 + 2.0 * m * g * t;
    EXPECT_LT((s.momentum() - expected).norm(), 1e-12 * expected.norm());
    const Vec3 c = 0.5 * (x[0] + x[1]);
    const Vec3 cExpected = c0 + u0 * t + 0.5 * g * t * t;
    EXPECT_LT((c - cExpected).norm(), 1e-12 * h);
}

TEST(DemSolver, RejectsNonPositiveTimeStep) {
    core::Particles p;
    p.add(0, Vec3::Zero(), kR, kDensity);
    const LinearSpringDashpot model({kKn, 0.9, 1.0, 0.1});
    EXPECT_THROW(DemSolver(p, core::LeesEdwardsBox(10 * kD, 0.0), model,
                           DemSettings{.timeStep = 0.0, .skin = 0.1 * kD}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace pendular::solver
