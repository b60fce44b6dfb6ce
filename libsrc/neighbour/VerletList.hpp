// Half Verlet list built from linked cells, with a Lees–Edwards-aware rebuild test.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "neighbour/PairHistory.hpp"

namespace pendular::neighbour {

/// Half neighbour list in compressed rows: the pairs of particle i are (i, j) with j > i, for
/// k in [offsets()[i], offsets()[i+1]), j = neighbours()[k] ascending, history()[k] their
/// PairHistory.
///
/// A pair is listed when its centre distance (minimum Lees–Edwards image) is below
/// r_i + r_j + range + skin at build time, where range is the largest surface separation at
/// which pairs start to interact (0 dry; h_i + h_j when films can touch). Pairs that hold a
/// liquid bridge are kept in the list, however far apart, until the bridge ruptures.
///
/// Rebuild test (docs/physics.md §2 pitfall). Let a_i be the displacement of particle i since the
/// build relative to the affine shear flow, a_i = x_i(t) − x_i(t_0) − γ (y_i(t_0) − H/2)(t − t_0)
/// e_x, taken as a minimum Lees–Edwards image (so it is correct for particles that crossed the y
/// boundary). Two particles whose y separation at build was |Δy_0| move apart affinely by at most
/// γ |Δy_0| (t − t_0) — this covers pairs across the y boundary, which drift by γH per unit time
/// in box coordinates. No unlisted pair can come within reach while
/// 2 max|a_i| + γ r_cut,max (t − t_0) <= skin, so the list is rebuilt as soon as that fails
/// (or the interaction range grew). History is matched by particle id, so particles may be
/// reordered between builds.
///
/// Builds run on setThreads() OpenMP threads (rows are independent); the list and the carried
/// history do not depend on the thread count. Only pair histories that carry state
/// (PairHistory::carriesState) are kept through a build, in a compact copy, so the peak memory
/// of a build is about one list plus the contacts, not two lists. The list's arrays and that
/// copy keep their storage from build to build (a build faults no pages in once the largest
/// list has been seen); the smaller working arrays are released after each build.
class VerletList {
public:
    /// Everything the list needs to continue bit-identically (checkpoint/restart): the rows,
    /// the pair histories, the particle ids and positions at the last build, and what the
    /// rebuild test compares with. Plain data; see exportState()/importState().
    struct State {
        double skin = 0.0;                      ///< [m]; must equal the importing list's skin
        std::vector<std::uint32_t> offsets;     ///< N + 1 row starts (empty: never built)
        std::vector<std::uint32_t> neighbours;  ///< j of each pair
        std::vector<PairHistory> history;       ///< aligned with neighbours
        std::vector<std::int64_t> ids;          ///< particle ids by index at the last build
        std::vector<Vec3> x0;                   ///< positions at the last build [m]
        double builtRange = 0.0;                ///< interaction range of the last build [m]
        double builtCut = 0.0;                  ///< 2 r_max + range + skin of the last build [m]
        double builtTime = 0.0;                 ///< time of the last build [s]
        std::size_t builds = 0;                 ///< builds so far (drives spatial sorting)
    };

    explicit VerletList(double skin);

    double skin() const { return skin_; }

    /// OpenMP threads of build() and needsRebuild() (1 unless set; DemSolver sets its own).
    /// The transfer passes that run on this list use the same count (threads()).
    void setThreads(int threads) { threads_ = threads < 1 ? 1 : threads; }
    int threads() const { return threads_; }

    /// Builds the list for the current particle order; carries every pair history by id.
    void build(const core::Particles& p, const core::LeesEdwardsBox& box, double time,
               double range);

    /// True when some unlisted pair could interact: see the class comment.
    bool needsRebuild(const core::Particles& p, const core::LeesEdwardsBox& box, double time,
                      double range) const;

    /// The same test for a caller that has already computed max_i |a_i|² (e.g. fused with its
    /// drift, using displacementSquared()) for count particles.
    bool needsRebuild(double maxDisplacementSquared, const core::LeesEdwardsBox& box, double time,
                      double range, std::size_t count) const;

