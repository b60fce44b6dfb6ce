// The listed pairs the pair loop screens: those within an inner skin of interacting.
#include "solver/InnerList.hpp"

#include <cmath>

namespace pendular::solver {

void InnerList::prepare(const neighbour::VerletList& list, const RowBlocks& blocks) {
    if (!on() || (revision_ == list.revision() && threads_ == blocks.threads())) return;
    // The next loop selects (the list or the blocks changed): each block writes from its first
    // pair, so the storage spans the list but only what is selected is ever written.
    slots_.prepare(blocks.pairStarts());
    x0_.resize(blocks.start(blocks.threads()));
}

bool InnerList::needsSelection(double maxDisplacementSquared, const neighbour::VerletList& list,
                               const core::LeesEdwardsBox& box, double time, double range,
                               int threads) const {
    if (revision_ != list.revision() || range_ != range || threads_ != threads) return true;
    const double elapsed = time - time_;
    // The reference positions are floats: each component within 2^-24 H of the position (a
    // coordinate in [0, H)), which moves the displacement by at most √3 2^-24 H (1 + γ Δt)
    // (the affine part uses the reference's y); twice that for the arithmetic.
    const double rounding = 2.0 * std::sqrt(3.0) * std::ldexp(box.length(), -24) *
                            (1.0 + std::abs(box.shearRate()) * elapsed);
    return neighbour::VerletList::skinUsedUp(std::sqrt(maxDisplacementSquared) + rounding, box,
                                             cut_, elapsed, skin_);
}

void InnerList::selected(const neighbour::VerletList& list, double time, double range,
                         double maxRadius, int threads) {
    revision_ = list.revision();
    range_ = range;
    time_ = time;
    cut_ = 2.0 * maxRadius + range + skin_;
    threads_ = threads;
    ++selections_;
}

}  // namespace pendular::solver
