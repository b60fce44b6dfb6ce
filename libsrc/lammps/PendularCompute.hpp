// What pendular's global computes share: the fix they read, keyword volume, the vector.
#pragma once

// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <compute.h>
// clang-format on

#include <string>

namespace pendular::lammps {

/// compute ID group STYLE FIX-ID [volume V]: a global vector of `size` values for thermo_style
/// and fix ave/time, computed from the fix of ID FIX-ID. V [m³] divides the fluxes; default
/// (or 0) the box volume at each evaluation.
class PendularCompute : public LAMMPS_NS::Compute {
public:
    /// style: "pendular/liquid"; fixStyle: the style the fix must have (for the messages).
    PendularCompute(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg, const char* style,
                    const char* fixStyle, int size);
    ~PendularCompute() override;

protected:
    /// The volume V of the fluxes [m³].
    double volume() const;

    std::string styleWords_;  // "compute pendular/liquid"
    std::string fixId_;

private:
    double volume_ = 0.0;  // 0: the box volume
};

}  // namespace pendular::lammps
