// shearFlowHeat: heat transport through a sheared bed of particles (Lees–Edwards box).
#include <iostream>

#include "io/Application.hpp"
#include "io/CaseDictionary.hpp"
#include "run/CaseRunner.hpp"
#include "run/ShearFlowRun.hpp"

int main(int argc, char** argv) {
    using namespace pendular;
    return io::runApplication(
        argc, argv, "shearFlowHeat",
        "Shears a random packing in a Lees-Edwards box with hot top and cold bottom layers "
        "and measures the conductive and convective heat fluxes.",
        {.restart = true, .dryRun = true}, [](const io::CommandLineOptions& options) {
            const auto dict = io::CaseDictionary::read(options.caseDir, options.overrides);
            run::ShearFlowRun run(options.caseDir, dict, "heat", options.restart);
            run::CaseRunner::run(
                options, "shearFlowHeat", [&] { return run.plan(); }, [&] { run.execute(); },
                std::cout);
        });
}
