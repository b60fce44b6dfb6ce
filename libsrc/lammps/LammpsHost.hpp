// The transfer host of pendular's LAMMPS styles: LAMMPS's ghost atoms and MPI ranks.
#pragma once

#include <mpi.h>

#include "core/Vector.hpp"
#include "transfer/TransferHost.hpp"

namespace LAMMPS_NS {
class Comm;
}

namespace pendular::lammps {

class PendularFix;

/// transfer::TransferHostType for LAMMPS: ghosts are images placed where they interact, so
/// distances are plain differences; refreshGhosts is a forward communication of the fix (owners'
/// values into their ghosts on every rank); globalMax an MPI_Allreduce over the world.
class LammpsHost {
public:
    LammpsHost(PendularFix& fix, MPI_Comm world) : fix_(&fix), world_(world) {}

    double squaredDistance(const Vec3& a, const Vec3& b) const { return (a - b).squaredNorm(); }
    void refreshGhosts(double* perParticle) const;
    double globalMax(double v) const;

private:
    PendularFix* fix_;
    MPI_Comm world_;
};

static_assert(transfer::TransferHostType<LammpsHost>);

}  // namespace pendular::lammps
