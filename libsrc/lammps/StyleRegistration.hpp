// pendular's LAMMPS styles, registered into a LAMMPS instance (Debian's LAMMPS has no PLUGIN
// package, so pendular-lammps adds them to the style maps before reading the input).
#pragma once

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace pendular::lammps {

/// Adds every pendular style to lmp->modify's fix_map and compute_map; `info styles` then
/// lists them and input scripts can use them.
void registerStyles(LAMMPS_NS::LAMMPS* lmp);

/// "fix pendular/liquid", "compute pendular/liquid", ...: what registerStyles adds.
std::vector<std::string> styleNames();

}  // namespace pendular::lammps
