// The contact force pass: the contact law on the touching pairs of each batch of the pair loop.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "core/Vector.hpp"
#include "neighbour/PairHistory.hpp"
#include "solver/ContactBatch.hpp"
#include "solver/ForcePass.hpp"
#include "solver/PairScreening.hpp"

namespace pendular::solver {

/// One thread's contact forces (a ForcePass): the touching pairs of a batch are gathered into
/// the thread's ContactBatch, evaluated with the law's kernel in SIMD lanes and scattered in
/// list order. The force on row i of its own pairs is summed apart and added when the row's
/// pairs are done, so that a row's sum runs over its pairs in list order whatever the batches
/// (and does not depend on which pairs are screened); j receives −f at once, in f for a row of
/// the block and in the block's buffer beyond it. With Stats, the virial Σ r_ij ⊗ f_ij, the
/// contacts and the largest overlap are added up.
template <bool Stats, class Kernel>
class ContactPass {
public:
    /// The pair loop's arrays and the thread's block [.., ownEnd).
    struct Input {
        const std::uint32_t* off;   ///< the list's row offsets
        const std::uint32_t* rows;  ///< i of each listed pair
        const std::uint32_t* nb;    ///< j of each listed pair
        neighbour::PairHistory* hist;
        const Vec3* vp;        ///< predicted velocities
        const Vec3* wp;        ///< predicted angular velocities
        const double* r;       ///< radii
        const double* im;      ///< inverse masses
        Vec3* f;               ///< forces
        Vec3* t;               ///< torques
        Vec3* bf;              ///< the block's force buffer (particles >= ownEnd)
        Vec3* bt;              ///< the block's torque buffer
        std::uint32_t ownEnd;  ///< end of the block's rows
        double dt;
    };
    /// What the pass adds up with Stats.
    struct Sums {
        Mat3 virial = Mat3::Zero();
        std::size_t contacts = 0;
        double maxOverlap = 0.0;
    };

    ContactPass(const Kernel& law, const Input& in, ContactBatch& batch, std::uint32_t* slotOf)
        : law_(law), in_(in), batch_(batch), slotOf_(slotOf), row_(in.ownEnd) {}

    void batch(const PairBatch& b) {
        using B = ContactBatch;
        const std::size_t m = b.touching;
        ContactBatch& batch = batch_;
        const std::uint32_t* __restrict slotOf = slotOf_;
        const std::uint32_t* __restrict pairRow = in_.rows;
        const std::uint32_t* __restrict nb = in_.nb;
        neighbour::PairHistory* __restrict hist = in_.hist;
        Vec3* __restrict f = in_.f;
        Vec3* __restrict t = in_.t;
        Vec3* __restrict bf = in_.bf;
        Vec3* __restrict bt = in_.bt;
        const std::uint32_t i1 = in_.ownEnd;
        PairScreening::gather(m, batch, slotOf, pairRow, nb, in_.vp, in_.wp, in_.r, in_.im, hist);
        batch.evaluate(law_, m, in_.dt);
        // Scatter in list order: the force on i of its pairs is summed first.
        std::size_t row = row_;
        Vec3 fi = fi_, ti = ti_;
        for (std::size_t c = 0; c < m; ++c) {
            const std::uint32_t a = pairRow[slotOf[c]], j = nb[slotOf[c]];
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
            if (j < i1) {
                f[j] -= fq;
                t[j] += tj;
            } else {
                bf[j - i1] -= fq;
                bt[j - i1] += tj;
            }
            if constexpr (Stats) {
                sums_.virial +=
                    Vec3(batch[B::dx][c], batch[B::dy][c], batch[B::dz][c]) * fq.transpose();
                ++sums_.contacts;
                sums_.maxOverlap = std::max(sums_.maxOverlap, batch[B::overlap][c]);
            }
        }
        row_ = row;
        fi_ = fi;
        ti_ = ti;
    }

    /// Adds the row sum when the row's pairs are all before kDone.
    void complete(std::uint32_t kDone) {
        if (row_ != in_.ownEnd && in_.off[row_ + 1] <= kDone) flush();
    }
    void particle(std::size_t) {}
    void finish() {
        if (row_ != in_.ownEnd) flush();
    }

    const Sums& sums() const { return sums_; }

private:
    void flush() {
        in_.f[row_] += fi_;
        in_.t[row_] += ti_;
        row_ = in_.ownEnd;
        fi_.setZero();
        ti_.setZero();
    }

    const Kernel law_;  // by value: the coefficients stay in registers
    Input in_;
    ContactBatch& batch_;
    std::uint32_t* slotOf_;
    // The row whose own pairs are being summed (ownEnd: none), and their sums so far.
    std::size_t row_;
    Vec3 fi_ = Vec3::Zero(), ti_ = Vec3::Zero();
    Sums sums_;
};

}  // namespace pendular::solver
