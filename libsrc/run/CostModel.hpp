// Expected speed of a run from benchmark measurements, for --dry-run and sweep scheduling.
#pragma once

#include <string>

namespace pendular::run {

/// Particle-steps per second that pendular reaches for a sheared bed at volume fraction φ with
/// a given transport model, interpolated from utilities/benchmarkShear figures (1 thread,
/// H/d_p = 15, γ* = 10⁻², measured on a 2-vCPU AMD EPYC (Zen 2) guest; docs/performance.md).
/// Dry beds: 1.2·10⁷ at φ = 0.5 and 4.0·10⁶ at 0.64, log-linear in φ between the anchors, held
/// at the φ = 0.3 anchor (2.0·10⁷, measured with shearFlowLiquid) below it. A transport model
/// costs a factor on top of the dry step: B2 1.64/1.40, C 1.92/1.65 (φ = 0.5/0.64, measured);
/// A, B1 and heat conduction are not benchmarked and taken as 1.3. T threads run about
/// 1 + 0.6 (T − 1) times as fast (1.6 on 2 threads). Frozen beds skip the motion and the
/// force loop and are taken as twice as fast. Another machine may differ by a factor of two
/// either way; the sweep scheduler corrects the estimate by the speeds it measures.
class CostModel {
public:
    /// transport: "none", "A", "B1", "B2", "C", "conduction".
    static double particleStepsPerSecond(double volumeFraction, const std::string& transport,
                                         int threads, bool frozen = false);
    /// Where the figures come from, for messages.
    static const char* basis();
};

}  // namespace pendular::run
