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
///  - on those steps, a particle moved farther than the smallest diameter in one step relative
///    to the imposed mean flow, |v − u(y)| Δt > d_min: two such particles can pass through each
///    other within a step, so no contact of the step is resolved any more.
/// Neither large overlaps nor steps longer than the neighbour skin are a sign. Soft spheres at
/// γ* = 1 to 10, which the bounds accept, reach overlaps of 0.9 to 0.99 d_p, and in a dilute bed
/// at γ* = 1 a particle moves 0.2–0.4 d_p in a step. The Verlet list is tested and rebuilt
/// after the drift of every step (solver::DemSolver::step), before that step's forces, so a
/// long step does not lose a pair. The message names the strain (or time) and step, what
/// diverged, the likely keys (given by the run) and the last checkpoint, which is kept: the
/// caller writes nothing after a throw.
class DivergenceGuard {
public:
    /// smallestDiameter: d_min [m] of the particles; likelyCause: which keys to change, for the
    /// message.
    DivergenceGuard(double smallestDiameter, std::string likelyCause);

    /// After every step: throws io::Diverged if the step met a non-finite position or velocity.
    void afterStep(const solver::DemSolver& dem) const {
        if (dem.nonFinite()) [[unlikely]]
            fail(dem, "a position or velocity became NaN or infinite");
    }
    /// Every particle's position and velocity finite, and |v − u(y)| Δt <= d_min; else throws.
    void check(const solver::DemSolver& dem) const;
    /// The strain (or time) of the last checkpoint written, for the message.
    void checkpointWritten(double at) { checkpointAt_ = at; }

private:
    [[noreturn]] void fail(const solver::DemSolver& dem, const std::string& what) const;

    double reach_;  // d_min [m]
    std::string likelyCause_;
    double checkpointAt_ = -1.0;
};

}  // namespace pendular::run
