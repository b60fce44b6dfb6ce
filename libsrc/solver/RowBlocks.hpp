// The rows of a half Verlet list split into one block per thread, with race-free force buffers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/Vector.hpp"
#include "neighbour/VerletList.hpp"

namespace pendular::solver {

/// How DemSolver's pair loop shares a half list (pairs (i, j), j > i) among T threads without
/// races. The rows are split into T contiguous blocks of about equal pair count (equal numbers
/// of rows would leave the first block with more pairs: the rows at a block's end and at the
/// bottom of the box hold the pairs to the next block and across the periodic boundary).
/// Thread t adds the force on j directly when j lies in its own block (always true for the
/// last block) and into its buffers otherwise; only the particles reached from an earlier
/// block ("foreign": with spatially sorted particles, the cell layers at the block boundaries)
/// need the buffers, and after a barrier reduce() adds them in block order, shared out among
/// the threads. The blocks depend on the rows only, not on contact states, so a solver
/// continued from an exported list state sums its forces in the same order, and a run is
/// bit-identical to itself for a fixed thread count (docs/performance.md, "OpenMP").
class RowBlocks {
public:
    /// Re-derives blocks, foreign particles and buffers when the list's rows (its revision) or
    /// the thread count changed; otherwise does nothing. Returns whether it re-derived.
    bool sync(const neighbour::VerletList& list, int threads);

    /// Threads (blocks) and list revision of the last sync().
    int threads() const { return threads_; }
    std::uint64_t revision() const { return revision_; }
    /// First row of block t; start(threads()) is the number of particles.
    std::size_t start(int t) const { return rowStart_[static_cast<std::size_t>(t)]; }
    /// First pair (list slot) of each block, threads() + 1 entries: the last is the pair count.
    /// Where a per-pair output of each block starts (core::BlockOutput::prepare).
    std::span<const std::size_t> pairStarts() const { return pairStart_; }
    /// Whether particle i is reached by a pair of an earlier block (one byte per particle):
    /// its force is complete only after reduce().
    const std::uint8_t* foreign() const { return foreign_.data(); }
    /// The foreign particles, ascending.
    const std::vector<std::uint32_t>& foreignParticles() const { return foreignList_; }
    /// Block t's buffers for forces and torques on particles i >= start(t + 1), at i − start(t +
    /// 1). Only the foreign particles' entries are zeroed (by sync() and reduce()); write no other.
    Vec3* forceBuffer(int t) { return bufferF_[static_cast<std::size_t>(t)].data(); }
    Vec3* torqueBuffer(int t) { return bufferT_[static_cast<std::size_t>(t)].data(); }

    /// Thread tid's share of the reduction (call after a barrier that follows every block's
    /// pairs): for each of its foreign particles a, adds the buffers of the blocks before a's
    /// in block order to f[a] and t[a], zeroes them, then calls done(a) (e.g. the second half
    /// kick). Each foreign particle belongs to exactly one thread's share.
    template <class Done>
    void reduce(int tid, Vec3* __restrict f, Vec3* __restrict t, Done&& done) {
        const std::size_t nf = foreignList_.size();
        const auto threads = static_cast<std::size_t>(threads_);
        const std::size_t q0 = nf * static_cast<std::size_t>(tid) / threads;
        const std::size_t q1 = nf * static_cast<std::size_t>(tid + 1) / threads;
        for (std::size_t q = q0; q < q1; ++q) {
            const std::size_t a = foreignList_[q];
            for (std::size_t s = 0; s + 1 < threads && rowStart_[s + 1] <= a; ++s) {
                const std::size_t at = a - rowStart_[s + 1];
                Vec3& fs = bufferF_[s][at];
                Vec3& ts = bufferT_[s][at];
                f[a] += fs;
                t[a] += ts;
                fs.setZero();
                ts.setZero();
            }
            done(a);
        }
    }

private:
    std::uint64_t revision_ = ~std::uint64_t{0};  // list revision of the last sync()
    int threads_ = 0;
    // Block t owns rows [rowStart_[t], rowStart_[t+1]).
    std::vector<std::size_t> rowStart_;
    std::vector<std::size_t> pairStart_;  // offsets of the rows rowStart_
    std::vector<std::uint8_t> foreign_;
    std::vector<std::uint32_t> foreignList_;
    std::vector<std::vector<Vec3>> bufferF_, bufferT_;
};

}  // namespace pendular::solver
