// Model B2: the bridge takes V_b,i + V_b,j at film contact and returns it at rupture (Eqs. 14–18).
#include <gtest/gtest.h>

#include <cmath>

#include "support/TransferTestSupport.hpp"
#include "transfer/liquid/LiquidInventory.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"
#include "transfer/liquid/ModelB2.hpp"

namespace pendular::transfer {
namespace {

using namespace test;

struct Cycle {
    int formationStep = -1;
    int ruptureStep = -1;
    double bridgeAtFormation = 0.0;
    double ratio = 0.0;
    double filmIBefore = 0.0, filmJBefore = 0.0;  // at the start of the formation step
    double rateIFormation = 0.0, rateJFormation = 0.0;
    double rateIRupture = 0.0, rateJRupture = 0.0;
};

// Approach from a separation beyond the film reach into contact, then separate until rupture.
Cycle approachAndSeparate(const ModelB2& model, PairSystem& s, double dt) {
    Cycle c;
    LiquidTransfer transfer;
    const double ri = s.particles.radius()[0], rj = s.particles.radius()[1];
    const double reach0 = LiquidBridge::filmThickness(s.particles.liquid()[0], ri) +
                          LiquidBridge::filmThickness(s.particles.liquid()[1], rj);
    double sep = 2.0 * reach0;
    const double ds = reach0 / 10.0;
    int step = 0;
    // Approach to an overlap of 5 % of the reach.
    for (; sep > -0.05 * reach0; sep -= ds, ++step) {
        s.setSeparation(sep);
        s.updateList(model.interactionRange(s.particles));
        const auto before = s.particles.liquid();
        transfer.apply(model, s.particles, s.box, s.list, dt);
        if (c.formationStep < 0 && s.pair().hasBridge) {
            c.formationStep = step;
            c.bridgeAtFormation = s.pair().bridgeVolume;
            c.ratio = s.pair().bridgeRatio;
            c.filmIBefore = before[0];
            c.filmJBefore = before[1];
            c.rateIFormation = s.pair().rateI;
            c.rateJFormation = s.pair().rateJ;
        }
    }
    // Separate in steps of 1/50 of the rupture distance.
    const double dsOut = model.ruptureDistance(s.pair().bridgeVolume) / 50.0;
    for (int k = 0; k < 1000 && s.pair().hasBridge; ++k, ++step) {
        sep += dsOut;
        s.setSeparation(sep);
        s.updateList(model.interactionRange(s.particles));
        transfer.apply(model, s.particles, s.box, s.list, dt);
        if (!s.pair().hasBridge) {
            c.ruptureStep = step;
            c.rateIRupture = s.pair().rateI;
            c.rateJRupture = s.pair().rateJ;
        }
    }
    return c;
}

TEST(ModelB2, BridgeTakesContributionsAtFilmContactAndReturnsThemAtRupture) {
    const ModelB2 model({lp0, 0.0});
    PairSystem s(0.5 * dp, 0.5 * dp, 1.0 * dp);
    const double li = lp0, lj = 0.25 * lp0;  // unequal films on equal spheres
    s.particles.liquid() = {li, lj};
    const double dt = 1e-5;
    const Cycle c = approachAndSeparate(model, s, dt);
    ASSERT_GE(c.formationStep, 0);
    ASSERT_GE(c.ruptureStep, 0);
    // Formation takes exactly V_b,i + V_b,j, V_b,i = L_i φ / 2 (Eq. 13).
    const double vbi = 0.5 * li * phiEqual, vbj = 0.5 * lj * phiEqual;
    EXPECT_DOUBLE_EQ(c.filmIBefore, li);
    EXPECT_NEAR(c.bridgeAtFormation, vbi + vbj, 1e-15 * lp0);
    EXPECT_NEAR(c.rateIFormation, -vbi / dt, 1e-12 * vbi / dt);
    EXPECT_NEAR(c.rateJFormation, -vbj / dt, 1e-12 * vbj / dt);
    // n = 0.5 for equal spheres, whatever the films (Eqs. 12, 16).
    EXPECT_DOUBLE_EQ(c.ratio, 0.5);
    // After rupture: L_i − V_b,i + n V_b, L_j − V_b,j + (1 − n) V_b (Eq. 16).
    const double vb = vbi + vbj;
    EXPECT_NEAR(s.particles.liquid()[0], li - vbi + 0.5 * vb, 1e-15 * lp0);
    EXPECT_NEAR(s.particles.liquid()[1], lj - vbj + 0.5 * vb, 1e-15 * lp0);
    EXPECT_NEAR(c.rateIRupture, 0.5 * vb / dt, 1e-12 * vb / dt);
    EXPECT_NEAR(c.rateJRupture, 0.5 * vb / dt, 1e-12 * vb / dt);
    EXPECT_NEAR(LiquidInventory::of(s.particles, s.list).total(), li + lj, 1e-15 * lp0);
}

// Formation at the first step with s_c <= h_i + h_j, not before.
TEST(ModelB2, FormsAtFirstFilmContact) {
    const ModelB2 model({lp0, 0.0});
    PairSystem s(0.5 * dp, 0.5 * dp, 1.0 * dp);
    s.particles.liquid() = {lp0, lp0};
    LiquidTransfer transfer;
    const double reach = 2.0 * h0;
    for (int k = 0; k <= 30; ++k) {
        const double sep = 2.0 * reach - k * reach / 10.0 + 1e-3 * reach;
        s.setSeparation(sep);
        s.updateList(model.interactionRange(s.particles));
        transfer.apply(model, s.particles, s.box, s.list, 1e-5);
        if (sep > reach) {
            EXPECT_FALSE(s.pair().hasBridge) << "s_c/(h_i+h_j) = " << sep / reach;
        } else {
            EXPECT_TRUE(s.pair().hasBridge) << "s_c/(h_i+h_j) = " << sep / reach;
            EXPECT_NEAR(s.pair().bridgeVolume, phiEqual * lp0, 1e-15 * lp0);  // unchanged
        }
    }
}

// Unequal radii: n_i = V_b,i/(V_b,i + V_b,j) for films of equal thickness (LiquidBridge).
TEST(ModelB2, UnequalRadiiRedistributeWithContributionRatio) {
    const ModelB2 model({lp0, 0.0});
    const double ri = 0.5 * dp, rj = 0.3 * dp;
    PairSystem s(ri, rj, 1.0 * dp);
    const double li = 4.0 * std::numbers::pi * ri * ri * h0;  // equal film thickness h_0
    const double lj = 4.0 * std::numbers::pi * rj * rj * h0;
    s.particles.liquid() = {li, lj};
    const Cycle c = approachAndSeparate(model, s, 1e-5);
    ASSERT_GE(c.ruptureStep, 0);
    const double vbi = 0.5 * li * LiquidBridge::mobileFraction(ri, rj);
    const double vbj = 0.5 * lj * LiquidBridge::mobileFraction(rj, ri);
    EXPECT_NEAR(c.bridgeAtFormation, vbi + vbj, 1e-15 * lp0);
    EXPECT_NEAR(c.ratio, vbi / (vbi + vbj), 1e-14);
    EXPECT_NE(c.ratio, 0.5);
    EXPECT_NEAR(c.rateIRupture * 1e-5, c.ratio * (vbi + vbj), 1e-15 * lp0);
    // Equal thickness is a fixed point: each particle gets back what it gave.
    EXPECT_NEAR(s.particles.liquid()[0], li, 1e-14 * li);
    EXPECT_NEAR(s.particles.liquid()[1], lj, 1e-14 * lj);
    // Swapping the roles of i and j gives the complementary ratio.
    EXPECT_NEAR(LiquidBridge::redistributionRatio(rj, ri), 1.0 - c.ratio, 1e-15);
}

// Several bridges forming at once on a small particle would take more than its film: its
// takings are scaled so its film ends at zero, never below, and liquid is conserved. (Caps of
// neighbours that do not overlap each other cannot over-draw a film: V_b,i is L_i times the
// cap fraction of the cone tangent to j. Here the six big neighbours overlap each other.)
TEST(ModelB2, SimultaneousFormationsNeverOverdrawAFilm) {
    const ModelB2 model({lp0, 0.0});
    const double rs = 0.1 * dp, rb = 0.5 * dp;
    core::Particles p;
    const Vec3 c = Vec3::Constant(5 * dp);
    p.add(0, c, rs, rho);
    const Vec3 dirs[6] = {Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                          -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
    for (int k = 0; k < 6; ++k) p.add(k + 1, c + (rs + rb - 1e-6 * dp) * dirs[k], rb, rho);
    p.liquid().assign(7, lp0);
    const double demand = 6 * 0.5 * lp0 * LiquidBridge::mobileFraction(rs, rb);
    ASSERT_GT(demand, lp0);
    core::LeesEdwardsBox box(10 * dp, 0.0);
    neighbour::VerletList list(0.1 * dp);
    list.build(p, box, 0.0, model.interactionRange(p));
    LiquidTransfer transfer;
    transfer.apply(model, p, box, list, 1e-5);
    // 6 bridges to the small particle, 12 between overlapping big neighbours.
    EXPECT_EQ(transfer.statistics().formations, 18u);
    EXPECT_EQ(transfer.statistics().limitedParticles, 1u);
    const auto inv = LiquidInventory::of(p, list);
    EXPECT_EQ(inv.bridges, 18u);
    EXPECT_GE(inv.minFilm, 0.0);
    EXPECT_LE(p.liquid()[0], 1e-15 * lp0);
    EXPECT_NEAR(inv.total(), 7 * lp0, 1e-14 * 7 * lp0);
    // Each bridge of the small particle holds its share lp0/6 plus the big one's contribution.
    const double big = 0.5 * lp0 * LiquidBridge::mobileFraction(rb, rs);
    const auto off = list.offsets();
    ASSERT_EQ(off[1] - off[0], 6u);
    for (std::uint32_t k = off[0]; k < off[1]; ++k)
        EXPECT_NEAR(list.history()[k].bridgeVolume, lp0 / 6.0 + big, 1e-14 * lp0);
}

// sharedAmongBridges: a particle gives each forming bridge L_i φ/(2 n_b,i), n_b,i its bridges
// after the step's events (kept and forming). A centre with one neighbour in contact, then two
// more arriving together: they take L_c' φ/6 each from the centre's film L_c' at that step,
// while a neighbour with a single bridge gives L φ/2 as without sharing.
TEST(ModelB2, SharedFormationsDivideTheMobileLiquidByTheBridgeCount) {
    const BridgeRules shared{BridgeRules::Lifetime::lian, BridgeRules::Sharing::sharedAmongBridges};
    for (const bool isShared : {true, false}) {
        const ModelB2 model({lp0, 0.0, isShared ? shared : BridgeRules{}});
        core::Particles p;
        const Vec3 c = Vec3::Constant(5 * dp);
        const double touch = (1.0 - 1e-6) * dp, far = 1.5 * dp;
        p.add(0, c, 0.5 * dp, rho);
        p.add(1, c + touch * Vec3::UnitX(), 0.5 * dp, rho);
        p.add(2, c + far * Vec3::UnitY(), 0.5 * dp, rho);
        p.add(3, c - far * Vec3::UnitY(), 0.5 * dp, rho);
        p.liquid() = {lp0, 0.5 * lp0, 0.25 * lp0, 0.75 * lp0};
        core::LeesEdwardsBox box(10 * dp, 0.0);
        neighbour::VerletList list(0.8 * dp);
        list.build(p, box, 0.0, model.interactionRange(p));
        LiquidTransfer transfer;
        transfer.apply(model, p, box, list, 1e-5);
        ASSERT_EQ(transfer.statistics().formations, 1u);
        // One bridge each: n_b = 1 either way.
        const double phi = phiEqual;
        const double lc = lp0 * (1.0 - 0.5 * phi);
        EXPECT_NEAR(p.liquid()[0], lc, 1e-15 * lp0);
        EXPECT_NEAR(p.liquid()[1], 0.5 * lp0 * (1.0 - 0.5 * phi), 1e-15 * lp0);
        p.position()[2] = c + touch * Vec3::UnitY();
        p.position()[3] = c - touch * Vec3::UnitY();
        transfer.apply(model, p, box, list, 1e-5);
        ASSERT_EQ(transfer.statistics().formations, 2u);
        const double centreGives = isShared ? lc * phi / 6.0 : lc * phi / 2.0;
        EXPECT_NEAR(p.liquid()[0], lc - 2.0 * centreGives, 1e-15 * lp0);
        EXPECT_NEAR(p.liquid()[2], 0.25 * lp0 * (1.0 - 0.5 * phi), 1e-15 * lp0);
        EXPECT_NEAR(p.liquid()[3], 0.75 * lp0 * (1.0 - 0.5 * phi), 1e-15 * lp0);
        const auto inv = LiquidInventory::of(p, list);
        EXPECT_EQ(inv.bridges, 3u);
        EXPECT_NEAR(inv.total(), 2.5 * lp0, 1e-15 * lp0);
        for (std::uint32_t k = 0; k < list.pairCount(); ++k) {
            const auto& h = list.history()[k];
            if (!h.hasBridge || list.neighbours()[k] != 2) continue;
            EXPECT_NEAR(h.bridgeVolume, centreGives + 0.125 * lp0 * phi, 1e-15 * lp0);
        }
    }
}

}  // namespace
}  // namespace pendular::transfer
