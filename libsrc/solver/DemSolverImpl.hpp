// DEM time stepping for any variant of contact laws (DemSolver.hpp): included by the sources
// that instantiate it (DemSolver.cpp for contact::ContactModel, a test for its own laws).
#pragma once

#include <omp.h>

#include <algorithm>
#include <stdexcept>

#include "solver/BodyForcePass.hpp"
#include "solver/ContactBatch.hpp"
#include "solver/ContactPass.hpp"
#include "solver/DemSolver.hpp"
#include "solver/ForcePass.hpp"
#include "solver/PairScreening.hpp"

namespace pendular::solver {

namespace demSolverDetail {
/// First particle of block t of threads equal blocks of n (the motion pass).
inline std::size_t blockStart(std::size_t n, int t, int threads) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
}
}  // namespace demSolverDetail

template <class Model>
BasicDemSolver<Model>::BasicDemSolver(core::Particles particles, core::LeesEdwardsBox box,
                                      Model contactModel, const DemSettings& settings)
    : particles_(std::move(particles)),
      box_(box),
      contact_(contactModel),
      list_(settings.skin),
      settings_(settings),
      inner_(settings.innerSkin, settings.skin) {
    if (!(settings.timeStep > 0.0))
        throw std::invalid_argument("DemSolver: time step must be positive");
    if (settings.threads < 1) throw std::invalid_argument("DemSolver: threads must be >= 1");
    if (!(settings.innerSkin >= 0.0))
        throw std::invalid_argument("DemSolver: inner skin must be >= 0");
    auto& x = particles_.position();
    auto& v = particles_.velocity();
    for (std::size_t i = 0; i < particles_.size(); ++i) box_.wrap(x[i], v[i]);
}

template <class Model>
void BasicDemSolver<Model>::setThreads(int threads) {
    if (threads < 1) throw std::invalid_argument("DemSolver: threads must be >= 1");
    settings_.threads = threads;
}

template <class Model>
void BasicDemSolver<Model>::setBridgeForces(const BridgePass& bridge) {
    bridge_ = bridge;
    if (bridge_.active()) near_.setWanted(true);
}

template <class Model>
void BasicDemSolver<Model>::setInnerSkin(double innerSkin) {
    if (!(innerSkin >= 0.0)) throw std::invalid_argument("DemSolver: inner skin must be >= 0");
    settings_.innerSkin = innerSkin;
    inner_.setSkin(innerSkin);  // select again at the next step
}

template <class Model>
int BasicDemSolver<Model>::threadCount() const {
    const auto perThread = static_cast<int>(std::min<std::size_t>(
        particles_.size() / static_cast<std::size_t>(std::max(1, settings_.minParticlesPerThread)),
        1024));
    return std::max(1, std::min(settings_.threads, perThread));
}

template <class Model>
void BasicDemSolver<Model>::updateNeighbours() {
    list_.setThreads(threadCount());
    if (list_.needsRebuild(particles_, box_, time_, range_)) rebuildNeighbours();
}

