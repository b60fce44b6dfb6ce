// pendular's check that the time step resolves the bridge forces, made with LAMMPS's pair style,
// atoms and time step (fix pendular/liquid, docs/lammps.md).
#pragma once

#include <mpi.h>

#include <optional>
#include <string>

#include "cohesion/BridgeForceParameters.hpp"
#include "cohesion/CapillaryModel.hpp"
#include "cohesion/ViscousModel.hpp"
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header

namespace LAMMPS_NS {
class LAMMPS;
}

namespace pendular::lammps {

/// The bounds of cohesion::BridgeForceResolution (docs/physics.md §11) on a LAMMPS run:
///  - Pitois: 9 μ_l Δt/(c_min ρ d²) <= 0.1, on the atom of the group where it is largest (its
///    own density and diameter), with LAMMPS's timestep;
///  - Willett, Rabinovich: F_cap/(k_n d) = π σ_l/k_n <= 0.1, with the k_n of a Hookean granular
///    pair style (gran/hooke, gran/hooke/history). Other pair styles have no constant k_n: the
///    bound is then not checked, and a warning says so.
/// The fix's keywords are named in the message (viscosity, surfaceTension; the one given when
/// Eq. 21 derived the other from referenceTime), with the value, the bound and what would meet it.
class BridgeForceCheck {
public:
    BridgeForceCheck(const cohesion::BridgeForceParameters& parameters,
                     const cohesion::CapillaryModel& capillary,
                     const cohesion::ViscousModel& viscous, double referenceRadius);

    /// The first bound the run exceeds, as a message in LAMMPS's words (the same on every rank),
    /// or nullopt. Collective over world. Warns (rank 0) when the capillary bound cannot be made.
    std::optional<std::string> failure(LAMMPS_NS::LAMMPS& lmp, int groupbit, MPI_Comm world) const;

    /// The normal stiffness k_n [N/m] of a Hookean granular pair style: the first value its
    /// restart settings hold (LAMMPS keeps the member protected; the restart format is the one
    /// read_restart reads back). nullopt for any other pair style.
    static std::optional<double> hookeStiffness(LAMMPS_NS::LAMMPS& lmp);

private:
    std::optional<std::string> viscousFailure(LAMMPS_NS::LAMMPS& lmp, int groupbit,
                                              MPI_Comm world) const;
    std::optional<std::string> capillaryFailure(LAMMPS_NS::LAMMPS& lmp) const;

    cohesion::BridgeForceParameters parameters_;
    bool capillary_ = false;
    std::optional<double> minSeparation_;  // c_min of the Pitois law
    double referenceRadius_ = 0.0;         // d_p/2 [m]
};

}  // namespace pendular::lammps
