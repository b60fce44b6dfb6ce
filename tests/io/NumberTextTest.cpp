// Tests of io::exactText (round trip, non-finite values) and io::durationText (units).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "io/NumberText.hpp"

namespace pendular::io {
namespace {

TEST(NumberText, ExactTextIsTheShortestTextThatReadsBackExactly) {
    EXPECT_EQ(exactText(0.1), "0.1");
    EXPECT_EQ(exactText(1e-5), "1e-05");
    EXPECT_EQ(exactText(-2.5), "-2.5");
    for (double v : {1.0 / 3.0, 6.02214076e23, std::numeric_limits<double>::denorm_min(),
                     -std::numeric_limits<double>::max()}) {
        EXPECT_EQ(std::strtod(exactText(v).c_str(), nullptr), v) << exactText(v);
    }
    EXPECT_EQ(exactText(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(exactText(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_NE(exactText(std::nan("")).find("nan"), std::string::npos);
}

TEST(NumberText, DurationTextTakesTheLargestFittingUnit) {
    EXPECT_EQ(durationText(42.5), "42.5 s");
    EXPECT_EQ(durationText(570.0), "9.5 min");
    EXPECT_EQ(durationText(10.0 * 3600.0), "10 h");
    EXPECT_EQ(durationText(3.1 * 86400.0), "3.1 days");
}

}  // namespace
}  // namespace pendular::io
