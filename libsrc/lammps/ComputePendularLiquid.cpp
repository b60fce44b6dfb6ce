// compute ID group pendular/liquid FIX-ID (docs/lammps.md).
#include "lammps/ComputePendularLiquid.hpp"

#include <atom.h>
#include <domain.h>
#include <group.h>
#include <region.h>
#include <update.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "core/CompensatedSum.hpp"
#include "lammps/FixPendularLiquid.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

ComputePendularLiquid::ComputePendularLiquid(LAMMPS* lmp, int narg, char** arg)
    : PendularCompute(lmp, narg, arg, styleName, "pendular/liquid", size, true) {
    fix_ = PendularFix::find<FixPendularLiquid>(lmp, fixId_, styleWords_);
}

void ComputePendularLiquid::init() {
    fix_ = PendularFix::find<FixPendularLiquid>(lmp, fixId_, styleWords_);
    findRegion();
}

void ComputePendularLiquid::compute_vector() {
    invoked_vector = update->ntimestep;
    const int nlocal = atom->nlocal;
    const int* mask = atom->mask;
    const int fixBit = group->bitmask[fix_->igroup];
    double** x = atom->x;
    double** v = atom->v;
    const double* r = atom->radius;
    const auto film = fix_->films();
    const auto& slots = fix_->pairSlots();
    const auto state = fix_->pairState();

    // Local sums: films, bridges, N_p, contacts, bridges holding liquid, bridges to atoms of
    // other ranks, q_cond, q_conv.
    double s[13] = {};
    core::CompensatedSum films, bridges;  // s[0] and s[1]: the books' totals, compensated
    std::unordered_set<tagint> owned;
    for (int i = 0; i < nlocal; ++i) owned.insert(atom->tag[i]);
    double minimum[2] = {std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity()};
    if (region_ >= 0) domain->regions[region_]->prematch();
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & fixBit)) continue;
        films.add(film[static_cast<std::size_t>(i)]);
        minimum[0] = std::min(minimum[0], film[static_cast<std::size_t>(i)]);
        if (!inRegion(x[i])) continue;  // N_p and q_conv: the atoms of the region
        s[2] += 1.0;
        for (int c = 0; c < 3; ++c) s[10 + c] += film[static_cast<std::size_t>(i)] * v[i][c];
    }
    for (std::size_t k = 0; k < state.size(); ++k) {
        if (!fix_->countsPair(k)) continue;
        const int i = static_cast<int>(slots.first[k]), j = static_cast<int>(slots.second[k]);
        const auto& p = state[k];
        if (p.hasBridge) {
            bridges.add(p.bridgeVolume);
            minimum[1] = std::min(minimum[1], p.bridgeVolume);
            if (!owned.contains(atom->tag[j])) s[5] += 1.0;  // j is a ghost of another rank
        }
        // Z_c, Z_b and q_cond: the pairs whose midpoint lies in the region (x_j is the image
        // of j next to i).
        double d[3], d2 = 0.0;
        for (int c = 0; c < 3; ++c) {
            d[c] = x[i][c] - x[j][c];
            d2 += d[c] * d[c];
        }
        if (!pairInRegion(x[i], x[j])) continue;
        if (p.hasBridge && p.bridgeVolume > 0.0) s[4] += 1.0;
        if (std::sqrt(d2) < r[i] + r[j]) s[3] += 1.0;
        const double half = 0.5 * (p.rateI - p.rateJ);
        for (int c = 0; c < 3; ++c) s[7 + c] += half * d[c];
    }
    s[0] = films.value();
    s[1] = bridges.value();
    double g[13];
    MPI_Allreduce(s, g, 13, MPI_DOUBLE, MPI_SUM, world);
    double smallest[2];
    MPI_Allreduce(minimum, smallest, 2, MPI_DOUBLE, MPI_MIN, world);

    const Reservoirs::Books b = fix_->books();
    const double volume = this->volume();
    const double total = g[0] + g[1];
    const double scale =
        std::max({b.initial + b.injected, fix_->referenceFilm(fix_->referenceRadius()), 1e-300});
    vector[0] = g[0];
    vector[1] = g[1];
    vector[2] = b.injected;
    vector[3] = b.removed;
    vector[4] = std::abs(total - (b.initial + b.injected - b.removed)) / scale;
    vector[5] = g[2] > 0.0 ? 2.0 * g[3] / g[2] : 0.0;
    vector[6] = g[2] > 0.0 ? 2.0 * g[4] / g[2] : 0.0;
    for (int c = 0; c < 3; ++c) {
        vector[7 + c] = g[7 + c] / volume;
        vector[10 + c] = g[10 + c] / volume;
    }
    vector[13] = std::isfinite(smallest[0]) ? smallest[0] : 0.0;
    vector[14] = std::isfinite(smallest[1]) ? smallest[1] : 0.0;
    vector[15] = g[5];
}

}  // namespace pendular::lammps
