// DEM time stepping: velocity Verlet, neighbour list upkeep and the contact pair loop.
#include "solver/DemSolver.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>

#include "solver/ContactBatch.hpp"

namespace pendular::solver {

namespace {
/// First particle of block t of threads equal blocks of n (the motion pass).
std::size_t blockStart(std::size_t n, int t, int threads) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
}
}  // namespace

DemSolver::DemSolver(core::Particles particles, core::LeesEdwardsBox box,
                     contact::LinearSpringDashpot contactModel, const DemSettings& settings)
    : particles_(std::move(particles)),
      box_(box),
      contact_(contactModel),
      list_(settings.skin),
      settings_(settings) {
    if (!(settings.timeStep > 0.0))
        throw std::invalid_argument("DemSolver: time step must be positive");
    if (settings.threads < 1) throw std::invalid_argument("DemSolver: threads must be >= 1");
    if (!(settings.innerSkin >= 0.0))
        throw std::invalid_argument("DemSolver: inner skin must be >= 0");
    auto& x = particles_.position();
    auto& v = particles_.velocity();
    for (std::size_t i = 0; i < particles_.size(); ++i) box_.wrap(x[i], v[i]);
}

void DemSolver::setThreads(int threads) {
    if (threads < 1) throw std::invalid_argument("DemSolver: threads must be >= 1");
    settings_.threads = threads;
}

void DemSolver::setInnerSkin(double innerSkin) {
    if (!(innerSkin >= 0.0)) throw std::invalid_argument("DemSolver: inner skin must be >= 0");
    settings_.innerSkin = innerSkin;
    innerRevision_ = ~std::uint64_t{0};  // select again at the next step
}

int DemSolver::threadCount() const {
    const auto perThread = static_cast<int>(std::min<std::size_t>(
        particles_.size() / static_cast<std::size_t>(std::max(1, settings_.minParticlesPerThread)),
        1024));
    return std::max(1, std::min(settings_.threads, perThread));
}

void DemSolver::updateNeighbours() {
    list_.setThreads(threadCount());
    if (list_.needsRebuild(particles_, box_, time_, range_)) rebuildNeighbours();
}

void DemSolver::rebuildNeighbours() {
    if (settings_.sortInterval > 0 && list_.buildCount() % settings_.sortInterval == 0 &&
        !list_.empty()) {
        const auto order = list_.cellOrder(particles_, box_);
        particles_.reorder(order);
        if (vPred_.size() == order.size()) {
            std::vector<Vec3> a(order.size()), b(order.size());
            for (std::size_t k = 0; k < order.size(); ++k) {
                a[k] = vPred_[order[k]];
                b[k] = wPred_[order[k]];
            }
            vPred_.swap(a);
            wPred_.swap(b);
        }
    }
    list_.build(particles_, box_, time_, range_);
}

