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
    if (!(settings.timeStep > 0.0)) throw std::invalid_argument("DemSolver: time step must be positive");
    if (settings.threads < 1) throw std::invalid_argument("DemSolver: threads must be >= 1");
    auto& x = particles_.position();
    auto& v = particles_.velocity();
    for (std::size_t i = 0; i < particles_.size(); ++i) box_.wrap(x[i], v[i]);
}


void DemSolver::setThreads(int threads) {
    if (threads < 1) throw std::invalid_argument("DemSolver: threads must be >= 1");
    settings_.threads = threads;
}

int DemSolver::threadCount() const {
    const auto perThread = static_cast<int>(std::min<std::size_t>(
        particles_.size() / static_cast<std::size_t>(std::max(1, settings_.minParticlesPerThread)), 1024));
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
        for (std::size_t k = 0; k < hist.size(); ++k) touched_[k] = hist[k].touched ? 1 : 0;
    }
    if (!newList && threads == syncedThreads_ && rowStart_.size() == static_cast<std::size_t>(threads) + 1)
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
        rowStart_[static_cast<std::size_t>(t)] =
            std::max(rowStart_[static_cast<std::size_t>(t) - 1], static_cast<std::size_t>(it - off.begin()));
    }
    bufferF_.resize(static_cast<std::size_t>(threads));
    bufferT_.resize(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) {
        const std::size_t len = n - rowStart_[static_cast<std::size_t>(t) + 1];
        bufferF_[static_cast<std::size_t>(t)].assign(len, Vec3::Zero());
        bufferT_[static_cast<std::size_t>(t)].assign(len, Vec3::Zero());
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
    // Batches of about batchSize pairs (a batch's columns stay in L1), at least a whole row.
    std::size_t longest = 0;
    for (std::size_t i = 0; i < n; ++i) longest = std::max<std::size_t>(longest, off[i + 1] - off[i]);
    const std::size_t capacity = std::max<std::size_t>(batchSize, longest);
    while (batches_.size() < static_cast<std::size_t>(threads)) batches_.emplace_back(contact_);
    batchSlots_.resize(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) {
        batches_[static_cast<std::size_t>(t)].reserve(capacity);
        batchSlots_[static_cast<std::size_t>(t)].resize(batches_[static_cast<std::size_t>(t)].capacity());
    }
    syncedRevision_ = list_.revision();
    syncedThreads_ = threads;
}

double DemSolver::moveBlock(std::size_t i0, std::size_t i1) {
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
    const core::LeesEdwardsBox box = box_;
    const double now = time_;
    const double length = box.length();
    double maxA2 = 0.0;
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
    }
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
    threadMax_.resize(static_cast<std::size_t>(threads));

    // One parallel region for the motion and, unless the list must be rebuilt, the pair loop.
    const double t0 = omp_get_wtime();
    double t1 = t0;
    bool rebuild = false;
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int tid = threads > 1 ? omp_get_thread_num() : 0;
        threadMax_[static_cast<std::size_t>(tid)] =
            moveBlock(blockStart(n, tid, threads), blockStart(n, tid + 1, threads));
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
            if (stats)
                pairRows<true, true>(tid, threads);
            else
                pairRows<false, true>(tid, threads);
        }
    }
    double t2 = t1;
    if (rebuild) {
        rebuildNeighbours();
        t2 = omp_get_wtime();
        if (stats)
            pairLoop<true, true>(&stats_, threads);
        else
            pairLoop<false, true>(nullptr, threads);
    } else if (stats) {
        combineStatistics(&stats_, threads);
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
    if (stats)
        pairLoop<true, false>(stats, threadCount());
    else
        pairLoop<false, false>(nullptr, threadCount());
}

template <bool Stats, bool Kick>
void DemSolver::pairLoop(PairStatistics* stats, int threads) {
    syncWithList(threads);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int tid = threads > 1 ? omp_get_thread_num() : 0;
        pairRows<Stats, Kick>(tid, threads);
    }
    if constexpr (Stats) combineStatistics(stats, threads);
}

