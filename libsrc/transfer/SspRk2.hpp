// SSP-RK2 (Heun) sub-cycling of a stiff pair exchange over one time step (liquid A, C; heat).
#pragma once

#include <string>
#include <string_view>

namespace pendular::transfer {

/// Integrates a linear exchange between the two particles of every active pair (liquid models
/// A and C, LiquidTransfer; heat conduction, HeatTransfer) over one time step Δt with the contact
/// graph frozen. The exchange is stiff (h_c Δt up to ≈ 32, docs/physics.md §4 "Stiffness"), so the
/// step is cut into n_sub = max(1, ceil(Δt λ_max / stageLimit)) sub-steps of τ = Δt/n_sub, with
/// λ_max [1/s] the pass's bound on the largest diagonal rate. Each sub-step is SSP-RK2 (Heun:
/// the mean of two forward-Euler stages); a forward-Euler stage keeps every content non-negative
/// (and within the range of its inputs) at τ λ_max <= 1, and the mean of two such stages does
/// too. The pass supplies the stages, since what a stage reads and writes (films and bridges;
/// temperatures and masses) is its own; this class owns the sub-step count and the loop.
class SspRk2 {
public:
    /// Largest τ λ_max of a sub-step (half the forward-Euler positivity bound).
    static constexpr double stageLimit = 0.5;
    /// Sub-steps beyond this mean a mis-set case (Δt far too large for the transfer rate).
    static constexpr int maxSubSteps = 100000;
    /// Largest Δt times the rate of one exchanging pair that a case may ask for, checked before
    /// the run (run::LiquidTransport::checkTransferStep, run::HeatTransport): a particle with up
    /// to 50 partners at that rate still needs at most maxSubSteps. The study's range reaches 32.
    static constexpr double maxPairRatePerStep = maxSubSteps * stageLimit / 50.0;

    /// The end of a message refusing a case whose fastest pair rate times Δt is perStep (more
    /// than maxPairRatePerStep): "dt = <dt> s is <perStep>, so the pass would need about <n>
    /// sub-steps per step for each partner of a particle (allowed: ...)".
    static std::string pairBoundText(double dt, double perStep);

    /// n_sub for a step dt [s] and the rate bound maxRate [1/s]. Beyond maxSubSteps (or for a
    /// rate that is not a number) throws std::runtime_error "<what> would need <n> sub-steps per
    /// time step; reduce the time step or <remedy>".
    static int subSteps(double dt, double maxRate, std::string_view what, std::string_view remedy);

    /// Runs subSteps sub-steps of τ = dt/subSteps: first(τ) is the forward-Euler stage from the
    /// current state, second(τ, last) the second stage and the Heun average, with last true in
    /// the final sub-step (where a pass records what each pair moved over the step).
    template <class First, class Second>
    static void integrate(double dt, int subSteps, First&& first, Second&& second) {
        const double tau = dt / subSteps;
        for (int s = 0; s < subSteps; ++s) {
            first(tau);
            second(tau, s + 1 == subSteps);
        }
    }
};

}  // namespace pendular::transfer
