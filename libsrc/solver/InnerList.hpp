// The listed pairs the pair loop screens: those within an inner skin of interacting.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/BlockOutput.hpp"
#include "core/LeesEdwardsBox.hpp"
#include "core/Vector.hpp"
#include "neighbour/VerletList.hpp"
#include "solver/PairScreening.hpp"
#include "solver/RowBlocks.hpp"

namespace pendular::solver {

/// The inner list of DemSolver's pair loop (DemSettings::innerSkin): the listed pairs with
/// |d| < r_i + r_j + range + innerSkin, selected by each thread from its block of the Verlet
/// list, and selected again whenever the list's rebuild test with innerSkin in place of the
/// skin fails: 2 max|a_i| + γ r_cut (t − t_s) > innerSkin, a_i the displacement since the
/// selection at t_s relative to the affine flow (minimum image), r_cut = 2 r_max + range +
/// innerSkin. No other listed pair can touch or come within range before then, so screening
/// the inner pairs finds the same contacts and near pairs, in the same order, as screening
/// every listed pair (docs/performance.md, "An inner list for the screening").
///
/// Storage: the selected slots in a core::BlockOutput spanning the list (block t writes from
/// its first pair; never initialised, so only what is selected is ever resident), and the
/// positions at the selection as floats (12 bytes per particle: the memory target at 10⁵
/// particles); needsSelection() allows for their rounding. On only for 0 < innerSkin < the
/// list's skin.
class InnerList {
public:
    /// innerSkin [m] >= 0 (0: off), listSkin [m] the Verlet list's skin.
    InnerList(double innerSkin, double listSkin) : skin_(innerSkin), listSkin_(listSkin) {}

    /// Changes the inner skin; the pairs are selected again at the next pair loop.
    void setSkin(double innerSkin) {
        skin_ = innerSkin;
        revision_ = ~std::uint64_t{0};
    }
    double skin() const { return skin_; }
    bool on() const { return skin_ > 0.0 && skin_ < listSkin_; }
    /// Selections so far.
    std::size_t selectionCount() const { return selections_; }

    /// Before a pair loop: room for the inner pairs of each block when the list or the blocks
    /// changed since the last selection (then the loop must select: needsSelection()).
    void prepare(const neighbour::VerletList& list, const RowBlocks& blocks);
    /// Whether the pairs must be selected again: the list, the range or the thread count
    /// changed, or max_i |a_i|² since the selection (maxDisplacementSquared) may have used up
    /// the inner skin (at time `time`).
    bool needsSelection(double maxDisplacementSquared, const neighbour::VerletList& list,
                        const core::LeesEdwardsBox& box, double time, double range,
                        int threads) const;
    /// Thread tid's selection: the inner pairs among pairs [k0, k1) of its block (rows
    /// [i0, i1), positions x), with PairScreening::selectInner and the cut range + innerSkin.
    void select(int tid, const PairScreening::Input& in, std::uint32_t k0, std::uint32_t k1,
                std::size_t i0, std::size_t i1, const Vec3* x, double range) {
        slots_.setCount(tid,
                        PairScreening::selectInner(in, k0, k1, range + skin_, slots_.block(tid)));
        for (std::size_t i = i0; i < i1; ++i) x0_[i] = x[i].cast<float>();
    }
    /// After a pair loop whose threads all selected: what they selected for.
    void selected(const neighbour::VerletList& list, double time, double range, double maxRadius,
                  int threads);
    /// The inner pairs of block tid (list slots, ascending) and their number.
    const std::uint32_t* slots(int tid) { return slots_.block(tid); }
    std::size_t count(int tid) const { return slots_.count(tid); }

    /// Whether the motion pass must compute displacements for the rebuild test (on, and
    /// selected for n particles).
    bool tracks(std::size_t n) const { return on() && x0_.size() == n; }
    /// Time of the last selection [s].
    double time() const { return time_; }
    /// |a_i|² of particle i now at x, `elapsed` after the selection (the list's expression).
    double displacementSquared(std::size_t i, const Vec3& x, const core::LeesEdwardsBox& box,
                               double elapsed) const {
        return neighbour::VerletList::displacementSquared(x, x0_[i].cast<double>(), box, elapsed);
    }
    /// Per-thread maxima of |a_i|² for the motion pass: room for `threads`, then each
    /// thread writes its own, and maxDisplacementSquared() reduces them (exactly).
    void setThreads(int threads) { threadMax_.resize(static_cast<std::size_t>(threads)); }
    double& threadMax(int tid) { return threadMax_[static_cast<std::size_t>(tid)]; }
    double maxDisplacementSquared() const {
        double m = 0.0;
        for (const double a : threadMax_) m = std::max(m, a);
        return m;
    }

private:
    double skin_, listSkin_;
    core::BlockOutput<std::uint32_t> slots_;
    std::vector<Eigen::Vector3f> x0_;
    double time_ = 0.0;                           // of the selection
    double cut_ = 0.0;                            // 2 r_max + range + skin at the selection
    std::uint64_t revision_ = ~std::uint64_t{0};  // list revision, range and threads selected for
    double range_ = -1.0;
    int threads_ = 0;
    std::size_t selections_ = 0;
    std::vector<double> threadMax_;
};

}  // namespace pendular::solver
