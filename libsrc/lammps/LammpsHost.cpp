// The transfer host of pendular's LAMMPS styles.
#include "lammps/LammpsHost.hpp"

#include "lammps/PendularFix.hpp"

namespace pendular::lammps {

void LammpsHost::refreshGhosts(double* perParticle) const { fix_->forwardToGhosts(perParticle); }

double LammpsHost::globalMax(double v) const {
    double out = v;
    MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, world_);
    return out;
}

}  // namespace pendular::lammps
