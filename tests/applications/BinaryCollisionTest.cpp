// End-to-end: the binaryCollision tutorial runs and reproduces Eqs. 5–7.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include "RunApplication.hpp"

using pendular::test::CaseCopy;
using pendular::test::runApplication;

TEST(BinaryCollision, TutorialHeadOnMatchesClosedForms) {
    CaseCopy c("binaryCollision/headOn");
    const auto r = runApplication("binaryCollision", c.path(), "");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    for (const char* key : {"restitutionMeasured", "restitutionTarget", "contactTimeMeasured",
                            "contactTimeTheory", "kn", "etan", "dt"}) {
        ASSERT_TRUE(s.contains(key)) << key;
        EXPECT_TRUE(std::isfinite(s[key].get<double>())) << key;
    }
    EXPECT_NEAR(s["restitutionMeasured"].get<double>() / s["restitutionTarget"].get<double>(), 1.0,
                0.01);
    EXPECT_NEAR(s["contactTimeMeasured"].get<double>() / s["contactTimeTheory"].get<double>(), 1.0,
                0.01);
    EXPECT_TRUE(std::filesystem::exists(c.path() / "postProcessing" / "series.csv"));
}

TEST(BinaryCollision, PrintsProgressAsTheShearSolversDo) {
    // write.progressInterval = 0: a line after every step; by default (10 s) only the closing
    // line on a run this short.
    CaseCopy c("binaryCollision/headOn");
    const auto every =
        runApplication("binaryCollision", c.path(), "--set write.progressInterval=0");
    ASSERT_EQ(every.status, 0) << every.output;
    const long long steps = c.summary()["steps"].get<long long>();
    std::istringstream lines(every.output);
    long long progressLines = 0;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("time ", 0) == 0) {
            ++progressLines;
            EXPECT_NE(line.find(" %)  "), std::string::npos) << line;
            EXPECT_NE(line.find(" particle-steps/s  "), std::string::npos) << line;
            EXPECT_NE(line.find(" s left"), std::string::npos) << line;
        }
    }
    EXPECT_EQ(progressLines, steps) << every.output;
    EXPECT_NE(every.output.find("done: time "), std::string::npos) << every.output;
    EXPECT_NE(every.output.find(" in " + std::to_string(steps) + " steps"), std::string::npos);
    EXPECT_TRUE(c.summary().contains("wallTime"));
    EXPECT_TRUE(c.summary().contains("particleStepsPerSecond"));

    const auto quiet = runApplication("binaryCollision", c.path(), "");
    ASSERT_EQ(quiet.status, 0) << quiet.output;
    EXPECT_EQ(quiet.output.find("\ntime "), std::string::npos) << quiet.output;
    EXPECT_NE(quiet.output.find("done: time "), std::string::npos) << quiet.output;

    const auto bad = runApplication("binaryCollision", c.path(), "--set write.progressInterval=-1");
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_NE(bad.output.find("--set: write.progressInterval = -1 is out of range"),
              std::string::npos)
        << bad.output;
}

TEST(BinaryCollision, RestitutionSweepWithOverrides) {
    for (const char* e : {"0.5", "1.0"}) {
        CaseCopy c("binaryCollision/headOn");
        const auto r = runApplication("binaryCollision", c.path(),
                                      std::string("--set contact.restitution=") + e +
                                          " --set collision.transverseVelocity=0");
        ASSERT_EQ(r.status, 0) << r.output;
        const auto s = c.summary();
        EXPECT_NEAR(s["restitutionMeasured"].get<double>(), std::stod(e), 0.01 * std::stod(e));
        EXPECT_NEAR(s["contactTimeMeasured"].get<double>() / s["contactTimeTheory"].get<double>(),
                    1.0, 0.01);
    }
}

