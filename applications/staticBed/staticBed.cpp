// staticBed: steady liquid or heat flux through a frozen chain or random packing.
#include <iostream>

#include "io/Application.hpp"
#include "io/CaseDictionary.hpp"
#include "run/CaseRunner.hpp"
#include "run/StaticBedRun.hpp"

int main(int argc, char** argv) {
    using namespace pendular;
    return io::runApplication(
        argc, argv, "staticBed",
        "Moves liquid (models A-C) or heat through a frozen ordered chain or random packing "
        "held wet/hot at the top and dry/cold at the bottom, and reports the steady scaled "
        "fluxes (Eqs. 43-47 of the study).",
        {.restart = false, .dryRun = true}, [](const io::CommandLineOptions& options) {
            const auto dict = io::CaseDictionary::read(options.caseDir, options.overrides);
            run::StaticBedRun run(options.caseDir, dict);
            run::CaseRunner::run(
                options, "staticBed", [&] { return run.plan(); }, [&] { run.execute(); },
                std::cout);
        });
}
