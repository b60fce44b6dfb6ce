// The solvers by application name, for running a case in-process (regime-map sweeps).
#include "run/SolverRegistry.hpp"

#include "io/InputError.hpp"
#include "run/BinaryCollisionRun.hpp"
#include "run/HeatTransport.hpp"
#include "run/LiquidTransport.hpp"
#include "run/ShearFlowRun.hpp"
#include "run/StaticBedRun.hpp"

namespace pendular::run {

namespace {

/// The shear flow carrying the quantity Transport (a TransportRegistry name).
template <const std::string_view& Transport>
RunPlan shearFlow(const std::filesystem::path& caseDir, const io::CaseDictionary& dict,
                  bool restart, bool execute) {
    ShearFlowRun run(caseDir, dict, Transport, restart);
    if (execute) run.execute();
    return run.plan();
}

RunPlan staticBed(const std::filesystem::path& caseDir, const io::CaseDictionary& dict, bool,
                  bool execute) {
    StaticBedRun run(caseDir, dict);
    if (!execute) return run.plan();
    run.execute();
    return {};
}

RunPlan binaryCollision(const std::filesystem::path& caseDir, const io::CaseDictionary& dict, bool,
                        bool execute) {
    BinaryCollisionRun run(caseDir, dict);
    if (execute) run.execute();
    return run.plan();
}

constexpr SolverRegistry::Registration table[] = {
    {"shearFlowLiquid", &shearFlow<LiquidTransport::kind>, true},
    {"shearFlowHeat", &shearFlow<HeatTransport::kind>, true},
    {"staticBed", &staticBed, false},
    {"binaryCollision", &binaryCollision, false},
};

}  // namespace

std::span<const SolverRegistry::Registration> SolverRegistry::entries() { return table; }

std::vector<std::string> SolverRegistry::names() {
    std::vector<std::string> out;
    for (const auto& r : table) out.emplace_back(r.name);
    return out;
}

const SolverRegistry::Registration& SolverRegistry::find(const std::string& name) {
    for (const auto& r : table)
        if (r.name == name) return r;
    std::string list;
    for (const auto& n : names()) list += (list.empty() ? "" : ", ") + n;
    throw io::InputError("unknown solver '" + name + "' (allowed: " + list + ")");
}

}  // namespace pendular::run
