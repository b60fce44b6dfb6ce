// Test helper: a checkpoint holding every stored type with awkward values, and bitwise checks.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/CheckpointWriter.hpp"

namespace pendular::io::test {

/// Values chosen to catch any conversion: signed zero, subnormals, NaN with a payload,
/// infinities, extremes of every integer type.
struct CheckpointSample {
    std::vector<double> doubles{0.0,
                                -0.0,
                                1.0 / 3.0,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::infinity(),
                                std::bit_cast<double>(std::uint64_t{0x7ff800000000beefULL})};
    std::vector<std::int64_t> int64s{0, -1, std::numeric_limits<std::int64_t>::min(),
                                     std::numeric_limits<std::int64_t>::max(), 1234567890123};
    std::vector<std::uint32_t> uint32s{0u, 1u, 0x80000000u, 0xffffffffu};
    std::vector<std::uint8_t> uint8s{0, 1, 127, 128, 255};
    std::vector<Eigen::Vector3d> vectors{
        {1.0, -2.0, 3.5}, {-0.0, std::numeric_limits<double>::epsilon(), 1e300}, {0.1, 0.2, 0.3}};
    double offset = std::nextafter(0.125, 1.0);
    std::int64_t step = std::numeric_limits<std::int64_t>::min() + 7;
    std::string model = "B2 — Lees–Edwards µ";  // UTF-8

    /// Writes everything under nested names and commits.
    void write(const std::filesystem::path& path) const {
        CheckpointWriter writer(path);
        writer.putDoubles("particles/film", doubles);
        writer.putInt64s("particles/id", int64s);
        writer.putUInt32s("history/pairs/first", uint32s);
        writer.putUInt8s("history/pairs/hasBridge", uint8s);
        writer.putVectors("particles/position", vectors);
        writer.putDoubles("empty/doubles", std::vector<double>{});
        writer.putInt64s("empty/int64s", std::vector<std::int64_t>{});
        writer.putUInt32s("empty/uint32s", std::vector<std::uint32_t>{});
        writer.putUInt8s("empty/uint8s", std::vector<std::uint8_t>{});
        writer.putVectors("empty/vectors", {});
        writer.putDoubleAttribute("box/leesEdwardsOffset", offset);
        writer.putInt64Attribute("step", step);
        writer.putStringAttribute("transfer/model", model);
        writer.putStringAttribute("transfer/empty", "");
        writer.putStringAttribute("particles/position/units", "m");
        writer.commit();
    }
};

inline ::testing::AssertionResult sameBits(const std::vector<double>& a,
                                           const std::vector<double>& b) {
    if (a.size() != b.size()) {
        return ::testing::AssertionFailure() << "lengths " << a.size() << " and " << b.size();
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) {
            return ::testing::AssertionFailure()
                   << "element " << i << ": " << a[i] << " vs " << b[i];
        }
    }
    return ::testing::AssertionSuccess();
}

}  // namespace pendular::io::test
