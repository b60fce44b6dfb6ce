// End-to-end tests of collapseFit: a synthetic sweep table in, the known collapse out (JSON,
// plots), fixed parameters, heat tables without Γ, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "RunUtility.hpp"
#include "support/SyntheticCollapse.hpp"

namespace pendular::utilities::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pendular::test::CollapseTruth;
using pendular::test::syntheticCollapseMap;
using pendular::test::syntheticSweepTable;

/// Rows the fit must leave out: a failed run without numbers, one still running, one that hit
/// the maximum strain, and one with q* = 0.
const char* extraRows =
    "failed,,C,0.64,1e-4,1,2.6e-06,,,,\n"
    "running,,C,0.62,1e-4,1,2.6e-06,nan,nan,nan,nan\n"
    "done,maxStrain,C,0.64,1e-4,1,2.6e-06,0.3,0.01,5,0.1\n"
    "done,converged,C,0.3,1e-4,1,2.6e-06,0,0.01,5,0.1\n";

class CollapseFitTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir.write("postProcessing/sweep.csv",
                  syntheticSweepTable(syntheticCollapseMap(truth, 0.03, 21), "Gamma", extraRows));
    }
    RunResult run(const std::string& args) const {
        return runUtility("collapseFit", "--case " + dir.quoted() + " " + args);
    }
    json result() const {
        return json::parse(TempCase::read(dir.path() / "postProcessing" / "collapseFit.json"));
    }
    TempCase dir;
    CollapseTruth truth;
};

void expectWithin(const json& p, double truth, const std::string& name) {
    const double v = p["value"].get<double>();
    const double cov = p["covarianceError"].get<double>();
    const double boot = p["bootstrapError"].get<double>();
    EXPECT_FALSE(p["fixed"].get<bool>()) << name;
    EXPECT_GT(cov, 0.0) << name;
    EXPECT_GT(boot, 0.0) << name;
    EXPECT_LE(std::abs(v - truth), 3.0 * cov) << name << " " << v << " ± " << cov;
    EXPECT_LE(std::abs(v - truth), 3.0 * boot) << name << " " << v << " ± " << boot;
}