    /// |a_i|² of the class comment for particle i (index of the last build) now at x.
    double displacementSquared(std::size_t i, const Vec3& x, const core::LeesEdwardsBox& box,
                               double time) const {
        return displacementSquared(x, x0_[i], box, time - builtTime_);
    }
    /// |a|² of the class comment for a particle now at x that was at x0 `elapsed` ago (for
    /// other references with the same test, e.g. DemSolver's inner pairs).
    static double displacementSquared(const Vec3& x, const Vec3& x0,
                                      const core::LeesEdwardsBox& box, double elapsed) {
        const double ax = (x.x() - x0.x()) - box.meanVelocity(x0.y()) * elapsed;
        return box.minimumImageSquaredNorm(ax, x.y() - x0.y(), x.z() - x0.z());
    }
    /// The rebuild test of the class comment: whether a pair farther apart than cut − skin
    /// (cut: the largest r_i + r_j + range + skin) may have come closer than that after
    /// `elapsed`, with maxDisplacement = max_i |a_i|.
    static bool skinUsedUp(double maxDisplacement, const core::LeesEdwardsBox& box, double cut,
                           double elapsed, double skin) {
        return 2.0 * maxDisplacement + std::abs(box.shearRate()) * cut * elapsed > skin;
    }

    std::span<const std::uint32_t> offsets() const { return offsets_; }
    /// i of each pair (the row it is listed in), aligned with neighbours(): lets a pass over
    /// the pairs run flat, without the row structure.
    std::span<const std::uint32_t> pairRows() const { return rows_; }
    std::span<const std::uint32_t> neighbours() const { return neighbours_; }
    std::span<PairHistory> history() { return history_; }
    std::span<const PairHistory> history() const { return history_; }
    std::size_t pairCount() const { return neighbours_.size(); }
    std::size_t buildCount() const { return builds_; }
    bool empty() const { return offsets_.empty(); }
    /// Changes whenever the rows change (build, importState): callers that keep arrays aligned
    /// with the list compare it to know when to re-derive them.
    std::uint64_t revision() const { return revision_; }

    /// Order of particles by cell (y, z, x) of the last build, for spatial sorting.
    std::vector<std::size_t> cellOrder(const core::Particles& p,
                                       const core::LeesEdwardsBox& box) const;

    /// Copy of the complete state (see State).
    State exportState() const;
    /// Replaces the complete state. Throws std::invalid_argument if the skin differs or the
    /// arrays are inconsistent (row starts, neighbour indices, history length, ids/x0 length).
    void importState(State state);

private:
    double skin_;
    int threads_ = 1;
    double builtRange_ = 0.0;
    double builtCut_ = 0.0;
    double builtTime_ = 0.0;
    std::size_t builds_ = 0;
    std::uint64_t revision_ = 0;
    std::vector<Vec3> x0_;
    std::vector<std::uint32_t> offsets_;
    std::vector<std::uint32_t> neighbours_;
    std::vector<PairHistory> history_;
    std::vector<std::int64_t> ids_;    // particle ids at the last build, by index
    std::vector<std::uint32_t> rows_;  // derived from offsets_ at every build and import
    /// The histories carrying state, by old row, copied at the start of build(); kept between
    /// builds so that their pages stay mapped (see build()).
    struct Carried {
        std::vector<std::uint32_t> offsets, neighbours;
        std::vector<PairHistory> history;
    } carry_;
    // The steps of build(), in order (see VerletList.cpp).
    void carryStatefulHistories(std::size_t oldN);
    std::vector<std::uint32_t> oldIndexOfNew(const core::Particles& p) const;
    std::vector<std::vector<std::uint32_t>> collectRows(const core::Particles& p,
                                                        const core::LeesEdwardsBox& box,
                                                        double range, int nthreads,
                                                        double perParticle);
    void matchHistories(std::vector<std::vector<std::uint32_t>>& blockRows, std::size_t n,
                        int nthreads, bool sameOrder, const std::vector<std::uint32_t>& oldOfNew,
                        std::vector<std::uint8_t>& matched);
    void keepBridgedPairs(const core::Particles& p, const std::vector<std::uint8_t>& matched);
    void recordBuild(const core::Particles& p, double time, double range, int nthreads);
    void deriveIndexes();
};

}  // namespace pendular::neighbour