template <class Model>
void BasicDemSolver<Model>::rebuildNeighbours() {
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

template <class Model>
void BasicDemSolver<Model>::syncWithList(int threads) {
    if (list_.revision() != blocks_.revision()) {
        const auto hist = list_.history();
        touched_.resize(hist.size());
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
        for (std::size_t k = 0; k < hist.size(); ++k) touched_[k] = hist[k].touched ? 1 : 0;
    }
    syncHeld();
    if (!blocks_.sync(list_, threads)) return;
    threadStats_.assign(static_cast<std::size_t>(threads), PairStatistics{});
    while (batches_.size() < static_cast<std::size_t>(threads)) batches_.emplace_back();
    batchSlots_.resize(static_cast<std::size_t>(threads));
    for (auto& slots : batchSlots_) slots.resize(ContactBatch::capacity);
}

template <class Model>
void BasicDemSolver<Model>::syncHeld() {
    if (heldRevision_ == list_.revision() && held_.size() == list_.pairCount()) return;
    const auto hist = list_.history();
    held_.resize(hist.size());
    for (std::size_t k = 0; k < hist.size(); ++k) held_[k] = hist[k].carriesTransferState() ? 1 : 0;
    heldRevision_ = list_.revision();
}

template <class Model>
double BasicDemSolver<Model>::moveBlock(std::size_t i0, std::size_t i1, double& maxInnerOut,
                                        std::uint8_t& nonFiniteOut) {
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
    const bool innerTest = inner_.tracks(n);
    const core::LeesEdwardsBox box = box_;
    const double now = time_;
    const double length = box.length();
    const double sinceInner = now - inner_.time();
    double maxA2 = 0.0, maxInner = 0.0;
    std::uint8_t nonFinite = 0;
    for (std::size_t i = i0; i < i1; ++i) {
        const Vec3 fi = f[i], ti = t[i];
        const double hm = h * im[i], hi = h * ii[i];
        Vec3 vi = v[i] + hm * fi;
        const Vec3 wi = w[i] + hi * ti;
        Vec3 xi = x[i] + dt * vi;
        // wrap() leaves a point inside the box unchanged; skip its fmod calls then. A NaN or
        // infinite position fails the test too, and wrap() tells it (nonFinite()).
        if (!(xi.x() >= 0.0 && xi.x() < length && xi.y() >= 0.0 && xi.y() < length &&
              xi.z() >= 0.0 && xi.z() < length)) [[unlikely]]
            nonFinite |= box.wrap(xi, vi) ? 0 : 1;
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
            maxInner = std::max(maxInner, inner_.displacementSquared(i, xi, box, sinceInner));
    }
    maxInnerOut = maxInner;
    nonFiniteOut = nonFinite;
    return maxA2;
}

template <class Model>
void BasicDemSolver<Model>::step() {
    if (frozen_.frozen) {
        // A frozen bed does not move: its contacts (and their statistics) are those of the
        // first evaluation, so the pair loop runs once.
        if (!frozen_.forcesDone) {
            evaluateForces(&stats_);
            frozen_.forcesDone = true;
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
    near_.prepare(blocks_);
    threadMax_.resize(static_cast<std::size_t>(threads));
    threadNonFinite_.assign(static_cast<std::size_t>(threads), 0);
    inner_.setThreads(threads);

    // One parallel region for the motion and, unless the list must be rebuilt, the pair loop.
    const double t0 = omp_get_wtime();
    double t1 = t0;
    bool rebuild = false, selected = false;
    inner_.prepare(list_, blocks_);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int tid = threads > 1 ? omp_get_thread_num() : 0;
        threadMax_[static_cast<std::size_t>(tid)] =
            moveBlock(demSolverDetail::blockStart(n, tid, threads),
                      demSolverDetail::blockStart(n, tid + 1, threads), inner_.threadMax(tid),
                      threadNonFinite_[static_cast<std::size_t>(tid)]);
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
            const bool select =
                inner_.on() && inner_.needsSelection(inner_.maxDisplacementSquared(), list_, box_,
                                                     time_, range_, blocks_.threads());
            if (tid == 0) selected = select;
            pairRowsFor<true>(stats, tid, threads, select);
        }
    }
    for (const std::uint8_t bad : threadNonFinite_) nonFinite_ = nonFinite_ || bad != 0;
    // A lost state is not sorted into cells nor given forces: the caller stops the run.
    if (nonFinite_) return;
    double t2 = t1;
    if (rebuild) {
        rebuildNeighbours();
        t2 = omp_get_wtime();
        pairLoop<true>(stats ? &stats_ : nullptr, threads);
    } else {
        if (selected) innerSelected();
        if (stats) combineStatistics(&stats_, threads);
        if (near_.wanted()) near_.finish(steps_, list_.revision(), range_);
    }
    const double t3 = omp_get_wtime();
    timings_.motion += t1 - t0;
    timings_.neighbours += t2 - t1;
    timings_.pairs += t3 - t2;
}

template <class Model>
void BasicDemSolver<Model>::combineStatistics(PairStatistics* stats, int threads) const {
    PairStatistics sum = threadStats_[0];
    for (int s = 1; s < threads; ++s) {
        const PairStatistics& o = threadStats_[static_cast<std::size_t>(s)];
        sum.virial += o.virial;
        sum.contacts += o.contacts;
        sum.maxOverlap = std::max(sum.maxOverlap, o.maxOverlap);
        sum.capillaryForce += o.capillaryForce;
        sum.forceBridges += o.forceBridges;
    }
    *stats = sum;
}

template <class Model>
void BasicDemSolver<Model>::computeForces(PairStatistics* stats) {
    evaluateForces(stats);
}

template <class Model>
void BasicDemSolver<Model>::evaluateForces(PairStatistics* stats) {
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

template <class Model>
template <bool Kick>
void BasicDemSolver<Model>::pairLoop(PairStatistics* stats, int threads) {
    syncWithList(threads);
    near_.prepare(blocks_);
    const bool select = inner_.on();
    inner_.prepare(list_, blocks_);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int tid = threads > 1 ? omp_get_thread_num() : 0;
        pairRowsFor<Kick>(stats != nullptr, tid, threads, select);
    }
    if (select) innerSelected();
    if (stats) combineStatistics(stats, threads);
    if (near_.wanted()) near_.finish(steps_, list_.revision(), range_);
}

template <class Model>
template <bool Kick>
void BasicDemSolver<Model>::pairRowsFor(bool stats, int tid, int threads, bool select) {
    // The one dispatch on the contact model: the pair loop below is compiled for each law.
    std::visit(
        [&](const auto& model) {
            const auto law = model.kernel();
            if (stats) {
                if (near_.wanted())
                    pairRows<true, Kick, true>(law, tid, threads, select);
                else
                    pairRows<true, Kick, false>(law, tid, threads, select);
            } else {
                if (near_.wanted())
                    pairRows<false, Kick, true>(law, tid, threads, select);
                else
                    pairRows<false, Kick, false>(law, tid, threads, select);
            }
        },
        contact_);
}

template <class Model>
void BasicDemSolver<Model>::innerSelected() {
    inner_.selected(list_, time_, range_, particles_.maxRadius(), blocks_.threads());
}

template <class Model>
std::optional<neighbour::NearPairs> BasicDemSolver<Model>::nearPairs() const {
    return near_.current(steps_, list_.revision(), range_);
}

template <class Model>
template <bool Stats, bool Kick, bool Near, class Kernel>
void BasicDemSolver<Model>::pairRows(const Kernel& law, int tid, int threads, bool select) {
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
    const std::uint8_t* __restrict foreign = blocks_.foreign();
    const double dt = settings_.timeStep;
    const double h = 0.5 * dt;
    const std::size_t i0 = blocks_.start(tid);
    const std::size_t i1 = blocks_.start(tid + 1);
    PairScreening::Input screen{.x = particles_.position().data()->data(),
                                .r = particles_.radius().data(),
                                .nb = nb,
                                .rows = pairRow,
                                .touched = touched_.data(),
                                .hist = hist,
                                .box = box_,
                                .near = nullptr,
                                .nearDistance2 = nullptr,
                                .range = range_,
                                .held = held_.data(),
                                .vp = vp,
                                .wp = wp,
                                .f = f,
                                .t = t,
                                .im = im,
                                .pairEnd = off[i1],
                                .ownEnd = static_cast<std::uint32_t>(i1)};

    std::size_t nearCount = 0;
    const bool prefetch = particles_.size() >= settings_.minParticlesToPrefetch;
    if constexpr (Near) {
        screen.near = near_.block(tid);
        screen.nearDistance2 = near_.distanceBlock(tid);
    }
    // Forces on particles beyond this thread's block go to its buffers.
    Vec3* __restrict bf = blocks_.forceBuffer(tid);
    Vec3* __restrict bt = blocks_.torqueBuffer(tid);
    ContactBatch& batch = batches_[static_cast<std::size_t>(tid)];
    std::uint32_t* __restrict slotOf = batchSlots_[static_cast<std::size_t>(tid)].data();

    // The pairs screened: every pair of the block, or its inner pairs (selected first when
    // the particles may have moved too far since the last selection).
    const std::uint32_t kBegin = off[i0], kEnd = off[i1];
    const std::uint32_t* slots = nullptr;
    std::size_t qBegin = kBegin, qEnd = kEnd;
    if (inner_.on()) {
        if (select)
            inner_.select(tid, screen, kBegin, kEnd, i0, i1, particles_.position().data(), range_);
        slots = inner_.slots(tid);
        qBegin = 0;
        qEnd = inner_.count(tid);
    }
    screen.pairEnd = static_cast<std::uint32_t>(qEnd);

    // The force passes, in the order they add their forces: contact, bridge forces (on the
    // bridged pairs among the near pairs), body forces.
    ContactPass<Stats, Kernel> contact(law,
                                       {.off = off,
                                        .rows = pairRow,
                                        .nb = nb,
                                        .hist = hist,
                                        .vp = vp,
                                        .wp = wp,
                                        .r = screen.r,
                                        .im = im,
                                        .f = f,
                                        .t = t,
                                        .bf = bf,
                                        .bt = bt,
                                        .ownEnd = static_cast<std::uint32_t>(i1),
                                        .dt = dt},
                                       batch, slotOf);
    BridgePass::Sums bridgeSums;
    BridgePass::Rows bridges(bridge_, Near && bridge_.active(),
                             {.x = screen.x,
                              .r = screen.r,
                              .rows = pairRow,
                              .nb = nb,
                              .hist = hist,
                              .vp = vp,
                              .box = screen.box},
                             f, bf, static_cast<std::uint32_t>(i1), Stats ? &bridgeSums : nullptr);
    BodyForcePass body(bodyAcceleration_, particles_.mass().data(), f);
    ForcePasses passes(contact, bridges, body);
    // A row is done when every pass is: its particle forces, then its second half kick.
    auto rowDone = [&](std::size_t i) {
        passes.particle(i);
        if constexpr (Kick) {
            v[i] += (h * im[i]) * f[i];
            w[i] += (h * ii[i]) * t[i];
        }
    };

    std::size_t done = i0;  // rows before this one are done
    for (std::size_t q = qBegin; q < qEnd;) {
        // Batches of consecutive pairs; a row may span several batches.
        const std::size_t q1 = std::min(qEnd, q + ContactBatch::capacity);
        const std::size_t nearBegin = nearCount;
        const std::size_t m = prefetch ? PairScreening::screen<Near, true>(screen, slots, q, q1,
                                                                           batch, slotOf, nearCount)
                                       : PairScreening::screen<Near, false>(
                                             screen, slots, q, q1, batch, slotOf, nearCount);
        passes.batch(
            {.touching = m, .near = screen.near + nearBegin, .nearCount = nearCount - nearBegin});
        q = q1;
        // Every pair before slot kDone is done.
        const std::uint32_t kDone =
            q < qEnd ? (slots ? slots[q] : static_cast<std::uint32_t>(q)) : kEnd;
        passes.complete(kDone);
        // Rows before these only add to higher rows, so the force of a row whose pairs are all
        // done is complete, unless a pair of an earlier block reaches it (that waits for the
        // buffers).
        for (; done < i1 && off[done + 1] <= kDone; ++done)
            if (!foreign[done]) rowDone(done);
    }
    passes.finish();
    for (; done < i1; ++done)  // rows without pairs after the last batch
        if (!foreign[done]) rowDone(done);
    if constexpr (Stats) {
        PairStatistics local;
        local.virial = contact.sums().virial + bridgeSums.virial;
        local.contacts = contact.sums().contacts;
        local.maxOverlap = contact.sums().maxOverlap;
        local.capillaryForce = bridgeSums.capillary;
        local.forceBridges = bridgeSums.bridges;
        threadStats_[static_cast<std::size_t>(tid)] = local;
    }
    if constexpr (Near) near_.setCount(tid, nearCount);
    if (threads > 1) {
#pragma omp barrier
        // Add what the earlier blocks put into their buffers, in block order, for the particles
        // they reach; these are shared out among all threads.
        blocks_.reduce(tid, f, t, rowDone);
    }
}

}  // namespace pendular::solver
