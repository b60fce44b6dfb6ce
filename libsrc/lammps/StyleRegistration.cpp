// pendular's LAMMPS styles, registered into a LAMMPS instance.
#include "lammps/StyleRegistration.hpp"

// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <lammps.h>
#include <modify.h>
// clang-format on

#include "lammps/ComputePendularBridges.hpp"
#include "lammps/ComputePendularHeat.hpp"
#include "lammps/ComputePendularLiquid.hpp"
#include "lammps/FixPendularHeat.hpp"
#include "lammps/FixPendularLiquid.hpp"

namespace pendular::lammps {

namespace {
template <class F>
LAMMPS_NS::Fix* createFix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
    return new F(lmp, narg, arg);
}
template <class C>
LAMMPS_NS::Compute* createCompute(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
    return new C(lmp, narg, arg);
}
}  // namespace

void registerStyles(LAMMPS_NS::LAMMPS* lmp) {
    (*lmp->modify->fix_map)[FixPendularLiquid::styleName] = &createFix<FixPendularLiquid>;
    (*lmp->modify->fix_map)[FixPendularHeat::styleName] = &createFix<FixPendularHeat>;
    (*lmp->modify->compute_map)[ComputePendularLiquid::styleName] =
        &createCompute<ComputePendularLiquid>;
    (*lmp->modify->compute_map)[ComputePendularBridges::styleName] =
        &createCompute<ComputePendularBridges>;
    (*lmp->modify->compute_map)[ComputePendularHeat::styleName] =
        &createCompute<ComputePendularHeat>;
}

std::vector<std::string> styleNames() {
    return {std::string("fix ") + FixPendularLiquid::styleName,
            std::string("compute ") + ComputePendularLiquid::styleName,
            std::string("compute ") + ComputePendularBridges::styleName,
            std::string("fix ") + FixPendularHeat::styleName,
            std::string("compute ") + ComputePendularHeat::styleName};
}

}  // namespace pendular::lammps
