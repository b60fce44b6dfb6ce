// fix ID group pendular/heat: pendular's heat conduction through contacts (Eq. 24) on LAMMPS
// atoms.
#pragma once

#include <span>
#include <string>

#include "lammps/PendularFix.hpp"
#include "transfer/heat/HeatModel.hpp"
#include "transfer/heat/HeatTransfer.hpp"

namespace pendular::lammps {

/// The heat fix (docs/lammps.md): a dimensionless temperature θ_i per atom (PendularFix's
/// value(), so it migrates, is restarted and reaches the ghosts like the liquid fix's films),
/// moved every step by pendular's own pass (transfer::HeatTransfer over LammpsHost) with the
/// model built by pendular's HeatModelRegistry (model conduction) from the keywords, so the
/// defaults and ranges are pendular's ([heat], docs/cases.md). Masses are LAMMPS's (rmass).
///
/// The step: end_of_step (positions of the step final): forward communication of θ, the pass
/// over the group's pairs (PairListView of force->pair->list), the reservoirs (hotRegion held
/// at θ = 1, coldRegion at 0, the energy m_i c_p T_ref Δθ booked) and the outputs: per atom
/// θ and the number of contacts (touching surfaces) of the step.
class FixPendularHeat : public PendularFix {
public:
    static constexpr const char* styleName = "pendular/heat";
    static constexpr int outputColumns = 2;

    FixPendularHeat(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void init() override;
    void setup(int) override;
    void setup_post_neighbor() override;
    void post_neighbor() override;
    void end_of_step() override;
    double memory_usage() override;

    // For compute pendular/heat.
    std::span<const double> temperatures() const { return values(); }
    /// Q [W] of the last step per slot of pairList(), into its first atom (the second got −Q).
    std::span<const double> rates() const { return transfer_.rates(); }
    const transfer::HeatConduction& conduction() const;
    /// Σ m_i c_p θ_i T_ref [J] of the group over all ranks.
    double thermalEnergy() const;
    /// m c_p T_ref [J] of one atom of the reference diameter and density (the books' scale).
    double atomEnergy() const { return atomEnergy_; }

private:
    void readKeywords(int narg, char** arg);
    void applyReservoirs();
    void fillOutputs();
    double energyPerUnit(int i) const;  // m_i c_p T_ref [J]

    transfer::HeatModel model_;
    transfer::HeatTransfer transfer_;
    double atomEnergy_ = 0.0;

    // Initial θ: one value or an atom-style variable, and θ = 1 in a region.
    double initialTemperature_ = 0.0;
    std::string temperatureVariable_, hotInitial_;
};

}  // namespace pendular::lammps