template <bool Stats, bool Kick>
void DemSolver::pairRows(int tid, int threads) {
    using B = ContactBatch;
    const Vec3* __restrict x = particles_.position().data();
    const Vec3* __restrict vp = vPred_.data();
    const Vec3* __restrict wp = wPred_.data();
    const double* __restrict r = particles_.radius().data();
    const double* __restrict im = particles_.inverseMass().data();
    const double* __restrict ii = particles_.inverseInertia().data();
    const std::uint32_t* __restrict off = list_.offsets().data();
    const std::uint32_t* __restrict nb = list_.neighbours().data();
    neighbour::PairHistory* __restrict hist = list_.history().data();
    std::uint8_t* __restrict touched = touched_.data();
    Vec3* __restrict f = particles_.force().data();
    Vec3* __restrict t = particles_.torque().data();
    Vec3* __restrict v = particles_.velocity().data();
    Vec3* __restrict w = particles_.angularVelocity().data();
    const double dt = settings_.timeStep;
    const double h = 0.5 * dt;
    const core::LeesEdwardsBox box = box_;

    const std::size_t i0 = rowStart_[static_cast<std::size_t>(tid)];
    const std::size_t i1 = rowStart_[static_cast<std::size_t>(tid) + 1];
    // Forces on particles beyond this thread's block go to its buffers.
    Vec3* __restrict bf = bufferF_[static_cast<std::size_t>(tid)].data();
    Vec3* __restrict bt = bufferT_[static_cast<std::size_t>(tid)].data();
    ContactBatch& batch = batches_[static_cast<std::size_t>(tid)];
    std::uint32_t* __restrict slotOf = batchSlots_[static_cast<std::size_t>(tid)].data();
    const std::uint32_t* __restrict pairRow = list_.pairRows().data();
    const std::uint8_t* __restrict foreign = foreign_.data();
    double* __restrict Dx = batch[B::dx];
    double* __restrict Dy = batch[B::dy];
    double* __restrict Dz = batch[B::dz];
    double* __restrict R2 = batch[B::r2];
    double* __restrict Sr = batch[B::sr];
    double* __restrict Rvx = batch[B::rvx];
    double* __restrict Rvy = batch[B::rvy];
    double* __restrict Rvz = batch[B::rvz];
    double* __restrict Wix = batch[B::wix];
    double* __restrict Wiy = batch[B::wiy];
    double* __restrict Wiz = batch[B::wiz];
    double* __restrict Wjx = batch[B::wjx];
    double* __restrict Wjy = batch[B::wjy];
    double* __restrict Wjz = batch[B::wjz];
    double* __restrict Ri = batch[B::ri];
    double* __restrict Rj = batch[B::rj];
    double* __restrict Meff = batch[B::meff];
    double* __restrict Sx = batch[B::sx];
    double* __restrict Sy = batch[B::sy];
    double* __restrict Sz = batch[B::sz];
    const double* __restrict Fx = batch[B::fx];
    const double* __restrict Fy = batch[B::fy];
    const double* __restrict Fz = batch[B::fz];
    const double* __restrict Tix = batch[B::tix];
    const double* __restrict Tiy = batch[B::tiy];
    const double* __restrict Tiz = batch[B::tiz];
    const double* __restrict Tjx = batch[B::tjx];
    const double* __restrict Tjy = batch[B::tjy];
    const double* __restrict Tjz = batch[B::tjz];
    const double* __restrict Overlap = batch[B::overlap];
    const std::size_t capacity = batch.capacity();

    PairStatistics local;
    std::size_t i = i0;
    while (i < i1) {
        // 1. Screen whole rows into the batch without branching on contact (about half the
        //    pairs of a dense bed touch, so a branch would mispredict often): every pair is
        //    written at slot m, and m advances only for a touching pair.
        const std::size_t rowsFrom = i;
        while (i < i1 && off[i + 1] - off[rowsFrom] <= capacity) ++i;
        std::size_t m = 0;
        const double* __restrict X = x->data();
        const double length = box.length(), halfLength = 0.5 * length;
        const double shift = box.offset(), imageVelocity = box.imageVelocity();
        for (std::uint32_t k = off[rowsFrom]; k < off[i]; ++k) {
            const std::size_t a = 3 * std::size_t{pairRow[k]}, b = 3 * std::size_t{nb[k]};
            double ddx = X[a] - X[b], ddy = X[a + 1] - X[b + 1], ddz = X[a + 2] - X[b + 2];
            // LeesEdwardsBox::minimumImage without branches (the same operations: ±1 and 0
            // factors make the shifts exact).
            const double sy = ddy > halfLength ? 1.0 : (ddy < -halfLength ? -1.0 : 0.0);
            ddy -= sy * length;
            ddx -= sy * shift;
            const double dvx = -sy * imageVelocity;
            ddx -= ddx > halfLength ? length : (ddx < -halfLength ? -length : 0.0);
            ddx -= ddx > halfLength ? length : (ddx < -halfLength ? -length : 0.0);
            ddz -= ddz > halfLength ? length : (ddz < -halfLength ? -length : 0.0);
            const double sum = r[pairRow[k]] + r[nb[k]];
            const double dd = ddx * ddx + ddy * ddy + ddz * ddz;
            Dx[m] = ddx;
            Dy[m] = ddy;
            Dz[m] = ddz;
            R2[m] = dd;
            Sr[m] = sum;
            Rvx[m] = dvx;
            slotOf[m] = k;
            const bool in = dd < sum * sum;
            m += in ? 1u : 0u;
            if (touched[k] && !in) [[unlikely]] {
                hist[k].touched = false;
                hist[k].springT.setZero();
            }
            touched[k] = in ? 1 : 0;
        }
        // 2. Gather what the contacts need.
        for (std::size_t q = 0; q < m; ++q) {
            const std::uint32_t a = pairRow[slotOf[q]], b = nb[slotOf[q]];
            const Vec3 rv = vp[a] - vp[b];
            Rvx[q] = rv.x() + Rvx[q];
            Rvy[q] = rv.y();
            Rvz[q] = rv.z();
            Wix[q] = wp[a].x();
            Wiy[q] = wp[a].y();
            Wiz[q] = wp[a].z();
            Wjx[q] = wp[b].x();
            Wjy[q] = wp[b].y();
            Wjz[q] = wp[b].z();
            Ri[q] = r[a];
            Rj[q] = r[b];
            Meff[q] = 1.0 / (im[a] + im[b]);
            const Vec3& u = hist[slotOf[q]].springT;
            Sx[q] = u.x();
            Sy[q] = u.y();
            Sz[q] = u.z();
        }
        // 3. The contact law in SIMD lanes.
        batch.evaluate(m, dt);
        // 4. Scatter in list order: the sums are those of a plain row-by-row loop.
        std::size_t row = i1;
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        for (std::size_t q = 0; q < m; ++q) {
            const std::uint32_t a = pairRow[slotOf[q]], b = nb[slotOf[q]];
            neighbour::PairHistory& hk = hist[slotOf[q]];
            hk.touched = true;
            hk.springT = Vec3(Sx[q], Sy[q], Sz[q]);
            if (a != row) {
                if (row != i1) {
                    f[row] += fi;
                    t[row] += ti;
                }
                row = a;
                fi.setZero();
                ti.setZero();
            }
            const Vec3 fq(Fx[q], Fy[q], Fz[q]);
            const Vec3 tj(Tjx[q], Tjy[q], Tjz[q]);
            fi += fq;
            ti += Vec3(Tix[q], Tiy[q], Tiz[q]);
            if (b < i1) {
                f[b] -= fq;
                t[b] += tj;
            } else {
                bf[b - i1] -= fq;
                bt[b - i1] += tj;
            }
            if constexpr (Stats) {
                local.virial += Vec3(Dx[q], Dy[q], Dz[q]) * fq.transpose();
                ++local.contacts;
                local.maxOverlap = std::max(local.maxOverlap, Overlap[q]);
            }
        }
        if (row != i1) {
            f[row] += fi;
            t[row] += ti;
        }
        // Rows before these only add to higher rows, so the forces of these rows are complete
        // unless a pair of an earlier block reaches them (those wait for the buffers).
        if constexpr (Kick) {
            for (std::size_t a = rowsFrom; a < i; ++a) {
                if (foreign[a]) continue;
                v[a] += (h * im[a]) * f[a];
                w[a] += (h * ii[a]) * t[a];
            }
        }
    }
    if constexpr (Stats) threadStats_[static_cast<std::size_t>(tid)] = local;
    if (threads > 1) {
#pragma omp barrier
        // Add what the earlier blocks put into their buffers, in block order, for the particles
        // they reach; these are shared out among all threads.
        const std::size_t nf = foreignList_.size();
        const std::size_t q0 = nf * static_cast<std::size_t>(tid) / static_cast<std::size_t>(threads);
        const std::size_t q1 = nf * static_cast<std::size_t>(tid + 1) / static_cast<std::size_t>(threads);
        for (std::size_t q = q0; q < q1; ++q) {
            const std::size_t a = foreignList_[q];
            for (int s = 0; s + 1 < threads && rowStart_[static_cast<std::size_t>(s) + 1] <= a; ++s) {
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
