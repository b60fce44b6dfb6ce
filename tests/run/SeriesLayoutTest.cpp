// Tests of SeriesLayout: the columns of a series and the values of a row come from one table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run/SeriesLayout.hpp"

namespace pendular::run {
namespace {

using ::testing::ElementsAre;

struct Sample {
    double time = 0.0;
    double flux = 0.0;
    double count = 0.0;
};

SeriesLayout<Sample> layout() {
    SeriesLayout<Sample> l;
    l.add("time", "s", "simulation time", [](const Sample& s) { return s.time; })
        .add("flux", "m/s", "a flux", [](const Sample& s) { return s.flux; })
        .add("twiceCount", "1", "twice the count", [](const Sample& s) { return 2.0 * s.count; });
    return l;
}

std::vector<std::string> names(const SeriesLayout<Sample>& l) {
    std::vector<std::string> n;
    for (const auto& c : l.columns()) n.push_back(c.name);
    return n;
}

TEST(SeriesLayoutTest, GivesTheColumnsInTheOrderAdded) {
    const auto l = layout();
    EXPECT_EQ(l.size(), 3u);
    EXPECT_THAT(names(l), ElementsAre("time", "flux", "twiceCount"));
    const auto c = l.columns();
    EXPECT_EQ(c[1], (SeriesLayout<Sample>::Column{"flux", "m/s", "a flux"}));
    EXPECT_EQ(c[2].units, "1");
    EXPECT_EQ(c[2].description, "twice the count");
}

TEST(SeriesLayoutTest, RowValuesArePairedWithTheirColumns) {
    const auto l = layout();
    const auto row = l.row({.time = 0.5, .flux = -3.0, .count = 7.0});
    ASSERT_EQ(row.size(), l.columns().size());
    EXPECT_THAT(row, ElementsAre(0.5, -3.0, 14.0));
    // A value is a function of the sample: another sample, another row.
    EXPECT_THAT(l.row({.time = 1.0, .flux = 2.0, .count = 0.5}), ElementsAre(1.0, 2.0, 1.0));
}

TEST(SeriesLayoutTest, AColumnAddedLaterExtendsBothColumnsAndRows) {
    auto l = layout();
    l.add("fluxSquared", "m^2/s^2", "the flux squared",
          [](const Sample& s) { return s.flux * s.flux; });
    EXPECT_THAT(names(l), ElementsAre("time", "flux", "twiceCount", "fluxSquared"));
    EXPECT_THAT(l.row({.time = 2.0, .flux = 3.0, .count = 1.0}), ElementsAre(2.0, 3.0, 2.0, 9.0));
}

TEST(SeriesLayoutTest, AnEmptyLayoutHasNoColumnsAndEmptyRows) {
    const SeriesLayout<Sample> l;
    EXPECT_EQ(l.size(), 0u);
    EXPECT_TRUE(l.columns().empty());
    EXPECT_TRUE(l.row({}).empty());
}

}  // namespace
}  // namespace pendular::run
