// Tests of analysis::CollapseFit: recovery of a known collapse, fixed parameters, skipped points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/CollapseFit.hpp"
#include "support/SyntheticCollapse.hpp"

namespace pendular::analysis {
namespace {

using Fit = CollapseFit;

using Truth = test::CollapseTruth;

/// The synthetic map as fit points.
std::vector<Fit::Point> syntheticMap(const Truth& t, double sigma, std::uint64_t seed,
                                     const std::vector<double>& groups = {1e-3, 1e-2, 1e-1, 1}) {
    std::vector<Fit::Point> points;
    for (const auto& p : test::syntheticCollapseMap(t, sigma, seed, groups)) {
        points.push_back({p.phi, p.gammaStar, p.group, p.flux, p.fluxError});
    }
    return points;
}

/// |fitted − true| within `within` times each reported error, and the errors finite and > 0.
void expectRecovered(const std::string& name, const Fit::Estimate& e, double truth,
                     double within = 3.0) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(e.fixed);
    EXPECT_TRUE(std::isfinite(e.covarianceError) && e.covarianceError > 0.0) << e.covarianceError;
    EXPECT_TRUE(std::isfinite(e.bootstrapError) && e.bootstrapError > 0.0) << e.bootstrapError;
    EXPECT_LE(std::abs(e.value - truth), within * e.covarianceError)
        << e.value << " ± " << e.covarianceError << " (true " << truth << ")";
    EXPECT_LE(std::abs(e.value - truth), within * e.bootstrapError)
        << e.value << " ± " << e.bootstrapError << " (bootstrap; true " << truth << ")";
    // The two estimates describe the same spread.
    EXPECT_LT(e.bootstrapError, 3.0 * e.covarianceError);
    EXPECT_GT(e.bootstrapError, e.covarianceError / 3.0);
}

void print(const std::string& name, const Fit::Estimate& e, double truth) {
    std::cout << "  " << name << ": true " << truth << ", fitted " << e.value << " ± "
              << e.covarianceError << " (covariance) ± " << e.bootstrapError << " (bootstrap, "
              << e.bootstrapSamples << ")\n";
}

TEST(CollapseFit, RecoversEveryFreeParameterOfAKnownCollapse) {
    const Truth t;
    Fit::Settings settings;
    settings.bootstrap = 40;
    const auto points = syntheticMap(t, 0.03, 7);
    const auto r = Fit(points, settings).fit();
    const auto& p = r.parameters;
    print("phic", p[Fit::phic], t.phic);
    print("a", p[Fit::a], t.a);
    print("b", p[Fit::b], t.b);
    print("sInertial", p[Fit::sInertial], t.sInertial);
    print("sQuasiStatic", p[Fit::sQuasiStatic], t.sQuasiStatic);
    expectRecovered("phic", p[Fit::phic], t.phic);
    expectRecovered("a", p[Fit::a], t.a);
    expectRecovered("b", p[Fit::b], t.b);
    expectRecovered("sInertial", p[Fit::sInertial], t.sInertial);
    expectRecovered("sQuasiStatic", p[Fit::sQuasiStatic], t.sQuasiStatic);
    // Not absurdly uncertain either.
    EXPECT_LT(p[Fit::phic].covarianceError, 0.01);
    EXPECT_LT(p[Fit::a].covarianceError, 0.1);
    EXPECT_LT(p[Fit::b].covarianceError, 0.3);
    EXPECT_LT(p[Fit::sInertial].covarianceError, 0.1);
    EXPECT_LT(p[Fit::sQuasiStatic].covarianceError, 0.1);

    ASSERT_EQ(r.groups.size(), 4u);
    ASSERT_EQ(r.kInertial.size(), 4u);
    for (std::size_t g = 0; g < 4; ++g) {
        const double G = r.groups[g];
        print("log10 kInertial(" + std::to_string(G) + ")", r.kInertial[g].log10k,
              std::log10(t.kInertial(G)));
        print("log10 kQuasiStatic(" + std::to_string(G) + ")", r.kQuasiStatic[g].log10k,
              std::log10(t.kQuasiStatic(G)));
        expectRecovered("log10 kInertial", r.kInertial[g].log10k, std::log10(t.kInertial(G)));
        expectRecovered("log10 kQuasiStatic", r.kQuasiStatic[g].log10k,
                        std::log10(t.kQuasiStatic(G)));
        EXPECT_EQ(r.kInertial[g].points, 25u);  // 5 φ_p × 5 γ* per group
        EXPECT_EQ(r.kQuasiStatic[g].points, 20u);
    }
    EXPECT_EQ(r.inertialPoints, 100u);
    EXPECT_EQ(r.quasiStaticPoints, 80u);
    EXPECT_TRUE(r.skipped.empty());
    // Scatter about the master curves is the noise; χ²/dof about 1.
    EXPECT_NEAR(r.scatterOverall, 0.03, 0.006);
    EXPECT_NEAR(r.scatterInertial, 0.03, 0.008);
    EXPECT_NEAR(r.scatterQuasiStatic, 0.03, 0.008);
    EXPECT_EQ(r.dof, 180u - 13u);
    EXPECT_NEAR(r.chi2 / static_cast<double>(r.dof), 1.0, 0.3);
    EXPECT_EQ(r.bootstrapSucceeded, 40u);
    EXPECT_TRUE(r.covarianceAvailable) << r.covarianceNote;

    // k_inert ∝ Γ^-1.1 from the fitted k.
    ASSERT_TRUE(r.kInertialLaw);
    std::cout << "  kInertial exponent: true -1.1, fitted " << r.kInertialLaw->exponent << " ± "
              << r.kInertialLaw->exponentError << " ± " << r.kInertialLawBootstrapError
              << " (bootstrap)\n";
    EXPECT_NEAR(r.kInertialLaw->exponent, -1.1, 3.0 * r.kInertialLaw->exponentError);
    EXPECT_NEAR(r.kInertialLaw->exponent, -1.1, 3.0 * r.kInertialLawBootstrapError);
    EXPECT_LT(r.kInertialLaw->exponentError, 0.05);

    // Collapse coordinates: y/yModel is the residual; the model is k x^s.
    for (const auto& f : r.points) {
        const auto& k = f.inertial ? r.kInertial[f.group] : r.kQuasiStatic[f.group];
        const double s = f.inertial ? p[Fit::sInertial].value : p[Fit::sQuasiStatic].value;
        EXPECT_NEAR(std::log10(f.yModel), k.log10k.value + s * std::log10(f.x), 1e-9);
        EXPECT_NEAR(std::log10(f.y / f.yModel), f.residualDecades, 1e-9);
        EXPECT_EQ(f.inertial, points[f.index].phi < p[Fit::phic].value);
    }
}

TEST(CollapseFit, RecoveryHoldsForOtherNoiseDraws) {
    // The same map with other seeds and noise levels, covariance errors only.
    const Truth t;
    Fit::Settings settings;
    settings.bootstrap = 0;
    for (std::uint64_t seed : {101u, 102u, 103u}) {
        for (double sigma : {0.01, 0.1}) {
            SCOPED_TRACE("seed " + std::to_string(seed) + ", sigma " + std::to_string(sigma));
            const auto r = Fit(syntheticMap(t, sigma, seed), settings).fit();
            const auto& p = r.parameters;
            const std::array<double, Fit::parameterCount> truth = {t.phic, t.a, t.b, t.sInertial,
                                                                   t.sQuasiStatic};
            for (std::size_t k = 0; k < Fit::parameterCount; ++k) {
                EXPECT_LE(std::abs(p[k].value - truth[k]), 3.5 * p[k].covarianceError)
                    << Fit::parameterNames()[k] << " " << p[k].value << " ± "
                    << p[k].covarianceError;
            }
            EXPECT_LT(std::abs(p[Fit::phic].value - t.phic), 0.01);
            EXPECT_TRUE(std::isnan(p[Fit::phic].bootstrapError));
            EXPECT_EQ(r.bootstrapSucceeded, 0u);
        }
    }
}

TEST(CollapseFit, FixedParametersStayExactlyAtTheirValues) {
    const Truth t;
    const auto points = syntheticMap(t, 0.03, 8);
    Fit::Settings settings;
    settings.bootstrap = 10;
    settings.fix("phic", 0.59);
    settings.fix("a", 1.0 / 6.0);
    const auto r = Fit(points, settings).fit();
    const auto& p = r.parameters;
    EXPECT_TRUE(p[Fit::phic].fixed);
    EXPECT_TRUE(p[Fit::a].fixed);
    EXPECT_EQ(p[Fit::phic].value, 0.59);
    EXPECT_EQ(p[Fit::a].value, 1.0 / 6.0);
    EXPECT_EQ(p[Fit::phic].covarianceError, 0.0);
    EXPECT_EQ(p[Fit::a].bootstrapError, 0.0);
    expectRecovered("b", p[Fit::b], t.b);
    expectRecovered("sInertial", p[Fit::sInertial], t.sInertial);
    expectRecovered("sQuasiStatic", p[Fit::sQuasiStatic], t.sQuasiStatic);
    EXPECT_EQ(r.dof, 180u - 11u);
    // Holding b at a wrong value keeps it there; the free ones absorb what they can.
    Fit::Settings wrong;
    wrong.bootstrap = 0;
    wrong.fix("b", 1.7);
    wrong.fix("sQuasiStatic", 0.1);
    const auto w = Fit(points, wrong).fit();
    EXPECT_EQ(w.parameters[Fit::b].value, 1.7);
    EXPECT_EQ(w.parameters[Fit::sQuasiStatic].value, 0.1);
    EXPECT_TRUE(w.parameters[Fit::b].fixed);
    EXPECT_FALSE(w.parameters[Fit::phic].fixed);
    EXPECT_NEAR(w.parameters[Fit::phic].value, t.phic, 0.01);
    EXPECT_GT(w.chi2, r.chi2);
}

TEST(CollapseFit, OneGroupForHeatTables) {
    // Heat at one Pe: a single k per branch.
    const Truth t;
    Fit::Settings settings;
    settings.bootstrap = 10;
    const auto r = Fit(syntheticMap(t, 0.03, 9, {0.01}), settings).fit();
    ASSERT_EQ(r.groups.size(), 1u);
    EXPECT_FALSE(r.kInertialLaw);  // one group: no law to fit
    EXPECT_NEAR(r.parameters[Fit::phic].value, t.phic, 0.01);
    expectRecovered("b", r.parameters[Fit::b], t.b);
    expectRecovered("log10 kInertial", r.kInertial[0].log10k, std::log10(t.kInertial(0.01)));
}

TEST(CollapseFit, PointsThatCannotBeFittedAreSkippedAndNamed) {
    const Truth t;
    auto points = syntheticMap(t, 0.03, 10);
    const auto n = points.size();
    points.push_back({0.5, 1e-3, 0.01, 0.0, 1e-3});           // q* = 0
    points.push_back({0.5, 1e-3, 0.01, -1e-3, 1e-3});         // q* < 0
    points.push_back({0.5, 1e-3, 0.01, 1e-3, std::nan("")});  // no error
    points.push_back({0.5, 0.0, 0.01, 1e-3, 1e-4});           // γ* = 0
    Fit::Settings settings;
    settings.bootstrap = 0;
    const auto r = Fit(points, settings).fit();
    ASSERT_EQ(r.skipped.size(), 4u);
    EXPECT_EQ(r.skipped[0].index, n);
    EXPECT_NE(r.skipped[0].reason.find("flux <= 0"), std::string::npos);
    EXPECT_NE(r.skipped[1].reason.find("flux <= 0"), std::string::npos);
    EXPECT_NE(r.skipped[2].reason.find("error"), std::string::npos);
    EXPECT_NE(r.skipped[3].reason.find("gammaStar <= 0"), std::string::npos);
    EXPECT_EQ(r.points.size(), n);

    // With φ_c fixed on a data φ_p, those points are on neither branch.
    Fit::Settings onData;
    onData.bootstrap = 0;
    onData.fix("phic", 0.61);
    const auto d = Fit(syntheticMap(t, 0.03, 10), onData).fit();
    EXPECT_EQ(d.skipped.size(), 20u);  // 4 groups × 5 γ* at φ_p = 0.61
    EXPECT_NE(d.skipped.front().reason.find("neither branch"), std::string::npos);
    EXPECT_TRUE(std::isfinite(d.chi2));
}

TEST(CollapseFit, AFixedPhicBeyondTheDataLeavesOneBranchUndetermined) {
    const Truth t;
    Fit::Settings settings;
    settings.bootstrap = 3;
    settings.fix("phic", 0.7);  // every φ_p is below: all points inertial
    const auto r = Fit(syntheticMap(t, 0.03, 12), settings).fit();
    EXPECT_EQ(r.quasiStaticPoints, 0u);
    EXPECT_TRUE(std::isnan(r.parameters[Fit::sQuasiStatic].value));
    EXPECT_TRUE(std::isnan(r.parameters[Fit::sQuasiStatic].bootstrapError));
    EXPECT_TRUE(std::isfinite(r.parameters[Fit::sInertial].value));
    EXPECT_TRUE(std::isnan(r.kQuasiStatic[0].log10k.value));
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("no point on the quasi-static branch"), std::string::npos);
    EXPECT_FALSE(r.covarianceAvailable);  // a, b and s_inert are one combination here
    EXPECT_FALSE(r.covarianceNote.empty());
}

