// BridgeForce: the two laws of a bridge on one pair, as any host evaluates them.
#include <gtest/gtest.h>

#include "cohesion/BridgeForce.hpp"

namespace pendular::cohesion {
namespace {

const RabinovichCapillary rabinovich({.surfaceTension = 0.07});
const PitoisViscous pitois({.viscosity = 1e-3});
const CapillaryModel capillary{rabinovich};
const ViscousModel viscous{pitois};
constexpr double r = 1e-3, vb = 1e-12;  // V* = 1e-3

// The variants' dispatch gives each law's own force (with its sign convention: n from j to i).
TEST(BridgeForce, VariantsGiveEachLawsForce) {
    for (const double s : {-1e-6, 0.0, 2e-6})
        for (const double vn : {-1e-2, 0.0, 1e-2}) {
            const BridgeLane lane{s, vb, r, 0.8 * r, vn};
            const BridgeForce f = BridgeForce::of(capillary, viscous, lane);
            EXPECT_EQ(f.capillary, rabinovich.force(s, vb, r, 0.8 * r));
            EXPECT_EQ(f.viscous, pitois.force(s, vn, vb, r, 0.8 * r));
            EXPECT_EQ(f.normal(), f.viscous - f.capillary);
            EXPECT_TRUE(f.acts());
        }
}

TEST(BridgeForce, CapillaryAttractsViscousResistsTheApproach) {
    // Static pair: the capillary force alone, pulling i towards j (against n).
    const BridgeForce still = BridgeForce::of(capillary, viscous, {1e-6, vb, r, r, 0.0});
    EXPECT_GT(still.capillary, 0.0);
    EXPECT_EQ(still.viscous, 0.0);
    EXPECT_LT(still.normal(), 0.0);
    // Approaching (v_n < 0) without a capillary law: pushed apart (along n).
    const BridgeForce closing =
        BridgeForce::of(CapillaryModel{NoCapillaryForce{}}, viscous, {1e-6, vb, r, r, -1e-2});
    EXPECT_EQ(closing.capillary, 0.0);
    EXPECT_GT(closing.normal(), 0.0);
    // An empty bridge exerts nothing, nor does one beyond its rupture distance.
    EXPECT_FALSE(BridgeForce::of(capillary, viscous, {0.0, 0.0, r, r, -1e-2}).acts());
    EXPECT_FALSE(BridgeForce::of(capillary, viscous, {1e-3, vb, r, r, -1e-2}).acts());
}

}  // namespace
}  // namespace pendular::cohesion
