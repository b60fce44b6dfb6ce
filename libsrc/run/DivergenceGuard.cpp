// Stops a run whose state diverged, before anything of that state is written.
#include "run/DivergenceGuard.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "io/Diverged.hpp"

namespace pendular::run {

DivergenceGuard::DivergenceGuard(double smallestDiameter, std::string likelyCause)
    : reach_(smallestDiameter), likelyCause_(std::move(likelyCause)) {}

void DivergenceGuard::check(const solver::DemSolver& dem) const {
    const auto& p = dem.particles();
    const auto& box = dem.box();
    const double dt = dem.timeStep();
    double fastest = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& x = p.position()[i];
        const Vec3& v = p.velocity()[i];
        if (!x.allFinite() || !v.allFinite())
            fail(dem, "particle " + std::to_string(p.id()[i]) +
                          " has a NaN or infinite position or velocity");
        const double dvx = v.x() - box.meanVelocity(x.y());
        const double speed2 = dvx * dvx + v.y() * v.y() + v.z() * v.z();
        if (speed2 > fastest) {
            fastest = speed2;
            at = i;
        }
    }
    const double step = std::sqrt(fastest) * dt;
    if (step > reach_) {
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "particle %lld moved %.3g m in one step relative to the mean flow, more than "
                      "the smallest diameter (%.3g m): its velocity %.3g m/s is beyond anything "
                      "the flow gives",
                      static_cast<long long>(p.id()[at]), step, reach_, std::sqrt(fastest));
        fail(dem, buf);
    }
}

void DivergenceGuard::fail(const solver::DemSolver& dem, const std::string& what) const {
    char where[160];
    if (dem.box().shearRate() > 0.0)
        std::snprintf(where, sizeof where, "at strain %.6g (step %lld)", dem.strain(),
                      static_cast<long long>(dem.stepCount()));
    else
        std::snprintf(where, sizeof where, "at time %.6g s (step %lld)", dem.time(),
                      static_cast<long long>(dem.stepCount()));
    std::string kept = "no checkpoint had been written";
    if (checkpointAt_ >= 0.0) {
        char buf[120];
        std::snprintf(buf, sizeof buf, "the last checkpoint (%s %.6g) is kept",
                      dem.box().shearRate() > 0.0 ? "strain" : "time", checkpointAt_);
        kept = buf;
    }
    throw io::Diverged(
        "the run diverged " + std::string(where) + ": " + what +
        ". The forces are not resolved by the time step; likely cause: " + likelyCause_ +
        " (docs/physics.md §11). Nothing of this state was written (" + kept + "; no summary)");
}

}  // namespace pendular::run
