// Memory and disk a run will need, checked against the machine before the first file is written.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "io/CaseDictionary.hpp"

namespace pendular::run {

/// Estimates of what a case will take, compared with what this machine has, so that a case
/// too large for it stops before any step with a message naming the key that made it large
/// (instead of std::bad_alloc or a full disk hours later). The estimates are deliberately
/// rough (within a factor of about two); what matters is to catch orders of magnitude.
class ResourceCheck {
public:
    /// Peak resident memory per particle of a shear run (benchmarkShear measures about
    /// 1 KiB at N = 10⁵ with the packing and the list builds; docs/performance.md), plus a fixed
    /// base for the program and libraries.
    static constexpr double bytesPerParticle = 1100.0;
    static constexpr double baseBytes = 64.0 * 1024 * 1024;
    /// Largest bed the random packing builds (setup::RandomPacking).
    static constexpr double maxParticles = 1e8;
    /// Bytes of one series row per column (CSV text plus the HDF5 double).
    static constexpr double bytesPerSeriesCell = 32.0;
    /// Bytes of one particle in one VTK snapshot (particles and bridges, zlib-compressed).
    static constexpr double bytesPerSnapshotParticle = 200.0;

    /// Largest number of steps of a run: years of computing even for a tiny bed, and far below
    /// where a step count would overflow the 64-bit integers that count steps.
    static constexpr double maxSteps = 1e12;

    /// MemAvailable of /proc/meminfo [bytes] (physical memory if that cannot be read).
    static double availableMemory();
    /// Free space [bytes] for an unprivileged user on the file system of dir.
    static double freeDisk(const std::filesystem::path& dir);

    /// Throws io::InputError naming key (with its value) when n particles exceed what the
    /// packing can build or the memory the machine has available.
    static void checkParticles(const io::CaseDictionary& dict, double particles,
                               const std::string& key);
    /// Throws io::InputError naming key when the outputs it drives (bytes, what) would not fit
    /// on the file system of caseDir.
    static void checkOutput(const io::CaseDictionary& dict, const std::filesystem::path& caseDir,
                            double bytes, const std::string& key, const std::string& what);

    /// Throws io::InputError naming key (with its value) when steps (the run's end over its
    /// step, before any rounding to an integer) is more than maxSteps or not a number.
    static void checkSteps(const io::CaseDictionary& dict, double steps, const std::string& key);

    /// Steps of an output interval (in the unit of step, e.g. strain or s): llround(interval /
    /// step), at least 1, capped at 2 maxSteps (longer than any run, so that the rounding
    /// cannot overflow); 0 (never) for interval <= 0.
    static long long intervalSteps(double interval, double step);

    /// "1.2 GiB"-style text.
    static std::string bytesText(double bytes);
};

}  // namespace pendular::run
