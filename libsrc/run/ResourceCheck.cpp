// Memory and disk a run will need, checked against the machine before the first file is written.
#include "run/ResourceCheck.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace pendular::run {

double ResourceCheck::availableMemory() {
    std::ifstream in("/proc/meminfo");
    std::string name;
    double kib = 0.0;
    std::string unit;
    while (in >> name >> kib >> unit) {
        if (name == "MemAvailable:") return kib * 1024.0;
    }
    return static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
           static_cast<double>(sysconf(_SC_PAGESIZE));
}

double ResourceCheck::freeDisk(const std::filesystem::path& dir) {
    struct statvfs s {};
    if (statvfs(dir.c_str(), &s) != 0) return INFINITY;  // unknown: do not refuse
    return static_cast<double>(s.f_bavail) * static_cast<double>(s.f_frsize);
}

std::string ResourceCheck::bytesText(double bytes) {
    static constexpr std::array<const char*, 6> units{"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
    std::size_t u = 0;
    while (bytes >= 1024.0 && u + 1 < units.size()) {
        bytes /= 1024.0;
        ++u;
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
    return buf;
}

void ResourceCheck::checkParticles(const io::CaseDictionary& dict, double particles,
                                   const std::string& key) {
    std::ostringstream n;
    n << particles;
    if (particles > maxParticles) {
        dict.reject(key, "gives N = " + n.str() +
                             " particles; the random packing builds at most 1e8 (a bed this "
                             "large needs domain decomposition, which pendular does not have)");
    }
    const double need = baseBytes + bytesPerParticle * particles;
    const double have = availableMemory();
    if (need > have) {
        dict.reject(key, "gives N = " + n.str() + " particles, which need about " +
                             bytesText(need) + " of memory (about " + bytesText(bytesPerParticle) +
                             " per particle); this machine has " + bytesText(have) + " available");
    }
}

void ResourceCheck::checkSteps(const io::CaseDictionary& dict, double steps,
                               const std::string& key) {
    if (steps <= maxSteps) return;
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "makes a run of %.3g steps (allowed: at most %.0e steps, years of computing "
                  "for any bed)",
                  steps, maxSteps);
    dict.reject(key, buf);
}

long long ResourceCheck::intervalSteps(double interval, double step) {
    if (!(interval > 0.0)) return 0;
    const double steps = std::min(interval / step, 2.0 * maxSteps);
    return std::max<long long>(1, std::llround(steps));
}

void ResourceCheck::checkOutput(const io::CaseDictionary& dict,
                                const std::filesystem::path& caseDir, double bytes,
                                const std::string& key, const std::string& what) {
    const double free = freeDisk(caseDir);
    if (bytes > free) {
        dict.reject(key, "makes " + what + " of about " + bytesText(bytes) + ", more than the " +
                             bytesText(free) + " free on the file system of " + caseDir.string());
    }
}

}  // namespace pendular::run
