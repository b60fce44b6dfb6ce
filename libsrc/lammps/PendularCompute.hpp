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
/// (or 0) the box volume at each evaluation. A compute made withRegion also takes [region ID],
/// the region its averages are taken over (its volume V then required).
class PendularCompute : public LAMMPS_NS::Compute {
public:
    /// style: "pendular/liquid"; fixStyle: the style the fix must have (for the messages);
    /// withRegion: the compute takes keyword region ID (then volume is required).
    PendularCompute(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg, const char* style,
                    const char* fixStyle, int size, bool withRegion = false);
    ~PendularCompute() override;

protected:
    /// The volume V of the fluxes [m³].
    double volume() const;
    /// Looks the region up again (init(): regions may have been redefined).
    void findRegion();
    /// Whether a point (mapped into the box, as pendular's averaging region does) lies in the
    /// region; true without one.
    bool inRegion(const double* point) const;
    /// Whether the pair of atoms at xi and xj (xj the image next to xi) is counted in the
    /// region: its midpoint xj + (xi − xj)/2 is, as pendular counts a pair; true without one.
    bool pairInRegion(const double* xi, const double* xj) const;

    std::string styleWords_;  // "compute pendular/liquid"
    std::string fixId_;
    std::string regionId_;  // empty: the whole box
    int region_ = -1;       // its index in domain->regions (findRegion)

private:
    double volume_ = 0.0;  // 0: the box volume
};

}  // namespace pendular::lammps
