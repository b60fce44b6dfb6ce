// compute ID group pendular/heat FIX-ID (docs/lammps.md).
#include "lammps/ComputePendularHeat.hpp"

#include <atom.h>
#include <domain.h>
#include <group.h>
#include <region.h>
#include <update.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "lammps/FixPendularHeat.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

ComputePendularHeat::ComputePendularHeat(LAMMPS* lmp, int narg, char** arg)
    : PendularCompute(lmp, narg, arg, styleName, "pendular/heat", size, true) {
    fix_ = PendularFix::find<FixPendularHeat>(lmp, fixId_, styleWords_);
}

void ComputePendularHeat::init() {
    fix_ = PendularFix::find<FixPendularHeat>(lmp, fixId_, styleWords_);
    findRegion();
}

void ComputePendularHeat::compute_vector() {
    invoked_vector = update->ntimestep;
    const int nlocal = atom->nlocal;
    const int* mask = atom->mask;
    const int fixBit = group->bitmask[fix_->igroup];
    double** x = atom->x;
    const double* r = atom->radius;
    const auto theta = fix_->temperatures();
    const auto& pairs = fix_->pairList();
    const auto rates = fix_->rates();
    // Rates of the last step, if they belong to the current slots (not before the first step).
    const bool withRates = rates.size() == pairs.size();

    // Local sums: N_p, Σ θ (the region's atoms), contacts, q_cond (the region's pairs),
    // contacts to atoms of other ranks (all).
    double s[7] = {};
    std::unordered_set<tagint> owned;
    for (int i = 0; i < nlocal; ++i) owned.insert(atom->tag[i]);
    double extreme[2] = {std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity()};  // min θ, −max θ
    if (region_ >= 0) domain->regions[region_]->prematch();
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & fixBit)) continue;
        const double t = theta[static_cast<std::size_t>(i)];
        extreme[0] = std::min(extreme[0], t);
        extreme[1] = std::min(extreme[1], -t);
        if (!inRegion(x[i])) continue;
        s[0] += 1.0;
        s[1] += t;
    }
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        if (!fix_->countsPair(k)) continue;
        const int i = static_cast<int>(pairs.first(k)), j = static_cast<int>(pairs.second(k));
        double d[3], d2 = 0.0;
        for (int c = 0; c < 3; ++c) {
            d[c] = x[i][c] - x[j][c];
            d2 += d[c] * d[c];
        }
        const bool contact = std::sqrt(d2) < r[i] + r[j];
        if (contact && !owned.contains(atom->tag[j])) s[6] += 1.0;  // j: a ghost of another rank
        if (!pairInRegion(x[i], x[j])) continue;  // Z_c and q_cond: the region's pairs
        if (contact) s[2] += 1.0;
        if (withRates)
            for (int c = 0; c < 3; ++c) s[3 + c] += rates[k] * d[c];
    }
    double g[7], e[2];
    MPI_Allreduce(s, g, 7, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(extreme, e, 2, MPI_DOUBLE, MPI_MIN, world);

    const Reservoirs::Books b = fix_->books();
    const double energy = fix_->thermalEnergy();
    const double volume = this->volume();
    const double scale = std::max({b.initial + b.injected, fix_->atomEnergy(), 1e-300});
    vector[0] = energy;
    vector[1] = b.injected;
    vector[2] = b.removed;
    vector[3] = std::abs(energy - (b.initial + b.injected - b.removed)) / scale;
    for (int c = 0; c < 3; ++c) vector[4 + c] = g[3 + c] / volume;
    vector[7] = g[0] > 0.0 ? 2.0 * g[2] / g[0] : 0.0;
    vector[8] = std::isfinite(e[0]) ? e[0] : 0.0;
    vector[9] = std::isfinite(e[1]) ? -e[1] : 0.0;
    vector[10] = g[0] > 0.0 ? g[1] / g[0] : 0.0;
    vector[11] = g[6];
}

}  // namespace pendular::lammps
