// What pendular's global computes share.
#include "lammps/PendularCompute.hpp"

#include <domain.h>
#include <error.h>
#include <region.h>

#include <cstring>
#include <stdexcept>

#include "lammps/StyleKeywords.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

PendularCompute::PendularCompute(LAMMPS* lmp, int narg, char** arg, const char* style,
                                 const char* fixStyle, int size, bool withRegion)
    : Compute(lmp, narg, arg), styleWords_(std::string("compute ") + style) {
    if (narg < 4 || (narg - 4) % 2 != 0)
        error->all(FLERR, styleWords_ + ": expected the ID of a " + fixStyle +
                              " fix, then keyword value pairs (compute ID group " + style +
                              " FIX-ID [volume V]" + (withRegion ? " [region ID])" : ")"));
    fixId_ = arg[3];
    StyleKeywords dict(styleWords_);
    dict.define("volume", "compute.volume");
    try {
        for (int a = 4; a < narg; a += 2) {
            if (!withRegion || std::strcmp(arg[a], "region") != 0) {
                dict.set(arg[a], arg[a + 1]);
            } else if (!regionId_.empty()) {
                throw std::invalid_argument(styleWords_ + ": keyword region given twice");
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
            error->all(FLERR, styleWords_ + ": region " + regionId_ +
                                  " needs the keyword volume (the region's volume V > 0 [m^3], "
                                  "which the fluxes are divided by)");
    }
    vector_flag = 1;
    size_vector = size;
    extvector = 0;
    vector = new double[size]();
}

PendularCompute::~PendularCompute() { delete[] vector; }

double PendularCompute::volume() const {
    return volume_ > 0.0 ? volume_ : domain->xprd * domain->yprd * domain->zprd;
}

void PendularCompute::findRegion() {
    if (regionId_.empty()) return;
    region_ = domain->find_region(regionId_);
    if (region_ < 0) error->all(FLERR, styleWords_ + ": region " + regionId_ + " does not exist");
}

bool PendularCompute::inRegion(const double* point) const {
    if (region_ < 0) return true;
    double p[3] = {point[0], point[1], point[2]};
    domain->remap(p);
    return domain->regions[region_]->match(p[0], p[1], p[2]);
}

bool PendularCompute::pairInRegion(const double* xi, const double* xj) const {
    if (region_ < 0) return true;
    double mid[3];
    for (int c = 0; c < 3; ++c) mid[c] = xj[c] + 0.5 * (xi[c] - xj[c]);
    return inRegion(mid);
}

}  // namespace pendular::lammps
