// shearFlowLiquid: liquid transport through a sheared bed of wet particles (Lees–Edwards box).
#include <iostream>

#include "io/Application.hpp"
#include "io/CaseDictionary.hpp"
#include "run/CaseRunner.hpp"
#include "run/ShearFlowRun.hpp"

int main(int argc, char** argv) {
    using namespace pendular;
    return io::runApplication(
        argc, argv, "shearFlowLiquid",
        "Shears a random packing in a Lees-Edwards box and measures stress, coordination and "
        "liquid fluxes.",
        {.restart = true, .dryRun = true}, [](const io::CommandLineOptions& options) {
            const auto dict = io::CaseDictionary::read(options.caseDir, options.overrides);
            run::ShearFlowRun run(options.caseDir, dict, "liquid", options.restart);
            run::CaseRunner::run(
                options, "shearFlowLiquid", [&] { return run.plan(); }, [&] { run.execute(); },
                std::cout);
        });
}
