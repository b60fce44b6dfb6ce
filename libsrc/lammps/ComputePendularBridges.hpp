// compute ID group pendular/bridges FIX-ID: the bridges of a pendular/liquid fix as a local
// array, for dump local (and utilities/lammpsToVTK).
#pragma once

// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <compute.h>
// clang-format on

#include <string>

namespace pendular::lammps {

class FixPendularLiquid;

/// Local array with one row per bridge of the fix's pairs (every bridge once over all ranks:
/// on the rank that owns its atom of the lower ID), 3 columns: the two atom IDs (lower first)
/// and V_b [m³] (docs/lammps.md).
class ComputePendularBridges : public LAMMPS_NS::Compute {
public:
    static constexpr const char* styleName = "pendular/bridges";

    ComputePendularBridges(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~ComputePendularBridges() override;

    void init() override;
    void compute_local() override;
    double memory_usage() override;

private:
    std::string fixId_;
    FixPendularLiquid* fix_ = nullptr;
    int rows_ = 0;  // allocated rows of array_local
};

}  // namespace pendular::lammps
