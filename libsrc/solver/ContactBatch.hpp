// A batch of touching pairs in structure-of-arrays form, evaluated with SIMD lanes.
#pragma once

#include <cstddef>

namespace pendular::solver {

/// Touching pairs of the pair loop gathered into columns (one double per pair and quantity) so
/// that the contact law is evaluated for several pairs at once in SIMD lanes, without a branch
/// per pair. The law is the model's own kernel (each law's Kernel, e.g.
/// contact::LinearSpringDashpot::Kernel, Eqs. 2–4, on contact::ContactLane components), the code
/// the model's force() runs on one pair; tests/solver (ContactBatchTest) checks the two against
/// each other for sticking, sliding, fresh and rotating contacts. Why columns, not a call per pair:
/// docs/performance.md, "Solver" and "Pair loop in batches".
///
/// Units: SI, as in the contact models. Usage: fill the input columns of pairs 0..n−1,
/// evaluate(n), read the output columns; the spring columns are updated in place. The columns
/// sit at fixed offsets in the object, so a loop that fills or reads them needs one base
/// register for all of them.
class ContactBatch {
public:
    /// Columns. Inputs: d = x_i − x_j (minimum image) [m], r2 = |d|² [m²], sr = r_i + r_j [m],
    /// rv = v_i − v_j (image velocity included) [m/s], wi, wj [rad/s], ri, rj [m], meff [kg],
    /// s = tangential spring u_t [m] (updated in place). Outputs: f = force on i [N] (j gets −f),
    /// ti, tj = torques on i and j [N m], overlap δ [m].
    enum Column : std::size_t {
        dx,
        dy,
        dz,
        r2,
        sr,
        rvx,
        rvy,
        rvz,
        wix,
        wiy,
        wiz,
        wjx,
        wjy,
        wjz,
        ri,
        rj,
        meff,
        sx,
        sy,
        sz,
        fx,
        fy,
        fz,
        tix,
        tiy,
        tiz,
        tjx,
        tjy,
        tjz,
        overlap,
        columnCount
    };

    /// Pairs per batch: the columns (30 × 128 doubles, 30 KiB) stay in the L1 cache.
    static constexpr std::size_t capacity = 128;

    /// Start of column c (capacity entries, 64-byte aligned).
    double* operator[](Column c) { return columns_[c]; }
    const double* operator[](Column c) const { return columns_[c]; }

    /// Evaluates pairs 0..n−1 (n <= capacity) with time step dt [s] by a contact model's
    /// kernel (contact::ContactLane; instantiated in ContactBatch.cpp for each model's kernel):
    /// δ, n = d/|d|, the force and torques, and the new spring.
    template <class Kernel>
    void evaluate(const Kernel& kernel, std::size_t n, double dt);

private:
    alignas(64) double columns_[columnCount][capacity]{};
};

}  // namespace pendular::solver