void DemSolver::syncWithList(int threads) {
    const std::size_t n = particles_.size();
    const bool newList = list_.revision() != syncedRevision_;
    if (newList) {
        const auto hist = list_.history();
        touched_.resize(hist.size());
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
        for (std::size_t k = 0; k < hist.size(); ++k) touched_[k] = hist[k].touched ? 1 : 0;
    }
    if (!newList && threads == syncedThreads_ &&
        rowStart_.size() == static_cast<std::size_t>(threads) + 1)
        return;
    // Blocks of rows with about equal pair counts. (Equal numbers of rows would leave the first
    // block with more pairs: the rows at a block's end and at the bottom of the box hold the
    // pairs to the next block and across the periodic boundary.) The blocks depend on the rows
    // only, not on contact states, so a solver continued from an exported state
    // (VerletList::exportState) sums its forces in the same order.
    const auto off = list_.offsets();
    const auto nb = list_.neighbours();
    const std::size_t np = list_.pairCount();
    rowStart_.assign(static_cast<std::size_t>(threads) + 1, n);
    rowStart_[0] = 0;
    for (int t = 1; t < threads; ++t) {
        const auto target = static_cast<std::uint32_t>(np * static_cast<std::size_t>(t) /
                                                       static_cast<std::size_t>(threads));
        const auto it = std::lower_bound(off.begin(), off.end() - 1, target);
        rowStart_[static_cast<std::size_t>(t)] = std::max(
            rowStart_[static_cast<std::size_t>(t) - 1], static_cast<std::size_t>(it - off.begin()));
    }
    threadStats_.assign(static_cast<std::size_t>(threads), PairStatistics{});
    // Particles that pairs of an earlier block reach: their forces are complete only after the
    // buffers are added. With spatially sorted particles they are a few cell layers per block.
    foreign_.assign(n, 0);
    for (int s = 0; s + 1 < threads; ++s) {
        const std::size_t end = rowStart_[static_cast<std::size_t>(s) + 1];
        for (std::size_t i = rowStart_[static_cast<std::size_t>(s)]; i < end; ++i)
            for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
                if (nb[k] >= end) foreign_[nb[k]] = 1;
    }
    foreignList_.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (foreign_[i]) foreignList_.push_back(static_cast<std::uint32_t>(i));
    // Buffer t spans the particles after block t, but only the foreign ones are used: those
    // entries are zeroed, the others never written. (Vec3 leaves its elements uninitialised, and
    // a new buffer is a fresh allocation: pages never written do not add to the resident set,
    // about 2.4 MB at N = 10⁵ on 2 threads.)
    bufferF_.resize(static_cast<std::size_t>(threads));
    bufferT_.resize(static_cast<std::size_t>(threads));
    for (std::size_t t = 0; t < static_cast<std::size_t>(threads); ++t) {
        const std::size_t end = rowStart_[t + 1];
        const auto first = std::lower_bound(foreignList_.begin(), foreignList_.end(), end);
        for (auto* buffer : {&bufferF_[t], &bufferT_[t]}) {
            if (buffer->capacity() < n - end) std::vector<Vec3>().swap(*buffer);
            buffer->resize(n - end);
            for (auto it = first; it != foreignList_.end(); ++it) (*buffer)[*it - end].setZero();
        }
    }
    while (batches_.size() < static_cast<std::size_t>(threads)) batches_.emplace_back(contact_);
    batchSlots_.resize(static_cast<std::size_t>(threads));
    for (auto& slots : batchSlots_) slots.resize(ContactBatch::capacity);
    syncedRevision_ = list_.revision();
    syncedThreads_ = threads;
}

double DemSolver::moveBlock(std::size_t i0, std::size_t i1, double& maxInnerOut) {
    const std::size_t n = particles_.size();
    const double dt = settings_.timeStep;
    const double h = 0.5 * dt;
    Vec3* __restrict x = particles_.position().data();
    Vec3* __restrict v = particles_.velocity().data();
    Vec3* __restrict w = particles_.angularVelocity().data();
    Vec3* __restrict f = particles_.force().data();
    Vec3* __restrict t = particles_.torque().data();
    const double* __restrict im = particles_.inverseMass().data();
    const double* __restrict ii = particles_.inverseInertia().data();
    Vec3* __restrict vp = vPred_.data();
    Vec3* __restrict wp = wPred_.data();
    const bool test = list_.offsets().size() == n + 1;
    const bool innerTest = innerOn() && innerX0_.size() == n;
    const core::LeesEdwardsBox box = box_;
    const double now = time_;
    const double length = box.length();
    const double sinceInner = now - innerTime_;
    double maxA2 = 0.0, maxInner = 0.0;
    for (std::size_t i = i0; i < i1; ++i) {
        const Vec3 fi = f[i], ti = t[i];
        const double hm = h * im[i], hi = h * ii[i];
        Vec3 vi = v[i] + hm * fi;
        const Vec3 wi = w[i] + hi * ti;
        Vec3 xi = x[i] + dt * vi;
        // wrap() leaves a point inside the box unchanged; skip its fmod calls then.
        if (!(xi.x() >= 0.0 && xi.x() < length && xi.y() >= 0.0 && xi.y() < length &&
              xi.z() >= 0.0 && xi.z() < length)) [[unlikely]]
            box.wrap(xi, vi);
        x[i] = xi;
        v[i] = vi;
        w[i] = wi;
        // Velocities at the end of the step predicted with the previous force (the velocity
        // Verlet variant of Groot & Warren 1997 with λ = 1): the dashpots see v(t + Δt) to
        // O(Δt²) instead of the half-step velocity, which would make e_n wrong by O(Δt) (1 % at
        // e_n = 0.5 and t_c/Δt = 64).
        vp[i] = vi + hm * fi;
        wp[i] = wi + hi * ti;
        f[i].setZero();
        t[i].setZero();
        if (test) maxA2 = std::max(maxA2, list_.displacementSquared(i, xi, box, now));
        if (innerTest)
            maxInner = std::max(maxInner, neighbour::VerletList::displacementSquared(
                                              xi, innerX0_[i].cast<double>(), box, sinceInner));
    }
    maxInnerOut = maxInner;
    return maxA2;
}

