// What pendular's global computes share.
#include "lammps/PendularCompute.hpp"

#include <domain.h>
#include <error.h>

#include <stdexcept>

#include "lammps/StyleKeywords.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

PendularCompute::PendularCompute(LAMMPS* lmp, int narg, char** arg, const char* style,
                                 const char* fixStyle, int size)
    : Compute(lmp, narg, arg), styleWords_(std::string("compute ") + style) {
    if (narg < 4 || (narg - 4) % 2 != 0)
        error->all(FLERR, styleWords_ + ": expected the ID of a " + fixStyle +
                              " fix, then keyword value pairs (compute ID group " + style +
                              " FIX-ID [volume V])");
    fixId_ = arg[3];
    StyleKeywords dict(styleWords_);
    dict.define("volume", "compute.volume");
    try {
        for (int a = 4; a < narg; a += 2) dict.set(arg[a], arg[a + 1]);
        volume_ = dict.getReal("compute.volume", 0.0, core::Range::nonNegative());
    } catch (const std::invalid_argument& e) {
        error->all(FLERR, std::string(e.what()));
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

}  // namespace pendular::lammps
