// compute ID group pendular/liquid FIX-ID (docs/lammps.md).
#include "lammps/ComputePendularLiquid.hpp"

#include <atom.h>
#include <domain.h>
#include <error.h>
#include <group.h>
#include <modify.h>
#include <region.h>
#include <update.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "lammps/FixPendularLiquid.hpp"
#include "lammps/StyleKeywords.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

namespace {
constexpr const char* styleWords = "compute pendular/liquid";
}

ComputePendularLiquid::ComputePendularLiquid(LAMMPS* lmp, int narg, char** arg)
    : Compute(lmp, narg, arg) {
    if (narg < 4 || (narg - 4) % 2 != 0)
        error->all(FLERR, std::string(styleWords) +
                              ": expected the ID of a pendular/liquid fix, then keyword value "
                              "pairs (compute ID group pendular/liquid FIX-ID [volume V] "
                              "[region ID])");
    fixId_ = arg[3];
    StyleKeywords dict(styleWords);
    dict.define("volume", "compute.volume");
    try {
        for (int a = 4; a < narg; a += 2) {
            if (std::strcmp(arg[a], "region") != 0) {
                dict.set(arg[a], arg[a + 1]);
            } else if (!regionId_.empty()) {
                throw std::invalid_argument(std::string(styleWords) +
                                            ": keyword region given twice");
            } else {
                regionId_ = arg[a + 1];  // a region ID, looked up below
            }
        }
        volume_ = dict.getReal("compute.volume", 0.0, core::Range::nonNegative());
    } catch (const std::invalid_argument& e) {
        error->all(FLERR, std::string(e.what()));
    }
    if (!regionId_.empty()) {
        findRegion();
        if (!(volume_ > 0.0))
            error->all(FLERR, std::string(styleWords) + ": region " + regionId_ +
                                  " needs the keyword volume (the region's volume V > 0 [m^3], "
                                  "which the fluxes are divided by)");
    }
    fix_ = FixPendularLiquid::find(lmp, fixId_, styleWords);
    vector_flag = 1;
    size_vector = size;
    extvector = 0;
    vector = new double[size]();
}

ComputePendularLiquid::~ComputePendularLiquid() { delete[] vector; }

void ComputePendularLiquid::init() {
    fix_ = FixPendularLiquid::find(lmp, fixId_, styleWords);
    if (!regionId_.empty()) findRegion();
}

void ComputePendularLiquid::findRegion() {
    region_ = domain->find_region(regionId_);
    if (region_ < 0)
        error->all(FLERR, std::string(styleWords) + ": region " + regionId_ + " does not exist");
}

bool ComputePendularLiquid::inRegion(const double* point) const {
    if (region_ < 0) return true;
    // As pendular's averaging region: the point's image in the box.
    double p[3] = {point[0], point[1], point[2]};
    domain->remap(p);
    return domain->regions[region_]->match(p[0], p[1], p[2]);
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
    std::unordered_set<tagint> owned;
    for (int i = 0; i < nlocal; ++i) owned.insert(atom->tag[i]);
    double minimum[2] = {std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity()};
    if (region_ >= 0) domain->regions[region_]->prematch();
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & fixBit)) continue;
        s[0] += film[static_cast<std::size_t>(i)];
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
            s[1] += p.bridgeVolume;
            minimum[1] = std::min(minimum[1], p.bridgeVolume);
            if (!owned.contains(atom->tag[j])) s[5] += 1.0;  // j is a ghost of another rank
        }
        // Z_c, Z_b and q_cond: the pairs whose midpoint lies in the region (x_j is the image
        // of j next to i).
        double d[3], mid[3], d2 = 0.0;
        for (int c = 0; c < 3; ++c) {
            d[c] = x[i][c] - x[j][c];
            mid[c] = x[j][c] + 0.5 * d[c];
            d2 += d[c] * d[c];
        }
        if (!inRegion(mid)) continue;
        if (p.hasBridge && p.bridgeVolume > 0.0) s[4] += 1.0;
        if (std::sqrt(d2) < r[i] + r[j]) s[3] += 1.0;
        const double half = 0.5 * (p.rateI - p.rateJ);
        for (int c = 0; c < 3; ++c) s[7 + c] += half * d[c];
    }
    double g[13];
    MPI_Allreduce(s, g, 13, MPI_DOUBLE, MPI_SUM, world);
    double smallest[2];
    MPI_Allreduce(minimum, smallest, 2, MPI_DOUBLE, MPI_MIN, world);

    const FixPendularLiquid::Books b = fix_->books();
    const double volume = volume_ > 0.0 ? volume_ : domain->xprd * domain->yprd * domain->zprd;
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