void DemSolver::step() {
    if (frozen_) {
        // A frozen bed does not move: its contacts (and their statistics) are those of the
        // first evaluation, so the pair loop runs once.
        if (!frozenForcesDone_) {
            evaluateForces(&stats_);
            frozenForcesDone_ = true;
        }
        updateNeighbours();  // only rebuilds if the interaction range grew
        wantStats_ = false;
        time_ += settings_.timeStep;
        ++steps_;
        return;
    }
    if (list_.empty()) computeForces();
    const int threads = threadCount();
    const std::size_t n = particles_.size();
    list_.setThreads(threads);
    box_.advance(settings_.timeStep);
    time_ += settings_.timeStep;
    ++steps_;
    const bool stats = wantStats_;
    wantStats_ = false;
    vPred_.resize(n);
    wPred_.resize(n);
    syncWithList(threads);  // nothing to do unless the list or the thread count changed
    prepareNearPairs(threads);
    threadMax_.resize(static_cast<std::size_t>(threads));
    threadMaxInner_.resize(static_cast<std::size_t>(threads));

    // One parallel region for the motion and, unless the list must be rebuilt, the pair loop.
    const double t0 = omp_get_wtime();
    double t1 = t0;
    bool rebuild = false, selected = false;
    prepareInner(threads);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int tid = threads > 1 ? omp_get_thread_num() : 0;
        threadMax_[static_cast<std::size_t>(tid)] =
            moveBlock(blockStart(n, tid, threads), blockStart(n, tid + 1, threads),
                      threadMaxInner_[static_cast<std::size_t>(tid)]);
        if (threads > 1) {
#pragma omp barrier
        }
        double maxA2 = 0.0;
        for (const double a : threadMax_) maxA2 = std::max(maxA2, a);
        // The same decision in every thread.
        const bool again = list_.needsRebuild(maxA2, box_, time_, range_, n);
        if (tid == 0) {
            rebuild = again;
            t1 = omp_get_wtime();
        }
        if (!again) {
            double maxInner = 0.0;
            for (const double a : threadMaxInner_) maxInner = std::max(maxInner, a);
            const bool select = innerOn() && innerNeedsSelection(maxInner);
            if (tid == 0) selected = select;
            pairRowsFor<true>(stats, tid, threads, select);
        }
    }
    double t2 = t1;
    if (rebuild) {
        rebuildNeighbours();
        t2 = omp_get_wtime();
        pairLoop<true>(stats ? &stats_ : nullptr, threads);
    } else {
        if (selected) innerSelected();
        if (stats) combineStatistics(&stats_, threads);
        if (nearWanted_) finishNearPairs();
    }
    const double t3 = omp_get_wtime();
    timings_.motion += t1 - t0;
    timings_.neighbours += t2 - t1;
    timings_.pairs += t3 - t2;
}

void DemSolver::combineStatistics(PairStatistics* stats, int threads) const {
    PairStatistics sum = threadStats_[0];
    for (int s = 1; s < threads; ++s) {
        const PairStatistics& o = threadStats_[static_cast<std::size_t>(s)];
        sum.virial += o.virial;
        sum.contacts += o.contacts;
        sum.maxOverlap = std::max(sum.maxOverlap, o.maxOverlap);
    }
    *stats = sum;
}

void DemSolver::computeForces(PairStatistics* stats) { evaluateForces(stats); }

void DemSolver::evaluateForces(PairStatistics* stats) {
    updateNeighbours();
    const std::size_t n = particles_.size();
    vPred_.assign(particles_.velocity().begin(), particles_.velocity().end());
    wPred_.assign(particles_.angularVelocity().begin(), particles_.angularVelocity().end());
    auto& f = particles_.force();
    auto& t = particles_.torque();
    for (std::size_t i = 0; i < n; ++i) {
        f[i].setZero();
        t[i].setZero();
    }
    pairLoop<false>(stats, threadCount());
}

template <bool Kick>
void DemSolver::pairLoop(PairStatistics* stats, int threads) {
    syncWithList(threads);
    prepareNearPairs(threads);
    const bool select = innerOn();
    prepareInner(threads);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int tid = threads > 1 ? omp_get_thread_num() : 0;
        pairRowsFor<Kick>(stats != nullptr, tid, threads, select);
    }
    if (select) innerSelected();
    if (stats) combineStatistics(stats, threads);
    if (nearWanted_) finishNearPairs();
}

