// Stops a run whose state diverged, before anything of that state is written.
#pragma once

#include <string>

#include "solver/DemSolver.hpp"

namespace pendular::run {

/// The divergence guard of a run loop (docs/physics.md §11). An explicit step that does not
/// resolve a force (a stiff dashpot, a huge capillary force) makes velocities grow by a factor
/// per step until positions are infinite. The guard stops the run with io::Diverged (exit
/// status 3) when
///  - a position or velocity is NaN or infinite: after every step (DemSolver::nonFinite(), what
///    the wrap into the box saw, free) and, on the steps given to check(), every particle;
///  - on those steps, a particle moved farther than the neighbour skin in one step relative to
///    the imposed mean flow, |v − u(y)| Δt > skin: the pair list and the contact resolution of
///    the step no longer hold (the mean shear itself is bounded to a quarter skin per step).
/// Largest overlaps are no sign: soft spheres at γ* = 1 to 10, which the bounds accept, reach
/// 0.9 to 0.99 d_p. The message names the strain (or time) and step, what diverged, the likely
/// keys (given by the run) and the last checkpoint, which is kept: the caller writes nothing
/// after a throw.
class DivergenceGuard {
public:
    /// skin: the Verlet skin [m]; likelyCause: which keys to change, for the message.
    DivergenceGuard(double skin, std::string likelyCause);

    /// After every step: throws io::Diverged if the step met a non-finite position or velocity.
    void afterStep(const solver::DemSolver& dem) const {
        if (dem.nonFinite()) [[unlikely]]
            fail(dem, "a position or velocity became NaN or infinite");
    }
    /// Every particle's position and velocity finite, and |v − u(y)| Δt <= skin; else throws.
    void check(const solver::DemSolver& dem) const;
    /// The strain (or time) of the last checkpoint written, for the message.
    void checkpointWritten(double at) { checkpointAt_ = at; }

private:
    [[noreturn]] void fail(const solver::DemSolver& dem, const std::string& what) const;

    double skin_;
    std::string likelyCause_;
    double checkpointAt_ = -1.0;
};

}  // namespace pendular::run
