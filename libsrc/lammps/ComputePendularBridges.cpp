// compute ID group pendular/bridges FIX-ID (docs/lammps.md).
#include "lammps/ComputePendularBridges.hpp"

#include <atom.h>
#include <error.h>
#include <memory.h>
#include <update.h>

#include "lammps/FixPendularLiquid.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

namespace {
constexpr const char* styleWords = "compute pendular/bridges";
constexpr int columns = 3;
}  // namespace

ComputePendularBridges::ComputePendularBridges(LAMMPS* lmp, int narg, char** arg)
    : Compute(lmp, narg, arg) {
    if (narg != 4)
        error->all(FLERR, std::string(styleWords) +
                              ": expected the ID of a pendular/liquid fix and nothing else "
                              "(compute ID group pendular/bridges FIX-ID)");
    fixId_ = arg[3];
    fix_ = PendularFix::find<FixPendularLiquid>(lmp, fixId_, styleWords);
    local_flag = 1;
    size_local_rows = 0;
    size_local_cols = columns;
}

ComputePendularBridges::~ComputePendularBridges() { memory->destroy(array_local); }

void ComputePendularBridges::init() {
    fix_ = PendularFix::find<FixPendularLiquid>(lmp, fixId_, styleWords);
}

void ComputePendularBridges::compute_local() {
    invoked_local = update->ntimestep;
    const auto& slots = fix_->pairSlots();
    const auto state = fix_->pairState();
    int n = 0;
    for (std::size_t k = 0; k < state.size(); ++k) n += state[k].hasBridge && fix_->countsPair(k);
    if (n > rows_) {
        memory->destroy(array_local);
        memory->create(array_local, n, columns, "pendular/bridges:array_local");
        rows_ = n;
    }
    size_local_rows = n;
    int row = 0;
    for (std::size_t k = 0; k < state.size(); ++k) {
        if (!state[k].hasBridge || !fix_->countsPair(k)) continue;
        array_local[row][0] = static_cast<double>(atom->tag[slots.first[k]]);
        array_local[row][1] = static_cast<double>(atom->tag[slots.second[k]]);
        array_local[row][2] = state[k].bridgeVolume;
        ++row;
    }
}

double ComputePendularBridges::memory_usage() {
    return static_cast<double>(rows_) * columns * sizeof(double);
}

}  // namespace pendular::lammps
