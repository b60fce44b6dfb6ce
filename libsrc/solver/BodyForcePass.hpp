// The body force pass: a uniform acceleration (gravity) on every particle of the pair loop's rows.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/Vector.hpp"
#include "solver/ForcePass.hpp"

namespace pendular::solver {

/// One thread's body forces (a ForcePass): f_i += m_i g on each row of its block once the row's
/// pair forces are done, before its second half kick; no torque, and no part in the virial
/// (an external field). With g = 0 (the default) it does nothing at all, so that a run without
/// gravity is bit for bit what it was.
class BodyForcePass {
public:
    /// g [m/s²], the masses and the forces it adds to.
    BodyForcePass(const Vec3& acceleration, const double* mass, Vec3* f)
        : g_(acceleration), on_(!acceleration.isZero(0.0)), mass_(mass), f_(f) {}

    void batch(const PairBatch&) {}
    void complete(std::uint32_t) {}
    void particle(std::size_t i) {
        if (on_) f_[i] += mass_[i] * g_;
    }
    void finish() {}

private:
    Vec3 g_;
    bool on_;
    const double* mass_;
    Vec3* f_;
};

}  // namespace pendular::solver
