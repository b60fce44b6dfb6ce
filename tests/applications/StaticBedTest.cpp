// End-to-end: staticBed chains reproduce the closed forms of docs/physics.md §8 (Eqs. 45–47).
#include <gtest/gtest.h>

#include <cmath>

#include "RunApplication.hpp"

using pendular::test::CaseCopy;
using pendular::test::runApplication;

namespace {

const double phiMobile = 1.0 - std::sqrt(3.0) / 2.0;  // Eq. 22, equal spheres

nlohmann::json runChain(const std::string& tutorial, const std::string& args) {
    CaseCopy c(tutorial);
    const auto r = runApplication("staticBed", c.path(), args);
    EXPECT_EQ(r.status, 0) << r.output;
    return r.status == 0 ? c.summary() : nlohmann::json::object();
}

}  // namespace

TEST(StaticBed, ChainModelAFluxIsOneMinusInverseLength) {
    for (int np : {5, 20}) {
        const auto s =
            runChain("staticBed/chainModelA", "--set bed.chainLength=" + std::to_string(np));
        ASSERT_TRUE(s.contains("qcondStar"));
        const double expected = 1.0 - 1.0 / np;  // Eq. 45
        EXPECT_NEAR(s["qcondStar"].get<double>(), expected, 0.01 * expected) << "N_p = " << np;
        EXPECT_NEAR(s["Zc"].get<double>(), 2.0 * (np - 1) / np, 1e-12);
        EXPECT_EQ(s["Zb"].get<double>(), 0.0);
        EXPECT_LT(s["liquidBalanceRelError"].get<double>(), 1e-12);
    }
}

TEST(StaticBed, ChainModelCFluxIsEq47) {
    for (int np : {5, 20}) {
        const auto s =
            runChain("staticBed/chainModelC", "--set bed.chainLength=" + std::to_string(np));
        ASSERT_TRUE(s.contains("qcondStar"));
        const double expected = (1.0 - 1.0 / np) * 1.0 * phiMobile / 2.0;  // Eq. 47, c_f = 1
        EXPECT_NEAR(s["qcondStar"].get<double>(), expected, 0.01 * expected) << "N_p = " << np;
        EXPECT_NEAR(s["Zb"].get<double>(), 2.0 * (np - 1) / np, 1e-12);
        EXPECT_LT(s["liquidBalanceRelError"].get<double>(), 1e-12);
    }
}

TEST(StaticBed, ChainModelCWithSharedMobileLiquidKeepsEq47) {
    // sharedAmongBridges: the ends hold one bridge each (n_b = 1), the interior two, so
    // u = φ L/n_b is linear and every bridge carries the per-bridge flux (ModelCSharing in the
    // transfer tests): Eq. 47 still holds, with interior films twice the linear profile.
    const int np = 5;
    const auto s =
        runChain("staticBed/chainModelC",
                 "--set bed.chainLength=5 --set liquid.mobileSharing=sharedAmongBridges");
    ASSERT_TRUE(s.contains("qcondStar"));
    const double expected = (1.0 - 1.0 / np) * phiMobile / 2.0;
    EXPECT_NEAR(s["qcondStar"].get<double>(), expected, 0.01 * expected);
    EXPECT_LT(s["liquidBalanceRelError"].get<double>(), 1e-12);
}

TEST(StaticBed, ChainModelsB1AndB2CarryNoFlux) {
    for (const char* m : {"B1", "B2"}) {
        const auto s = runChain("staticBed/chainModelC",
                                std::string("--set liquid.model=") + m +
                                    " --set liquid.fillingRate=1 --set bed.chainLength=5 "
                                    "--set run.endTransferTimes=50");
        ASSERT_TRUE(s.contains("qcondStar")) << m;
        EXPECT_EQ(s["qcondStar"].get<double>(), 0.0) << m;
    }
}

TEST(StaticBed, HeatChainReachesLinearProfileAndConductanceFlux) {
    // Steady state of a chain of N_p spheres at spacing s = d (1 − 10⁻⁶), ends held at θ = 1, 0:
    // each of the N_p − 1 contacts has conductance G = C K δ (δ = d − s) and carries
    // Q = G T_ref/(N_p − 1). Over V = N_p d³, q_y = −(N_p − 1) Q s / V, and with
    // ∇T = T_ref/((N_p − 1) s): q* = q_y/(−K ∇T) = C δ s² (N_p − 1)/(N_p d³).
    CaseCopy c("staticBed/chainModelA");
    {
        std::ofstream out(c.path() / "constant/transferProperties");
        out << "[heat]\nmodel = conduction\nconductivity = 2.5\nconductanceConstant = 1.5\n";
    }
    const int np = 10;
    const auto r =
        runApplication("staticBed", c.path(), "--set bed.chainLength=" + std::to_string(np));
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = c.summary();
    const double d = 1e-3, sp = d * (1.0 - 1e-6), delta = d - sp;
    const double expected = 1.5 * delta * sp * sp * (np - 1) / (np * d * d * d);
    EXPECT_NEAR(s["qcondStar"].get<double>(), expected, 0.01 * expected);
    // A linear profile: the gradient fitted to the binned θ equals the imposed one.
    EXPECT_NEAR(s["qcondStarFitted"].get<double>(), s["qcondStar"].get<double>(), 0.01 * expected);
    EXPECT_LT(s["heatBalanceRelError"].get<double>(), 1e-12);
}