template <bool Kick>
void DemSolver::pairRowsFor(bool stats, int tid, int threads, bool select) {
    if (stats) {
        if (nearWanted_)
            pairRows<true, Kick, true>(tid, threads, select);
        else
            pairRows<true, Kick, false>(tid, threads, select);
    } else {
        if (nearWanted_)
            pairRows<false, Kick, true>(tid, threads, select);
        else
            pairRows<false, Kick, false>(tid, threads, select);
    }
}

bool DemSolver::innerNeedsSelection(double maxInnerSquared) const {
    if (innerRevision_ != list_.revision() || innerRange_ != range_ ||
        innerThreads_ != syncedThreads_)
        return true;
    const double elapsed = time_ - innerTime_;
    // The reference positions are floats: each component within 2^-24 H of the position (a
    // coordinate in [0, H)), which moves the displacement by at most √3 2^-24 H (1 + γ Δt)
    // (the affine part uses the reference's y); twice that for the arithmetic.
    const double rounding = 2.0 * std::sqrt(3.0) * std::ldexp(box_.length(), -24) *
                            (1.0 + std::abs(box_.shearRate()) * elapsed);
    return neighbour::VerletList::skinUsedUp(std::sqrt(maxInnerSquared) + rounding, box_,
                                             innerCut_, elapsed, settings_.innerSkin);
}

void DemSolver::prepareInner(int threads) {
    if (!innerOn() || (innerRevision_ == list_.revision() && innerThreads_ == threads)) return;
    // The next loop selects (the list or the blocks changed): each block writes from its first
    // pair, so the storage spans the list but only what is selected is ever written.
    const auto off = list_.offsets();
    std::vector<std::size_t> firsts(static_cast<std::size_t>(threads) + 1);
    for (int t = 0; t <= threads; ++t)
        firsts[static_cast<std::size_t>(t)] = off[rowStart_[static_cast<std::size_t>(t)]];
    inner_.prepare(firsts);
    innerX0_.resize(particles_.size());
}

void DemSolver::innerSelected() {
    innerRevision_ = list_.revision();
    innerRange_ = range_;
    innerTime_ = time_;
    innerCut_ = 2.0 * particles_.maxRadius() + range_ + settings_.innerSkin;
    innerThreads_ = syncedThreads_;
    ++innerSelections_;
}

void DemSolver::prepareNearPairs(int threads) {
    if (!nearWanted_) return;
    // Each thread writes from the first pair of its block (at most every pair is near).
    const auto off = list_.offsets();
    nearFirsts_.resize(static_cast<std::size_t>(threads) + 1);
    for (int t = 0; t <= threads; ++t)
        nearFirsts_[static_cast<std::size_t>(t)] = off[rowStart_[static_cast<std::size_t>(t)]];
    near_.prepare(nearFirsts_);
}

void DemSolver::finishNearPairs() {
    near_.gather();
    nearStep_ = steps_;
    nearRevision_ = list_.revision();
    nearRange_ = range_;
}

std::optional<neighbour::NearPairs> DemSolver::nearPairs() const {
    if (!nearWanted_ || nearStep_ != steps_ || nearRevision_ != list_.revision() ||
        nearRange_ != range_)
        return std::nullopt;
    return neighbour::NearPairs{near_.items(), nearRange_};
}

