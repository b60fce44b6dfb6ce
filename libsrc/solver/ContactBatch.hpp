// A batch of touching pairs in structure-of-arrays form, evaluated with SIMD lanes.
#pragma once

#include <cstddef>
#include <vector>

#include "contact/LinearSpringDashpot.hpp"

namespace pendular::solver {

/// Touching pairs of the pair loop gathered into columns (one double per pair and quantity) so
/// that the linear spring–dashpot law (contact::LinearSpringDashpot, Eqs. 2–4) is evaluated
/// for several pairs at once in SIMD lanes, without a branch per pair: the tangent-plane
/// rotation of the spring and the Coulomb truncation are lane-wise selects. The equations, and
/// their order of operations, are those of LinearSpringDashpot::force; tests/solver
/// (ContactBatchTest) checks the two against each other to round-off for sticking, sliding,
/// fresh and rotating contacts. Why a second form: the scalar force() costs about 13
/// dependent divisions and square roots per contact and an unpredictable sliding branch, which
/// bound the dense (φ = 0.64) shear benchmark (docs/performance.md).
///
/// Units: SI, as in LinearSpringDashpot. Usage: fill the input columns of pairs 0..n−1,
/// evaluate(n), read the output columns; the spring columns are updated in place.
class ContactBatch {
public:
    /// Columns. Inputs: d = x_i − x_j (minimum image) [m], r2 = |d|² [m²], sr = r_i + r_j [m],
    /// rv = v_i − v_j (image velocity included) [m/s], wi, wj [rad/s], ri, rj [m], meff [kg],
    /// s = tangential spring u_t [m] (updated in place). Outputs: f = force on i [N] (j gets −f),
    /// ti, tj = torques on i and j [N m], overlap δ [m].
    enum Column : std::size_t {
        dx, dy, dz, r2, sr,
        rvx, rvy, rvz,
        wix, wiy, wiz,
        wjx, wjy, wjz,
        ri, rj, meff,
        sx, sy, sz,
        fx, fy, fz,
        tix, tiy, tiz,
        tjx, tjy, tjz,
        overlap,
        columnCount
    };

    explicit ContactBatch(const contact::LinearSpringDashpot& model, std::size_t capacity = 0);
    /// A copy has the same model and capacity, freshly aligned columns and no contents.
    ContactBatch(const ContactBatch& other);
    ContactBatch& operator=(const ContactBatch& other);
    ContactBatch(ContactBatch&&) noexcept = default;
    ContactBatch& operator=(ContactBatch&&) noexcept = default;

    /// Room for at least capacity pairs (existing contents are lost).
    void reserve(std::size_t capacity);
    std::size_t capacity() const { return capacity_; }

    /// Start of column c (capacity() entries, 64-byte aligned).
    double* operator[](Column c) { return data_.data() + offset_ + c * stride_; }
    const double* operator[](Column c) const { return data_.data() + offset_ + c * stride_; }

    /// Evaluates pairs 0..n−1 (n <= capacity()) with time step dt [s]: δ, n = d/|d|, the force
    /// and torques, and the new spring (Eqs. 2–4, see LinearSpringDashpot::force).
    void evaluate(std::size_t n, double dt);

private:
    double kn_, kt_, betaN_, betaT_, friction_;
    std::size_t capacity_ = 0, stride_ = 0, offset_ = 0;
    std::vector<double> data_;
};

}  // namespace pendular::solver
