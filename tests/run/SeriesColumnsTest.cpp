// Tests of SeriesColumns: both runs' series come from one definition per column, in file order.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "run/RunKeys.hpp"
#include "run/SeriesColumns.hpp"

namespace pendular::run {
namespace {

using ::testing::ElementsAre;

const Transport::Quantity liquid{.name = "liquid", .fluxUnit = "m/s", .gradientUnit = "m^3/m"};
const Transport::Quantity heat{.name = "heat", .fluxUnit = "W/m^2", .gradientUnit = "K/m"};

std::vector<std::string> names(const SeriesColumns::Layout& l) {
    std::vector<std::string> n;
    for (const auto& c : l.columns()) n.push_back(c.name);
    return n;
}

// A sample whose every field holds its column's position in a shear run's file (1, 2, ..., 23), so
// each column shows which field it reads.
RunSample distinctSample() {
    RunSample s;
    s.time = 1;
    s.strain = 2;
    s.transport.qCond = Vec3(3, 4, 5);
    s.transport.qConv = Vec3(6, 7, 8);
    s.transport.qCondStar = 9;
    s.transport.qConvStar = 10;
    s.transport.qCondStarFitted = 11;
    s.transport.qConvStarFitted = 12;
    s.transport.fittedGradient = 13;
    s.transport.Zc = 14;
    s.transport.Zb = 15;
    s.pcStar = 16;
    s.pkStar = 17;
    s.sigmaxyStar = 18;
    s.temperatureStar = 19;
    s.transport.balanceRelError = 20;
    s.maxOverlapStar = 21;
    s.capillaryForceStar = 22;
    s.pullingBridgesPerParticle = 23;
    return s;
}

TEST(SeriesColumnsTest, AShearRunWritesEveryFieldOnceInFileOrder) {
    const auto l = SeriesColumns::shearFlow(liquid, true);
    EXPECT_THAT(
        names(l),
        ElementsAre("time", "strain", "qcondX", "qcondY", "qcondZ", "qconvX", "qconvY", "qconvZ",
                    "qcondStar", "qconvStar", "qcondStarFitted", "qconvStarFitted",
                    "fittedGradient", "Zc", "Zb", "pcStar", "pkStar", "sigmaxyStar",
                    "granularTemperatureStar", "liquidBalanceRelError", "maxOverlapOverDiameter",
                    "capillaryForceStar", "pullingBridgesPerParticle"));
    const auto row = l.row(distinctSample());
    for (std::size_t k = 0; k < row.size(); ++k) EXPECT_EQ(row[k], static_cast<double>(k + 1));
    EXPECT_EQ(SeriesColumns::shearFlow(liquid, false).size(), l.size() - 2);
}

TEST(SeriesColumnsTest, AStaticBedPicksTheSameDefinitions) {
    const auto bed = SeriesColumns::staticBed(heat);
    EXPECT_THAT(names(bed), ElementsAre("time", "qcondX", "qcondY", "qcondZ", "qconvY", "qcondStar",
                                        "qconvStar", "qcondStarFitted", "fittedGradient", "Zc",
                                        "Zb", "heatBalanceRelError"));
    std::map<std::string, SeriesColumns::Layout::Column> shear;
    for (const auto& c : SeriesColumns::shearFlow(heat, false).columns()) shear[c.name] = c;
    for (const auto& c : bed.columns()) {
        ASSERT_TRUE(shear.count(c.name)) << c.name;
        EXPECT_EQ(c, shear[c.name]) << c.name;
    }
    const auto row = bed.row(distinctSample());
    EXPECT_THAT(row, ElementsAre(1, 3, 4, 5, 7, 9, 10, 11, 13, 14, 15, 20));
}

TEST(SeriesColumnsTest, UnitsAndDescriptionsFollowTheQuantity) {
    const auto c =
        SeriesColumns::of(
            {keys::time, keys::qcondY, keys::fittedGradient, keys::balanceRelError, keys::Zc}, heat)
            .columns();
    EXPECT_EQ(c[0].units, "s");
    EXPECT_EQ(c[1].units, "W/m^2");
    EXPECT_EQ(c[1].description, "conductive heat flux, y (Eq. 31)");
    EXPECT_EQ(c[2].units, "K/m");
    EXPECT_EQ(c[3].name, "heatBalanceRelError");
    EXPECT_EQ(c[3].description, "relative error of the heat balance");
    EXPECT_EQ(c[4].units, "1");
    EXPECT_EQ(SeriesColumns::of({keys::qconvX}, liquid).columns()[0].units, "m/s");
    EXPECT_THROW(SeriesColumns::of({"noSuchColumn"}, liquid), std::logic_error);
}

}  // namespace
}  // namespace pendular::run