namespace {

/// What the screening of pairs reads and writes besides the batch.
struct ScreenInput {
    const double* x;            // positions, 3 per particle
    const double* r;            // radii
    const std::uint32_t* nb;    // j of each pair
    const std::uint32_t* rows;  // i of each pair
    std::uint8_t* touched;      // copy of PairHistory::touched
    neighbour::PairHistory* hist;
    double length, halfLength, shift, imageVelocity;  // the Lees–Edwards box
    std::uint32_t* near;  // with Near: slots of the pairs within range of contact
    double range;         // the interaction range [m]
    // With Prefetch: what the gather and scatter of a pair read and write, and the pair count.
    const Vec3 *vp, *wp, *f, *t;
    const double* im;
    std::uint32_t pairEnd;  // end of this thread's screened pairs (index into the slots)
    std::uint32_t ownEnd;   // end of this thread's block of rows
};

/// LeesEdwardsBox::minimumImage of d = (dx, dy, dz) without branches (the same operations:
/// ±1 and 0 factors make the shifts exact). Returns the y image factor (+1: the image below).
[[gnu::always_inline]] inline double minimumImage(double& dx, double& dy, double& dz,
                                                  double length, double halfLength,
                                                  double shift) {
    const double sy = dy > halfLength ? 1.0 : (dy < -halfLength ? -1.0 : 0.0);
    dy -= sy * length;
    dx -= sy * shift;
    dx -= dx > halfLength ? length : (dx < -halfLength ? -length : 0.0);
    dx -= dx > halfLength ? length : (dx < -halfLength ? -length : 0.0);
    dz -= dz > halfLength ? length : (dz < -halfLength ? -length : 0.0);
    return sy;
}

/// With Prefetch, the screening of pair k asks for the cache lines of pair k + prefetchAhead
/// (docs/performance.md, "Prefetching"): far enough for a memory access to complete before
/// the pair is screened, gathered and scattered (64 pairs take about 1 µs).
constexpr std::uint32_t prefetchAhead = 64;

/// Screens pairs [k0, k1) (at most ContactBatch::capacity): writes d, |d|², r_i + r_j and the
/// image velocity of every pair at batch slot m and advances m only for a touching pair, so
/// there is no branch on contact (about half the pairs of a dense bed touch: a branch would
/// mispredict often). Resets the spring of pairs that stopped touching. Returns m; slot[q] is
/// the list slot of touching pair q. With Near, also appends the slots of the pairs with
/// |d| <= (r_i + r_j + range)(1 + 5e-10) at in.near[nearCount] (the same way, without a
/// branch). Kept out of line: with few live pointers the loop keeps them in registers.
template <bool Near, bool Prefetch>
[[gnu::noinline]] std::size_t screenPairs(const ScreenInput& in,
                                          const std::uint32_t* __restrict slots, std::size_t q0,
                                          std::size_t q1, ContactBatch& batch,
                                          std::uint32_t* __restrict slot, std::size_t& nearCount) {
    using B = ContactBatch;
    const double* __restrict x = in.x;
    const double* __restrict r = in.r;
    const std::uint32_t* __restrict nb = in.nb;
    const std::uint32_t* __restrict rows = in.rows;
    std::uint8_t* __restrict touched = in.touched;
    const double length = in.length, halfLength = in.halfLength;
    const double shift = in.shift, imageVelocity = in.imageVelocity;
    std::uint32_t* __restrict near = in.near;
    const double range = in.range;
    std::size_t m = 0, nn = nearCount;
    for (std::size_t q = q0; q < q1; ++q) {
        const std::uint32_t k = slots ? slots[q] : static_cast<std::uint32_t>(q);
        const std::size_t a = rows[k], b = nb[k];
        if constexpr (Prefetch) {
            // Particle j of a later pair: its position, radius, predicted velocities, mass and
            // force/torque (written in the scatter), and that pair's history. Particle i's are
            // sequential in the list and left to the hardware prefetcher.
            // Not beyond this thread's pairs (their histories are the other thread's lines).
            if (q + prefetchAhead < in.pairEnd) [[likely]] {
                const std::uint32_t kp = slots ? slots[q + prefetchAhead]
                                               : static_cast<std::uint32_t>(q + prefetchAhead);
                const std::uint32_t bp = nb[kp];
                __builtin_prefetch(&x[3 * bp]);
                __builtin_prefetch(&r[bp]);
                __builtin_prefetch(&in.vp[bp]);
                __builtin_prefetch(&in.wp[bp]);
                __builtin_prefetch(&in.im[bp]);
                // Forces on particles of another thread's block go to this thread's buffers:
                // asking for those lines to write would take them from the other core.
                const std::uint32_t bw = bp < in.ownEnd ? bp : static_cast<std::uint32_t>(a);
                __builtin_prefetch(&in.f[bw], 1);
                __builtin_prefetch(&in.t[bw], 1);
                __builtin_prefetch(&in.hist[kp], 1);
            }
        }
        double dx = x[3 * a] - x[3 * b], dy = x[3 * a + 1] - x[3 * b + 1],
               dz = x[3 * a + 2] - x[3 * b + 2];
        const double sy = minimumImage(dx, dy, dz, length, halfLength, shift);
        const double sum = r[a] + r[b];
        const double dd = dx * dx + dy * dy + dz * dz;
        batch[B::dx][m] = dx;
        batch[B::dy][m] = dy;
        batch[B::dz][m] = dz;
        batch[B::r2][m] = dd;
        batch[B::sr][m] = sum;
        batch[B::rvx][m] = -sy * imageVelocity;
        slot[m] = k;
        const bool inside = dd < sum * sum;
        m += inside ? 1u : 0u;
        if (touched[k] && !inside) [[unlikely]] {
            in.hist[k].touched = false;
            in.hist[k].springT.setZero();
        }
        touched[k] = inside ? 1 : 0;
        if constexpr (Near) {
            const double reach = sum + range;
            near[nn] = k;
            nn += dd <= reach * reach * (1.0 + 1e-9) ? 1u : 0u;
        }
    }
    nearCount = nn;
    return m;
}

/// The inner pairs of slots [k0, k1): those with |d| < r_i + r_j + cut (the screening's
/// minimum image), written to o (ascending; room for k1 − k0) and counted. A pair left out
/// cannot touch; one that touched at the last step (it cannot have moved that far in a step,
/// but nothing else would reset it) is reset as the screening resets a pair that stopped
/// touching.
[[gnu::noinline]] std::size_t selectInner(const ScreenInput& in, std::uint32_t k0,
                                          std::uint32_t k1, double cut,
                                          std::uint32_t* __restrict o) {
    const double* __restrict x = in.x;
    const double* __restrict r = in.r;
    const std::uint32_t* __restrict nb = in.nb;
    const std::uint32_t* __restrict rows = in.rows;
    const double length = in.length, halfLength = in.halfLength, shift = in.shift;
    std::size_t m = 0;
    for (std::uint32_t k = k0; k < k1; ++k) {
        const std::size_t a = rows[k], b = nb[k];
        double dx = x[3 * a] - x[3 * b], dy = x[3 * a + 1] - x[3 * b + 1],
               dz = x[3 * a + 2] - x[3 * b + 2];
        minimumImage(dx, dy, dz, length, halfLength, shift);
        const double reach = r[a] + r[b] + cut;
        const bool inside = dx * dx + dy * dy + dz * dz < reach * reach;
        o[m] = k;
        m += inside ? 1u : 0u;
        if (!inside && in.touched[k]) [[unlikely]] {
            in.touched[k] = 0;
            in.hist[k].touched = false;
            in.hist[k].springT.setZero();
        }
    }
    return m;
}

/// Gathers velocities, spins, radii, effective masses and springs of touching pairs 0..m−1.
[[gnu::noinline]] void gatherContacts(std::size_t m, ContactBatch& batch,
                                      const std::uint32_t* __restrict slot,
                                      const std::uint32_t* __restrict rows,
                                      const std::uint32_t* __restrict nb, const Vec3* __restrict vp,
                                      const Vec3* __restrict wp, const double* __restrict r,
                                      const double* __restrict im,
                                      const neighbour::PairHistory* __restrict hist) {
    using B = ContactBatch;
    for (std::size_t q = 0; q < m; ++q) {
        const std::uint32_t k = slot[q];
        const std::uint32_t a = rows[k], b = nb[k];
        const Vec3 rv = vp[a] - vp[b];
        batch[B::rvx][q] = rv.x() + batch[B::rvx][q];
        batch[B::rvy][q] = rv.y();
        batch[B::rvz][q] = rv.z();
        batch[B::wix][q] = wp[a].x();
        batch[B::wiy][q] = wp[a].y();
        batch[B::wiz][q] = wp[a].z();
        batch[B::wjx][q] = wp[b].x();
        batch[B::wjy][q] = wp[b].y();
        batch[B::wjz][q] = wp[b].z();
        batch[B::ri][q] = r[a];
        batch[B::rj][q] = r[b];
        batch[B::meff][q] = 1.0 / (im[a] + im[b]);
        const Vec3& u = hist[k].springT;
        batch[B::sx][q] = u.x();
        batch[B::sy][q] = u.y();
        batch[B::sz][q] = u.z();
    }
}

}  // namespace