TEST_F(CollapseFitTest, RecoversTheCollapseAndThePowerLawsAndSaysWhatItLeftOut) {
    const auto r = run("--bootstrap 20 --no-plots");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto doc = result();
    const auto& p = doc["parameters"];
    expectWithin(p["phic"], truth.phic, "phic");
    expectWithin(p["a"], truth.a, "a");
    expectWithin(p["b"], truth.b, "b");
    expectWithin(p["sInertial"], truth.sInertial, "sInertial");
    expectWithin(p["sQuasiStatic"], truth.sQuasiStatic, "sQuasiStatic");
    EXPECT_LT(p["phic"]["covarianceError"].get<double>(), 0.01);
    ASSERT_EQ(doc["k"]["inertial"].size(), 4u);
    for (const auto& k : doc["k"]["inertial"]) {
        const double g = k["group"].get<double>();
        expectWithin(k["log10k"], std::log10(truth.kInertial(g)), "log10 k_inert");
        EXPECT_EQ(k["points"].get<int>(), 25);
    }
    for (const auto& k : doc["k"]["quasiStatic"]) {
        expectWithin(k["log10k"], std::log10(truth.kQuasiStatic(k["group"].get<double>())),
                     "log10 k_qs");
    }
    EXPECT_NEAR(doc["scatterDecades"]["overall"].get<double>(), 0.03, 0.006);

    // Rows: 180 used; failed, running, maxStrain and q* = 0 left out, each with its reason.
    const auto& rows = doc["rows"];
    EXPECT_EQ(rows["total"].get<int>(), 184);
    EXPECT_EQ(rows["used"].get<int>(), 180);
    EXPECT_EQ(rows["excluded"]["status failed"].get<int>(), 1);
    EXPECT_EQ(rows["excluded"]["status running"].get<int>(), 1);
    EXPECT_EQ(rows["excluded"].size(), 4u) << rows.dump();
    ASSERT_EQ(rows["skipped"].size(), 1u);
    EXPECT_EQ(rows["skipped"][0]["line"].get<int>(), 185);
    EXPECT_NE(r.output.find("maxStrain"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--include-unconverged"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("line 185: flux <= 0"), std::string::npos) << r.output;

    // Fig. 11: k_inert ∝ Γ^-1.1; the quasi-static q* at φ = 0.64, γ* = 10⁻⁴ ∝ Γ^-0.45.
    const auto& k = doc["powerLaws"]["kInertialVsGroup"];
    EXPECT_NEAR(k["exponent"].get<double>(), -1.1, 3.0 * k["exponentError"].get<double>());
    const auto& q = doc["powerLaws"]["quasiStaticFluxVsGroup"];
    EXPECT_EQ(q["phi"].get<double>(), 0.64);
    EXPECT_EQ(q["gammaStar"].get<double>(), 1e-4);
    EXPECT_EQ(q["points"].get<int>(), 4);
    EXPECT_NEAR(q["exponent"].get<double>(), -0.45, 3.0 * q["exponentError"].get<double>());
    EXPECT_LT(q["exponentError"].get<double>(), 0.05);
    EXPECT_EQ(doc["bootstrap"]["succeeded"].get<int>(), 20);
    EXPECT_FALSE(fs::exists(dir.path() / "postProcessing" / "collapseFit.gp"));

    // With the unconverged run included there is one point more.
    ASSERT_EQ(run("--bootstrap 0 --no-plots --include-unconverged").status, 0);
    EXPECT_EQ(result()["rows"]["used"].get<int>(), 181);
}

TEST_F(CollapseFitTest, FixHoldsParametersExactly) {
    const auto r = run("--bootstrap 10 --no-plots --fix phic=0.59,a=0.1667 --fix sQuasiStatic=0.1");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto p = result()["parameters"];
    EXPECT_TRUE(p["phic"]["fixed"].get<bool>());
    EXPECT_EQ(p["phic"]["value"].get<double>(), 0.59);
    EXPECT_EQ(p["a"]["value"].get<double>(), 0.1667);
    EXPECT_EQ(p["sQuasiStatic"]["value"].get<double>(), 0.1);
    EXPECT_EQ(p["a"]["covarianceError"].get<double>(), 0.0);
    expectWithin(p["b"], truth.b, "b");
    expectWithin(p["sInertial"], truth.sInertial, "sInertial");
    EXPECT_NE(r.output.find("fixed"), std::string::npos) << r.output;
}

// --where keeps the rows of one part of a sweep (e.g. one bridge rule); the others are counted.
TEST_F(CollapseFitTest, WhereSelectsRows) {
    const auto r = run("--bootstrap 0 --no-plots --where Gamma=1e-3 --group none");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto doc = result();
    EXPECT_EQ(doc["rows"]["used"].get<int>(), 45);
    EXPECT_GT(doc["rows"]["excluded"]["left out by --where"].get<int>(), 0);
    EXPECT_EQ(doc["k"]["inertial"].size(), 1u);
    EXPECT_NEAR(doc["k"]["inertial"][0]["log10k"]["value"].get<double>(),
                std::log10(truth.kInertial(1e-3)), 0.1);
    const auto bad = run("--no-plots --where nosuch=1");
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_NE(bad.output.find("nosuch"), std::string::npos) << bad.output;
}

TEST_F(CollapseFitTest, PlotsTheMapTheCollapseAndThePowerLaws) {
    if (!gnuplotAvailable()) GTEST_SKIP() << "gnuplot with pngcairo is not installed";
    const auto out = dir.path() / "fit";
    const auto r = run("--bootstrap 5 --output '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "collapseFit.json"));
    for (const char* png :
         {"collapseFit_raw_Gamma=0.001.png", "collapseFit_raw_Gamma=1.png",
          "collapseFit_collapse.png", "collapseFit_kInertial.png", "collapseFit_quasiStatic.png"}) {
        const auto bytes = TempCase::read(out / png);
        ASSERT_GT(bytes.size(), 8u) << png;
        EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
    }
    const auto script = TempCase::read(out / "collapseFit.gp");
    EXPECT_NE(script.find("set logscale x\nset logscale y\n"), std::string::npos);
    EXPECT_NE(script.find("title 'phi=0.3'"), std::string::npos);
    EXPECT_NE(script.find("inertial master line"), std::string::npos);
    EXPECT_NE(script.find("quasi-static master line"), std::string::npos);
    EXPECT_NE(script.find("# curve k_inert"), std::string::npos);
}

TEST(CollapseFitHeat, HeatTablesWithoutGammaUseOneOrAnotherGroup) {
    TempCase dir;
    const CollapseTruth truth;
    dir.write("heat.csv", syntheticSweepTable(syntheticCollapseMap(truth, 0.03, 31, {0.01}), "Pe"));
    const auto table = dir.quoted("heat.csv");
    const auto missing = runUtility("collapseFit", "--table " + table + " --no-plots");
    EXPECT_EQ(missing.status, 2) << missing.output;
    EXPECT_NE(missing.output.find("no column 'Gamma'"), std::string::npos) << missing.output;
    EXPECT_NE(missing.output.find("--group none"), std::string::npos) << missing.output;
    for (const char* group : {"none", "Pe"}) {
        const auto r = runUtility(
            "collapseFit", "--table " + table + " --group " + group + " --bootstrap 5 --no-plots");
        ASSERT_EQ(r.status, 0) << group << ": " << r.output;
        const auto doc = json::parse(TempCase::read(dir.path() / "collapseFit.json"));
        EXPECT_NEAR(doc["parameters"]["phic"]["value"].get<double>(), truth.phic, 0.01);
        EXPECT_EQ(doc["k"]["inertial"].size(), 1u);
        EXPECT_TRUE(doc["powerLaws"]["kInertialVsGroup"].is_null());
    }
}

TEST(CollapseFitInput, BadInputIsStatusTwoAndWritesNothing) {
    TempCase dir;
    const CollapseTruth truth;
    const auto good = syntheticSweepTable(syntheticCollapseMap(truth, 0.03, 41, {1.0}));
    dir.write("good.csv", good);
    dir.write("noError.csv", "status,phi,gammaStar,Gamma,qcondStar\ndone,0.5,1e-3,1,0.1\n");
    dir.write("allFailed.csv",
              "status,steadyState,phi,gammaStar,Gamma,qcondStar,qcondStarError\n"
              "failed,,0.5,1e-3,1,,\nrunning,,0.6,1e-3,1,,\n");
    dir.write("onePhi.csv",
              "status,steadyState,phi,gammaStar,Gamma,qcondStar,qcondStarError\n"
              "done,converged,0.5,1e-3,1,0.1,0.01\ndone,converged,0.5,1e-2,1,0.2,0.01\n");
    const auto out = dir.path() / "out";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--table " + dir.quoted("noError.csv"), "no column 'qcondStarError'"},
        {"--table " + dir.quoted("good.csv") + " --flux qconvStar", "no column 'qconvStar'"},
        {"--table " + dir.quoted("good.csv") + " --fix phi_c=0.59",
         "unknown parameter 'phi_c' (parameters: phic, a, b, sInertial, sQuasiStatic)"},
        {"--table " + dir.quoted("good.csv") + " --fix phic", "name=value"},
        {"--table " + dir.quoted("good.csv") + " --fix b=x", "'x' is not a finite number"},
        {"--table " + dir.quoted("good.csv") + " --bootstrap -1", "out of range"},
        {"--table " + dir.quoted("good.csv") + " --qs-phi 0.7", "no used row has phi = 0.7"},
        {"--table " + dir.quoted("allFailed.csv"), "no usable rows"},
        {"--table " + dir.quoted("onePhi.csv"), "no usable rows"},
        {"--table " + dir.quoted("missing.csv"), "does not exist"},
        {"--table " + dir.quoted("good.csv") + " --plots --no-plots", "not both"},
        {"--tabel x.csv", "tabel"},
    };
    for (const auto& [args, expect] : cases) {
        const auto r = runUtility("collapseFit", args + " --output '" + out.string() + "'");
        EXPECT_EQ(r.status, 2) << args << ": " << r.output;
        EXPECT_NE(r.output.find(expect), std::string::npos) << args << ": " << r.output;
        EXPECT_NE(r.output.find("collapseFit: error:"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(out));
    const auto help = runUtility("collapseFit", "--help");
    EXPECT_EQ(help.status, 0);
    for (const char* s : {"--fix", "--group", "--bootstrap", "--include-unconverged", "--qs-phi",
                          "covariance", "collapseFit.json"}) {
        EXPECT_NE(help.output.find(s), std::string::npos) << s;
    }
}

}  // namespace
}  // namespace pendular::utilities::test
