// The pair loop's kernels before the contact law: screening, inner-pair selection, gathering.
#include "solver/PairScreening.hpp"

namespace pendular::solver {

template <bool Near, bool Prefetch>
std::size_t PairScreening::screen(const Input& in, const std::uint32_t* __restrict slots,
                                  std::size_t q0, std::size_t q1, ContactBatch& batch,
                                  std::uint32_t* __restrict slot, std::size_t& nearCount) {
    using B = ContactBatch;
    const double* __restrict x = in.x;
    const double* __restrict r = in.r;
    const std::uint32_t* __restrict nb = in.nb;
    const std::uint32_t* __restrict rows = in.rows;
    std::uint8_t* __restrict touched = in.touched;
    const auto box = in.box;  // a local copy: its fields stay in registers
    const double imageVelocity = box.imageVelocity();
    std::uint32_t* __restrict near = in.near;
    double* __restrict nearD2 = in.nearDistance2;
    const std::uint8_t* __restrict held = in.held;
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
        const double sy = box.batchMinimumImage(dx, dy, dz);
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
            nearD2[nn] = dd;
            nn += (dd <= reach * reach * (1.0 + 1e-9)) | (held[k] != 0) ? 1u : 0u;
        }
    }
    nearCount = nn;
    return m;
}

std::size_t PairScreening::selectInner(const Input& in, std::uint32_t k0, std::uint32_t k1,
                                       double cut, std::uint32_t* __restrict o) {
    const double* __restrict x = in.x;
    const double* __restrict r = in.r;
    const std::uint32_t* __restrict nb = in.nb;
    const std::uint32_t* __restrict rows = in.rows;
    const auto box = in.box;  // a local copy: its fields stay in registers
    std::size_t m = 0;
    for (std::uint32_t k = k0; k < k1; ++k) {
        const std::size_t a = rows[k], b = nb[k];
        double dx = x[3 * a] - x[3 * b], dy = x[3 * a + 1] - x[3 * b + 1],
               dz = x[3 * a + 2] - x[3 * b + 2];
        box.batchMinimumImage(dx, dy, dz);
        const double reach = r[a] + r[b] + cut;
        const bool inside = (dx * dx + dy * dy + dz * dz < reach * reach) | (in.held[k] != 0);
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

void PairScreening::gather(std::size_t m, ContactBatch& batch, const std::uint32_t* __restrict slot,
                           const std::uint32_t* __restrict rows, const std::uint32_t* __restrict nb,
                           const Vec3* __restrict vp, const Vec3* __restrict wp,
                           const double* __restrict r, const double* __restrict im,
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

template std::size_t PairScreening::screen<false, false>(const Input&, const std::uint32_t*,
                                                         std::size_t, std::size_t, ContactBatch&,
                                                         std::uint32_t*, std::size_t&);
template std::size_t PairScreening::screen<false, true>(const Input&, const std::uint32_t*,
                                                        std::size_t, std::size_t, ContactBatch&,
                                                        std::uint32_t*, std::size_t&);
template std::size_t PairScreening::screen<true, false>(const Input&, const std::uint32_t*,
                                                        std::size_t, std::size_t, ContactBatch&,
                                                        std::uint32_t*, std::size_t&);
template std::size_t PairScreening::screen<true, true>(const Input&, const std::uint32_t*,
                                                       std::size_t, std::size_t, ContactBatch&,
                                                       std::uint32_t*, std::size_t&);

}  // namespace pendular::solver
