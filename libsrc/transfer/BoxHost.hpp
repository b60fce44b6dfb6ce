// pendular's own host of the transfer passes: one process, the Lees–Edwards box, no ghosts.
#pragma once

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "neighbour/PairHistory.hpp"
#include "neighbour/VerletList.hpp"
#include "transfer/TransferHost.hpp"

namespace pendular::transfer {

/// The transfer host of pendular's solvers (TransferHostType): distances by the box's minimum
/// image, no ghost entries to refresh, one rank. Everything inlines, so the generic passes
/// compile to what they were written as for the box.
class BoxHost {
public:
    explicit BoxHost(const core::LeesEdwardsBox& box) : box_(&box) {}

    double squaredDistance(const Vec3& a, const Vec3& b) const {
        return box_->squaredDistance(a, b);
    }
    void refreshGhosts(double*) const {}
    double globalMax(double v) const { return v; }

    /// The particles' entries with scalar the films (liquid) or the temperatures (heat).
    static TransferParticles liquidView(core::Particles& p) {
        return {p.position(), p.radius(), p.liquid(), {}};
    }
    static TransferParticles heatView(core::Particles& p) {
        return {p.position(), p.radius(), p.temperature(), p.mass()};
    }
    /// The list's pairs (rows and neighbours) with their PairHistory, identified by the list
    /// and its revision.
    static TransferPairs<neighbour::PairHistory> pairs(neighbour::VerletList& list) {
        return {slots(list), list.history(), &list, list.revision()};
    }
    static PairSlots slots(const neighbour::VerletList& list) {
        return {list.pairRows(), list.neighbours(), list.threads()};
    }

private:
    const core::LeesEdwardsBox* box_;
};

static_assert(TransferHostType<BoxHost>);
static_assert(LiquidPairStateType<neighbour::PairHistory>);
static_assert(LiquidPairStateType<LiquidPairState>);

}  // namespace pendular::transfer