TEST(CollapseFit, AGridPointNearADataPhiDoesNotBlowUp) {
    // φ_p values 10⁻³ apart around the true φ_c: the margin keeps every |φ_p − φ_c| >= 10⁻³
    // and the fit stays finite.
    const Truth t;
    std::vector<Fit::Point> points;
    for (double phi : {0.5, 0.5885, 0.5915, 0.62}) {
        for (double gs : {1e-4, 1e-2, 1.0}) {
            const double q = t.flux(phi, gs, 1.0);
            points.push_back({phi, gs, 1.0, q, 0.05 * q});
        }
    }
    Fit::Settings settings;
    settings.bootstrap = 5;
    const auto r = Fit(points, settings).fit();
    EXPECT_TRUE(std::isfinite(r.chi2));
    EXPECT_GT(r.parameters[Fit::phic].value, 0.5885);
    EXPECT_LT(r.parameters[Fit::phic].value, 0.5915);
}

TEST(CollapseFit, BadSettingsAndDataThrow) {
    Fit::Settings s;
    try {
        s.fix("phi_c", 0.6);
        FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("phi_c"), std::string::npos);
        EXPECT_NE(msg.find("phic, a, b, sInertial, sQuasiStatic"), std::string::npos) << msg;
    }
    EXPECT_THROW(s.fix("a", std::nan("")), std::invalid_argument);
    Fit::Settings floor;
    floor.sigmaFloor = 0.0;
    EXPECT_THROW(Fit({}, floor), std::invalid_argument);
    // No usable point; one φ_p only.
    EXPECT_THROW(Fit({{0.5, 1e-3, 1, 0.0, 0.1}}, {}).fit(), std::invalid_argument);
    EXPECT_THROW(Fit({{0.5, 1e-3, 1, 1e-3, 1e-4}, {0.5, 1e-2, 1, 1e-2, 1e-3}}, {}).fit(),
                 std::invalid_argument);
}

}  // namespace
}  // namespace pendular::analysis
