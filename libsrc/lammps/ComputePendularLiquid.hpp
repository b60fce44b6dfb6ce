// compute ID group pendular/liquid FIX-ID: the global books, coordination and fluxes of a
// pendular/liquid fix, for thermo_style and fix ave/time.
#pragma once

#include "lammps/PendularCompute.hpp"

namespace pendular::lammps {

class FixPendularLiquid;

/// Global vector (docs/lammps.md), over the fix's group, summed over all ranks with every pair
/// counted once (a pair with atoms on two ranks where its lower-tag atom is owned):
///  1 film liquid Σ L_i [m³]; 2 bridge liquid Σ V_b [m³]; 3 injected and 4 removed by the
///  reservoirs since the first run [m³]; 5 the balance error |total − (initial + injected −
///  removed)| / max(initial + injected, L_p,0), as pendular reports it; 6 Z_c = 2 N_contacts/N_p
///  (surfaces overlap); 7 Z_b = 2 N_bridges/N_p (bridges holding liquid); 8–10 q_cond =
///  (1/V) Σ_pairs ½ (Q_i − Q_j) (x_i − x_j) [m²/s] with Q the rates of the last step
///  (docs/physics.md §6); 11–13 q_conv = (1/V) Σ_i L_i v_i [m²/s]; 14 the smallest film and
///  15 the smallest bridge volume [m³] (0 without bridges): both must stay >= 0; 16 the bridges
///  whose atoms are owned by two ranks. V: keyword volume, default the box volume. With the
///  keyword region (then volume is required), 6–13 are pendular's averages (docs/physics.md §6):
///  N_p and q_conv over the atoms in the region, Z_c, Z_b and q_cond over the pairs whose
///  midpoint is in it; the books (1–5, 14–16) stay those of the whole group.
class ComputePendularLiquid : public PendularCompute {
public:
    static constexpr const char* styleName = "pendular/liquid";
    static constexpr int size = 16;

    ComputePendularLiquid(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    void init() override;
    void compute_vector() override;

private:
    FixPendularLiquid* fix_ = nullptr;
};

}  // namespace pendular::lammps