template <bool Stats, bool Kick, bool Near>
void DemSolver::pairRows(int tid, int threads, bool select) {
    using B = ContactBatch;
    const Vec3* __restrict vp = vPred_.data();
    const Vec3* __restrict wp = wPred_.data();
    const double* __restrict im = particles_.inverseMass().data();
    const double* __restrict ii = particles_.inverseInertia().data();
    const std::uint32_t* __restrict off = list_.offsets().data();
    const std::uint32_t* __restrict nb = list_.neighbours().data();
    const std::uint32_t* __restrict pairRow = list_.pairRows().data();
    neighbour::PairHistory* __restrict hist = list_.history().data();
    Vec3* __restrict f = particles_.force().data();
    Vec3* __restrict t = particles_.torque().data();
    Vec3* __restrict v = particles_.velocity().data();
    Vec3* __restrict w = particles_.angularVelocity().data();
    const std::uint8_t* __restrict foreign = foreign_.data();
    const double dt = settings_.timeStep;
    const double h = 0.5 * dt;
    ScreenInput screen{particles_.position().data()->data(),
                       particles_.radius().data(),
                       nb,
                       pairRow,
                       touched_.data(),
                       hist,
                       box_.length(),
                       0.5 * box_.length(),
                       box_.offset(),
                       box_.imageVelocity(),
                       nullptr,
                       range_,
                       vp,
                       wp,
                       f,
                       t,
                       im,
                       off[rowStart_[static_cast<std::size_t>(tid) + 1]],
                       static_cast<std::uint32_t>(rowStart_[static_cast<std::size_t>(tid) + 1])};

    const std::size_t i0 = rowStart_[static_cast<std::size_t>(tid)];
    const std::size_t i1 = rowStart_[static_cast<std::size_t>(tid) + 1];
    std::size_t nearCount = 0;
    const bool prefetch = particles_.size() >= settings_.minParticlesToPrefetch;
    if constexpr (Near) screen.near = near_.block(tid);
    // Forces on particles beyond this thread's block go to its buffers.
    Vec3* __restrict bf = bufferF_[static_cast<std::size_t>(tid)].data();
    Vec3* __restrict bt = bufferT_[static_cast<std::size_t>(tid)].data();
    ContactBatch& batch = batches_[static_cast<std::size_t>(tid)];
    std::uint32_t* __restrict slotOf = batchSlots_[static_cast<std::size_t>(tid)].data();

    // The pairs screened: every pair of the block, or its inner pairs (selected first when
    // the particles may have moved too far since the last selection).
    const std::uint32_t kBegin = off[i0], kEnd = off[i1];
    const std::uint32_t* slots = nullptr;
    std::size_t qBegin = kBegin, qEnd = kEnd;
    if (innerOn()) {
        if (select) {
            inner_.setCount(tid, selectInner(screen, kBegin, kEnd, range_ + settings_.innerSkin,
                                             inner_.block(tid)));
            const Vec3* x = particles_.position().data();
            for (std::size_t i = i0; i < i1; ++i) innerX0_[i] = x[i].cast<float>();
        }
        slots = inner_.block(tid);
        qBegin = 0;
        qEnd = inner_.count(tid);
    }
    screen.pairEnd = static_cast<std::uint32_t>(qEnd);

    PairStatistics local;
    std::size_t rowDone = i0;  // rows before this one have been kicked
    // The row whose own pairs are being summed (i1: none), and their sums so far: a row's sum
    // runs over its pairs in list order whatever the batches, so that it does not depend on
    // which pairs are screened.
    std::size_t row = i1;
    Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
    for (std::size_t q = qBegin; q < qEnd;) {
        // Batches of consecutive pairs; a row may span several batches.
        const std::size_t q1 = std::min(qEnd, q + B::capacity);
        const std::size_t m =
            prefetch ? screenPairs<Near, true>(screen, slots, q, q1, batch, slotOf, nearCount)
                     : screenPairs<Near, false>(screen, slots, q, q1, batch, slotOf, nearCount);
        gatherContacts(m, batch, slotOf, pairRow, nb, vp, wp, particles_.radius().data(), im, hist);
        batch.evaluate(m, dt);
        // Scatter in list order: the force on i of its pairs is summed first.
        for (std::size_t c = 0; c < m; ++c) {
            const std::uint32_t a = pairRow[slotOf[c]], b = nb[slotOf[c]];
            neighbour::PairHistory& hk = hist[slotOf[c]];
            hk.touched = true;
            hk.springT = Vec3(batch[B::sx][c], batch[B::sy][c], batch[B::sz][c]);
            if (a != row) {
                if (row != i1) {
                    f[row] += fi;
                    t[row] += ti;
                }
                row = a;
                fi.setZero();
                ti.setZero();
            }
            const Vec3 fq(batch[B::fx][c], batch[B::fy][c], batch[B::fz][c]);
            const Vec3 tj(batch[B::tjx][c], batch[B::tjy][c], batch[B::tjz][c]);
            fi += fq;
            ti += Vec3(batch[B::tix][c], batch[B::tiy][c], batch[B::tiz][c]);
            if (b < i1) {
                f[b] -= fq;
                t[b] += tj;
            } else {
                bf[b - i1] -= fq;
                bt[b - i1] += tj;
            }
            if constexpr (Stats) {
                local.virial +=
                    Vec3(batch[B::dx][c], batch[B::dy][c], batch[B::dz][c]) * fq.transpose();
                ++local.contacts;
                local.maxOverlap = std::max(local.maxOverlap, batch[B::overlap][c]);
            }
        }
        q = q1;
        // Every pair before slot kDone is done.
        const std::uint32_t kDone =
            q < qEnd ? (slots ? slots[q] : static_cast<std::uint32_t>(q)) : kEnd;
        if (row != i1 && off[row + 1] <= kDone) {
            f[row] += fi;
            t[row] += ti;
            row = i1;
            fi.setZero();
            ti.setZero();
        }
        // Rows before these only add to higher rows, so the force of a row whose pairs are all
        // done is complete, unless a pair of an earlier block reaches it (that waits for the
        // buffers).
        if constexpr (Kick) {
            for (; rowDone < i1 && off[rowDone + 1] <= kDone; ++rowDone) {
                if (foreign[rowDone]) continue;
                v[rowDone] += (h * im[rowDone]) * f[rowDone];
                w[rowDone] += (h * ii[rowDone]) * t[rowDone];
            }
        }
    }
    if (row != i1) {
        f[row] += fi;
        t[row] += ti;
    }
    if constexpr (Kick) {
        for (; rowDone < i1; ++rowDone) {  // rows without pairs after the last batch
            if (foreign[rowDone]) continue;
            v[rowDone] += (h * im[rowDone]) * f[rowDone];
            w[rowDone] += (h * ii[rowDone]) * t[rowDone];
        }
    }
    if constexpr (Stats) threadStats_[static_cast<std::size_t>(tid)] = local;
    if constexpr (Near) near_.setCount(tid, nearCount);
    if (threads > 1) {
#pragma omp barrier
        // Add what the earlier blocks put into their buffers, in block order, for the particles
        // they reach; these are shared out among all threads.
        const std::size_t nf = foreignList_.size();
        const std::size_t q0 =
            nf * static_cast<std::size_t>(tid) / static_cast<std::size_t>(threads);
        const std::size_t q1 =
            nf * static_cast<std::size_t>(tid + 1) / static_cast<std::size_t>(threads);
        for (std::size_t q = q0; q < q1; ++q) {
            const std::size_t a = foreignList_[q];
            for (int s = 0; s + 1 < threads && rowStart_[static_cast<std::size_t>(s) + 1] <= a;
                 ++s) {
                const std::size_t at = a - rowStart_[static_cast<std::size_t>(s) + 1];
                Vec3& fs = bufferF_[static_cast<std::size_t>(s)][at];
                Vec3& ts = bufferT_[static_cast<std::size_t>(s)][at];
                f[a] += fs;
                t[a] += ts;
                fs.setZero();
                ts.setZero();
            }
            if constexpr (Kick) {
                v[a] += (h * im[a]) * f[a];
                w[a] += (h * ii[a]) * t[a];
            }
        }
    }
}

