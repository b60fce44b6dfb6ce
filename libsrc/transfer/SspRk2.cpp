// SSP-RK2 (Heun) sub-cycling of a stiff pair exchange over one time step (liquid A, C; heat).
#include "transfer/SspRk2.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace pendular::transfer {

std::string SspRk2::pairBoundText(double dt, double perStep) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "dt = %.3g s is %.3g, so the pass would need about %.3g sub-steps per step for "
                  "each partner of a particle (allowed: rate dt <= %.0f, at most %.0f sub-steps "
                  "per partner)",
                  dt, perStep, perStep / stageLimit, maxPairRatePerStep,
                  maxPairRatePerStep / stageLimit);
    return buf;
}

int SspRk2::subSteps(double dt, double maxRate, std::string_view what, std::string_view remedy) {
    const double wanted = std::ceil(dt * maxRate / stageLimit);
    if (!(wanted <= maxSubSteps))
        throw std::runtime_error(std::string(what) + " would need " + std::to_string(wanted) +
                                 " sub-steps per time step; reduce the time step or " +
                                 std::string(remedy));
    return std::max(1, static_cast<int>(wanted));
}

}  // namespace pendular::transfer
