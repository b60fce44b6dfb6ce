// What a force pass of the pair loop provides, and the passes of a step composed in order.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <tuple>

namespace pendular::solver {

/// One batch of screened pairs as the force passes see it: m touching pairs in the thread's
/// ContactBatch (their list slots in its slot array), and the batch's near pairs, slots
/// near[0..nearCount) (pairs within the interaction range of contact and the held pairs).
struct PairBatch {
    std::size_t touching;
    const std::uint32_t* near;
    std::size_t nearCount;
};

/// A force pass of one thread's block of rows (solver::DemSolver's pair loop): it adds forces
/// and torques to the particles of the block (and to the block's buffers for those beyond).
///  - batch(b): the pairs of one batch, in list order;
///  - complete(kDone): every pair before list slot kDone is done (a pass that holds a partial
///    row sum adds it now if the row is complete);
///  - particle(i): row i's pairs are all done (for every pass): forces on i alone (body forces,
///    walls), before its second half kick;
///  - finish(): after the last batch.
template <class P>
concept ForcePass = requires(P& p, const PairBatch& b, std::uint32_t k, std::size_t i) {
    p.batch(b);
    p.complete(k);
    p.particle(i);
    p.finish();
};

/// The force passes of a step in the order they add their forces, composed at compile time:
/// each hook calls every pass's in turn (no virtual call).
template <ForcePass... Passes>
class ForcePasses {
public:
    explicit ForcePasses(Passes&... passes) : passes_(passes...) {}

    void batch(const PairBatch& b) {
        std::apply([&](auto&... p) { (p.batch(b), ...); }, passes_);
    }
    void complete(std::uint32_t kDone) {
        std::apply([&](auto&... p) { (p.complete(kDone), ...); }, passes_);
    }
    void particle(std::size_t i) {
        std::apply([&](auto&... p) { (p.particle(i), ...); }, passes_);
    }
    void finish() {
        std::apply([&](auto&... p) { (p.finish(), ...); }, passes_);
    }

private:
    std::tuple<Passes&...> passes_;
};

}  // namespace pendular::solver
