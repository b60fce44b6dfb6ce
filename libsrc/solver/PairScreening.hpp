// The pair loop's kernels before the contact law: screening, inner-pair selection, gathering.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/LeesEdwardsBox.hpp"
#include "core/Vector.hpp"
#include "neighbour/PairHistory.hpp"
#include "solver/ContactBatch.hpp"

namespace pendular::solver {

/// The kernels of DemSolver's pair loop that decide which listed pairs touch and gather what
/// the contact law needs: screen() finds the touching pairs of up to ContactBatch::capacity
/// listed pairs (and, on request, those within the interaction range), selectInner() the
/// listed pairs within an inner cut-off, gather() the touching pairs' velocities, radii, masses
/// and springs. All use the box's branch-free minimum image
/// (core::LeesEdwardsBox::batchMinimumImage), inlined.
/// The three are kept out of line (each call does a batch): inlined into one loop with the
/// scatter, the compiler spilled most of the ~40 live pointers (docs/performance.md, "Pair loop
/// in batches"). Stateless: Input holds pointers to the solver's arrays.
class PairScreening {
public:
    /// What the kernels read and write besides the batch.
    struct Input {
        const double* x;            ///< positions, 3 per particle
        const double* r;            ///< radii
        const std::uint32_t* nb;    ///< j of each listed pair
        const std::uint32_t* rows;  ///< i of each listed pair
        std::uint8_t* touched;      ///< copy of PairHistory::touched, one byte per pair
        neighbour::PairHistory* hist;
        core::LeesEdwardsBox box;  ///< the domain (copied: its fields stay in registers)
        std::uint32_t* near;       ///< with Near: slots of the pairs within range of contact
        double* nearDistance2;     ///< with Near: their |d|²
        double range;              ///< the interaction range [m]
        /// One byte per pair: 1 for a held pair (DemSolver::heldPairs()), which is near and
        /// inner whatever its distance.
        const std::uint8_t* held;
        /// With Prefetch: what the gather and scatter of a pair read and write.
        const Vec3 *vp, *wp, *f, *t;
        const double* im;
        std::uint32_t pairEnd;  ///< end of this thread's screened pairs (index into the slots)
        std::uint32_t ownEnd;   ///< end of this thread's block of rows
    };

    /// With Prefetch, the screening of pair k asks for the cache lines of pair k + prefetchAhead
    /// (docs/performance.md, "Prefetching"): far enough for a memory access to complete before
    /// the pair is screened, gathered and scattered (64 pairs take about 1 µs).
    static constexpr std::uint32_t prefetchAhead = 64;

    /// Screens the listed pairs slots[q] for q in [q0, q1) (slots null: pairs q0..q1−1; at most
    /// ContactBatch::capacity): writes d, |d|², r_i + r_j and the image velocity of every pair
    /// at batch slot m and advances m only for a touching pair (|d| < r_i + r_j), so there is
    /// no branch on contact (about half the pairs of a dense bed touch: a branch would
    /// mispredict often). Resets the spring and flags of pairs that stopped touching, and
    /// updates in.touched. Returns m; slot[c] is the list slot of touching pair c. With Near,
    /// also appends the slots and |d|² of the pairs with |d|² <= (r_i + r_j + range)² (1 + 1e-9)
    /// or held at in.near[nearCount] and in.nearDistance2[nearCount] (the same way, without a
    /// branch). With Prefetch, asks for the lines of the pair prefetchAhead places ahead.
    template <bool Near, bool Prefetch>
    [[gnu::noinline]] static std::size_t screen(const Input& in,
                                                const std::uint32_t* __restrict slots,
                                                std::size_t q0, std::size_t q1, ContactBatch& batch,
                                                std::uint32_t* __restrict slot,
                                                std::size_t& nearCount);

    /// The inner pairs of slots [k0, k1): those with |d| < r_i + r_j + cut (batchMinimumImage) and
    /// the held ones, written to o (ascending; room for k1 − k0) and counted. A pair left out
    /// cannot touch; one that touched at the last step (it cannot have moved that far in a step,
    /// but nothing else would reset it) is reset as screen() resets a pair that stopped touching.
    [[gnu::noinline]] static std::size_t selectInner(const Input& in, std::uint32_t k0,
                                                     std::uint32_t k1, double cut,
                                                     std::uint32_t* __restrict o);

    /// Gathers velocities (v_i − v_j added to the image velocity screen() left in rvx), spins,
    /// radii, effective masses and springs of touching pairs 0..m−1 (list slots slot[c]).
    [[gnu::noinline]] static void gather(std::size_t m, ContactBatch& batch,
                                         const std::uint32_t* __restrict slot,
                                         const std::uint32_t* __restrict rows,
                                         const std::uint32_t* __restrict nb,
                                         const Vec3* __restrict vp, const Vec3* __restrict wp,
                                         const double* __restrict r, const double* __restrict im,
                                         const neighbour::PairHistory* __restrict hist);
};

}  // namespace pendular::solver
