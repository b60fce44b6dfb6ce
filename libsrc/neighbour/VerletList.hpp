// Half Verlet list built from linked cells, with a Lees–Edwards-aware rebuild test.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "neighbour/PairHistory.hpp"

namespace pendular::neighbour {

/// Half neighbour list in compressed rows: the pairs of particle i are (i, j) with j > i, for
/// k in [offsets()[i], offsets()[i+1]), j = neighbours()[k], history()[k] their PairHistory.
///
/// A pair is listed when its centre distance (minimum Lees–Edwards image) is below
/// r_i + r_j + range + skin at build time, where range is the largest surface separation at
/// which pairs start to interact (0 dry; h_i + h_j when films can touch). Pairs that hold a
/// liquid bridge are kept in the list, however far apart, until the bridge ruptures.
///
/// Rebuild test (physics.md §2 pitfall). Let a_i be the displacement of particle i since the
/// build relative to the affine shear flow, a_i = x_i(t) − x_i(t_0) − γ (y_i(t_0) − H/2)(t − t_0) e_x,
/// taken as a minimum Lees–Edwards image (so it is correct for particles that crossed the y
/// boundary). Two particles whose y separation at build was |Δy_0| move apart affinely by at most
/// γ |Δy_0| (t − t_0) — this covers pairs across the y boundary, which drift by γH per unit time
/// in box coordinates. No unlisted pair can come within reach while
/// 2 max|a_i| + γ r_cut,max (t − t_0) <= skin, so the list is rebuilt as soon as that fails
/// (or the interaction range grew). History is matched by particle id, so particles may be
/// reordered between builds.
class VerletList {
public:
    explicit VerletList(double skin);

    double skin() const { return skin_; }

    /// Builds the list for the current particle order; carries every pair history by id.
    void build(const core::Particles& p, const core::LeesEdwardsBox& box, double time,
               double range);

    /// True when some unlisted pair could interact: see the class comment.
    bool needsRebuild(const core::Particles& p, const core::LeesEdwardsBox& box, double time,
                      double range) const;

    std::span<const std::uint32_t> offsets() const { return offsets_; }
    std::span<const std::uint32_t> neighbours() const { return neighbours_; }
    std::span<PairHistory> history() { return history_; }
    std::span<const PairHistory> history() const { return history_; }
    std::size_t pairCount() const { return neighbours_.size(); }
    std::size_t buildCount() const { return builds_; }
    bool empty() const { return offsets_.empty(); }

    /// Order of particles by cell (y, z, x) of the last build, for spatial sorting.
    std::vector<std::size_t> cellOrder(const core::Particles& p,
                                       const core::LeesEdwardsBox& box) const;

private:
    void collectCandidates(const core::Particles& p, const core::LeesEdwardsBox& box,
                           double range, std::vector<std::uint32_t>& pi,
                           std::vector<std::uint32_t>& pj) const;

    double skin_;
    double builtRange_ = 0.0;
    double builtCut_ = 0.0;
    double builtTime_ = 0.0;
    std::size_t builds_ = 0;
    std::vector<Vec3> x0_;
    std::vector<std::uint32_t> offsets_;
    std::vector<std::uint32_t> neighbours_;
    std::vector<PairHistory> history_;
    std::vector<std::int64_t> ids_;  // particle ids at the last build, by index
};

}  // namespace pendular::neighbour
