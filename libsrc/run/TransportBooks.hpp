// The running books of a liquid or heat run, saved in checkpoints.
#pragma once

namespace pendular::run {

/// What was there at the start, what the layers put in and took out so far, and the largest
/// relative balance error |total − (initial + injected − removed)| seen so far (m³ or J).
struct TransportBooks {
    double initial = 0.0;
    double injected = 0.0;
    double removed = 0.0;
    double maxBalanceError = 0.0;
};

}  // namespace pendular::run