TEST(BinaryCollision, ModelCBridgeFillsAsEq40AndB2TakesBothShares) {
    // Model C between two equal spheres with equal films: V_b* = 2φ/(2+φ)(1 − exp(−c_f(φ+2)T*))
    // from formation on (Eqs. 40–41), while the films touch; B2 takes V_b,i + V_b,j = φ L_p,0.
    const double phi = 1.0 - std::sqrt(3.0) / 2.0;
    for (const char* ratio : {"0.625", "6.25"}) {
        CaseCopy c("binaryCollision/headOn");
        const auto r = runApplication("binaryCollision", c.path(),
                                      std::string("--set liquid.model=C --set liquid.epsilon=1e-3 "
                                                  "--set liquid.referenceTimeOverContactTime=") +
                                          ratio);
        ASSERT_EQ(r.status, 0) << r.output;
        const auto s = c.summary();
        EXPECT_TRUE(s["bridgeRuptured"].get<bool>());
        EXPECT_LT(s["liquidBalanceRelError"].get<double>(), 1e-12);
        // Read the series: the bridge rows (V_b > 0) and their times.
        std::ifstream in(c.path() / "postProcessing" / "series.csv");
        std::string line;
        std::getline(in, line);
        double tFirst = -1, tLast = -1, vLast = 0, dt = s["dt"].get<double>();
        while (std::getline(in, line)) {
            std::vector<double> v;
            std::stringstream ss(line);
            for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
            if (v[6] > 0.0) {
                if (tFirst < 0) tFirst = v[0];
                tLast = v[0];
                vLast = v[6];
            }
        }
        ASSERT_GT(tFirst, 0.0);
        const double tref = s["referenceTime"].get<double>();
        // The bridge forms at the start of the step that ends at tFirst.
        const double tstar = (tLast - tFirst + dt) / tref;
        const double expected = 2.0 * phi / (2.0 + phi) * (1.0 - std::exp(-(phi + 2.0) * tstar));
        EXPECT_NEAR(vLast, expected, 0.01 * expected) << "t_ref/t_c = " << ratio;
    }
    CaseCopy c("binaryCollision/headOn");
    const auto r = runApplication("binaryCollision", c.path(),
                                  "--set liquid.model=B2 --set liquid.epsilon=1e-3");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    EXPECT_NEAR(s["maxBridgeVolumeStar"].get<double>(), phi, 1e-12);
    EXPECT_TRUE(s["bridgeRuptured"].get<bool>());
    // Equal spheres with equal films: each gets back half, so both films end at L_p,0.
    EXPECT_NEAR(s["finalFilm0Star"].get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(s["finalFilm1Star"].get<double>(), 1.0, 1e-12);
}

namespace {

/// The rows of a binaryCollision series.csv (time, t/t_c, δ, f_n, v_n, v_t, V_b*, L_0*, L_1*).
std::vector<std::vector<double>> seriesRows(const std::filesystem::path& caseDir) {
    std::ifstream in(caseDir / "postProcessing" / "series.csv");
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
        rows.push_back(v);
    }
    return rows;
}

}  // namespace

TEST(BinaryCollision, ModelASummaryGivesTransferCoefficientAndReferenceTime) {
    CaseCopy c("binaryCollision/modelsB2vsC");
    const auto r =
        runApplication("binaryCollision", c.path(),
                       "--set liquid.model=A --set liquid.referenceTimeOverContactTime=2");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    const double tc = s["parameters"]["contactTime"].get<double>();
    EXPECT_NEAR(s["referenceTimeOverContactTime"].get<double>(), 2.0, 1e-12);
    EXPECT_NEAR(s["referenceTime"].get<double>(), 2.0 * tc, 1e-12 * tc);
    EXPECT_NEAR(s["transferCoefficient"].get<double>() * s["referenceTime"].get<double>(), 1.0,
                1e-12);
}

TEST(BinaryCollision, RulesPresetIsTheTwoRulesAndIsRecorded) {
    // liquid.rules = study2014 runs exactly as filmContact + sharedAmongBridges given one by one,
    // is listed among the inputs and in the summary, and an individual rule that contradicts
    // it is refused before anything is written.
    const std::string common =
        " --set liquid.model=C --set liquid.epsilon=0.05 --set collision.gap=0.1";
    CaseCopy preset("binaryCollision/modelsB2vsC"), single("binaryCollision/modelsB2vsC");
    const auto a =
        runApplication("binaryCollision", preset.path(), "--set liquid.rules=study2014" + common);
    ASSERT_EQ(a.status, 0) << a.output;
    const auto b = runApplication(
        "binaryCollision", single.path(),
        "--set liquid.bridgeLifetime=filmContact --set liquid.mobileSharing=sharedAmongBridges" +
            common);
    ASSERT_EQ(b.status, 0) << b.output;
    EXPECT_EQ(seriesRows(preset.path()), seriesRows(single.path()));
    const auto s = preset.summary();
    EXPECT_EQ(s["rules"].get<std::string>(), "study2014");
    EXPECT_EQ(s["bridgeLifetime"].get<std::string>(), "filmContact");
    EXPECT_EQ(s["mobileSharing"].get<std::string>(), "sharedAmongBridges");
    EXPECT_EQ(s["inputs"]["liquid.rules"].get<std::string>(), "study2014");
    EXPECT_FALSE(single.summary().contains("rules"));

    CaseCopy bad("binaryCollision/modelsB2vsC");
    const auto before = bad.snapshot();
    const auto r = runApplication(
        "binaryCollision", bad.path(),
        "--set liquid.rules=study2014 --set liquid.mobileSharing=perBridge" + common);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("liquid.mobileSharing = perBridge"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("liquid.rules = study2014"), std::string::npos) << r.output;
    EXPECT_EQ(bad.snapshot(), before);
}