double DemSolver::kineticEnergy() const {
    double e = 0.0;
    const auto& v = particles_.velocity();
    const auto& w = particles_.angularVelocity();
    for (std::size_t i = 0; i < particles_.size(); ++i)
        e += 0.5 * particles_.mass()[i] * v[i].squaredNorm() +
             0.5 / particles_.inverseInertia()[i] * w[i].squaredNorm();
    return e;
}

double DemSolver::elasticEnergy() const {
    double e = 0.0;
    const auto& x = particles_.position();
    const auto& r = particles_.radius();
    const auto off = list_.offsets();
    const auto nb = list_.neighbours();
    const auto hist = list_.history();
    for (std::size_t i = 0; i + 1 < off.size(); ++i) {
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            const std::uint32_t j = nb[k];
            Vec3 d = x[i] - x[j];
            box_.minimumImage(d);
            const double delta = r[i] + r[j] - d.norm();
            if (delta > 0.0)
                e += 0.5 * contact_.kn() * delta * delta +
                     0.5 * contact_.kt() * hist[k].springT.squaredNorm();
        }
    }
    return e;
}

Vec3 DemSolver::momentum() const {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < particles_.size(); ++i)
        p += particles_.mass()[i] * particles_.velocity()[i];
    return p;
}

Vec3 DemSolver::angularMomentum() const {
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        const double m = particles_.mass()[i];
        l += particles_.position()[i].cross(m * particles_.velocity()[i]) +
             particles_.angularVelocity()[i] / particles_.inverseInertia()[i];
    }
    return l;
}

}  // namespace pendular::solver
