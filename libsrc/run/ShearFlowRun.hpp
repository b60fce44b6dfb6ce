// Homogeneous shear flow in a Lees–Edwards box: the shearFlowLiquid solver (dry form so far).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "io/CaseDictionary.hpp"
#include "measure/BlockAverage.hpp"
#include "run/ParticleParameters.hpp"

namespace pendular::run {

/// Packs the cubic box at φ_p (setup::RandomPacking), starts the particles on the imposed flow
/// u(y) = γ (y − H/2) with small random fluctuations, and shears to run.endStrain (physics.md
/// §2). Measures the stress (Eqs. 27–28: p_c* = p_c d_p/k_n, σ_xy* = σ_xy d_p/k_n), the
/// granular temperature T* = T/(γ d_p)² and Z_c = 2 N_contacts/N_p every write.seriesInterval
/// of strain; averages them after run.averageFromStrain with block-averaging errors.
///
/// Keys besides ParticleParameters (stiffness from shear.gammaStar): particles.volumeFraction φ_p
/// (required, 0 < φ < 0.7), particles.boxLength H/d_p (15, >= 4); run.endStrain (required),
/// run.averageFromStrain (0.5 of endStrain), run.seed (1), run.threads (1), run.neighbourSkin in
/// d_p (0.2); write.seriesInterval in strain (0.01), write.progressInterval in s (10);
/// liquid.model (none).
/// Writes postProcessing/series.csv and postProcessing/summary.json.
class ShearFlowRun {
public:
    ShearFlowRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict);
    void execute();

private:
    std::filesystem::path caseDir_;
    ParticleParameters params_;
    double volumeFraction_, boxLength_, endStrain_, averageFrom_, skin_, seriesInterval_;
    double progressInterval_;
    long seed_, threads_;
    nlohmann::json inputs_;
};

}  // namespace pendular::run
