// compute ID group pendular/heat FIX-ID: the global books, contacts and conductive flux of a
// pendular/heat fix, for thermo_style and fix ave/time.
#pragma once

#include "lammps/PendularCompute.hpp"

namespace pendular::lammps {

class FixPendularHeat;

/// Global vector (docs/lammps.md), over the fix's group, summed over all ranks with every pair
/// counted once (where its lower-tag atom is owned); with keyword region, N_p and the mean θ
/// over the atoms whose centres lie in it, Z_c and q_cond over the pairs whose midpoint does:
///  1 thermal energy E = Σ m_i c_p θ_i T_ref [J]; 2 injected and 3 removed by the reservoirs
///  since the first run [J]; 4 the balance error |E − (E_0 + injected − removed)| /
///  max(E_0 + injected, m c_p T_ref of one atom); 5–7 q_cond = (1/V) Σ_pairs Q (x_i − x_j)
///  [W/m²], with Q the heat of the last step into the lower-tag atom i (docs/physics.md §6);
///  8 Z_c = 2 N_contacts/N_p; 9 the smallest, 10 the largest and 11 the mean θ; 12 the
///  contacts whose atoms are owned by two ranks.
class ComputePendularHeat : public PendularCompute {
public:
    static constexpr const char* styleName = "pendular/heat";
    static constexpr int size = 12;

    ComputePendularHeat(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    void init() override;
    void compute_vector() override;

private:
    FixPendularHeat* fix_ = nullptr;
};

}  // namespace pendular::lammps