TEST(BinaryCollision, BridgeLifetimeRules) {
    // Thick films (ε = 0.05: the films' reach h_0 + h_0 = 0.05 d_p spans tens of steps) and a
    // start beyond it. A bridge survives step m exactly while s_c(m) <= h_0(m−1) + h_1(m−1)
    // (filmContact; films at the start of the step, i.e. the row before) or
    // s_c(m) <= max(s_r(V_b(m−1)), h_0 + h_1) (lian, s_r = V_b^{1/3}, Eq. 17 with θ_c = 0).
    const double d = 1e-3, eps = 0.05;
    const double lp0 = 0.5 * std::numbers::pi * eps * d * d * d;  // Eq. 37
    for (const char* model : {"B2", "C"}) {
        for (const char* rule : {"filmContact", "lian"}) {
            const bool film = std::string(rule) == "filmContact";
            CaseCopy c("binaryCollision/modelsB2vsC");
            const auto r = runApplication(
                "binaryCollision", c.path(),
                std::string("--set liquid.model=") + model +
                    " --set liquid.bridgeLifetime=" + rule +
                    " --set liquid.epsilon=0.05 --set collision.gap=0.1 --set run.endTime=8e-4");
            ASSERT_EQ(r.status, 0) << r.output;
            const auto s = c.summary();
            ASSERT_TRUE(s["bridgeRuptured"].get<bool>()) << model << " " << rule;
            EXPECT_EQ(s["bridgeLifetime"].get<std::string>(), rule);
            EXPECT_EQ(s["mobileSharing"].get<std::string>(), "perBridge");
            EXPECT_LT(s["liquidBalanceRelError"].get<double>(), 1e-12);
            const auto rows = seriesRows(c.path());
            auto reach = [&](std::size_t m) {  // h_0 + h_1 = (L_0* + L_1*) ε d_p / 2
                return (rows[m][7] + rows[m][8]) * 0.5 * eps * d;
            };
            auto threshold = [&](std::size_t m) {  // of step m, from the row before
                const double sr = std::cbrt(rows[m - 1][6] * lp0);
                return film ? reach(m - 1) : std::max(sr, reach(m - 1));
            };
            std::size_t first = 0, rupture = 0;
            for (std::size_t m = 1; m < rows.size() && rupture == 0; ++m) {
                if (first == 0 && rows[m][6] > 0.0) first = m;
                if (first != 0 && m > first && rows[m][6] == 0.0) rupture = m;
            }
            ASSERT_GT(first, 1u);
            ASSERT_GT(rupture, first) << model << " " << rule;
            for (std::size_t m = first + 1; m < rupture; ++m)
                EXPECT_LE(-rows[m][2], threshold(m)) << model << " " << rule << ", row " << m;
            EXPECT_GT(-rows[rupture][2], threshold(rupture)) << model << " " << rule;
            // Where it broke: the films' reach, or s_r far beyond it.
            const double sr = std::cbrt(rows[rupture - 1][6] * lp0);
            if (film)
                EXPECT_LT(-rows[rupture - 1][2], reach(rupture - 2) * (1 + 1e-12));
            else
                EXPECT_GT(-rows[rupture - 1][2], 2.0 * reach(rupture - 2));
            EXPECT_GT(sr, 2.0 * reach(rupture - 1));
            std::printf(
                "[ info     ] %s, %s: rupture at s_c = %.4g d_p (films' reach %.4g d_p, "
                "s_r %.4g d_p)\n",
                model, rule, -rows[rupture][2] / d, reach(rupture - 1) / d, sr / d);
        }
    }
}
