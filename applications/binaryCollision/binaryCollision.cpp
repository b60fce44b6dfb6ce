// binaryCollision: two equal spheres collide; restitution and contact time against Eqs. 5–7.
#include <iostream>

#include "io/Application.hpp"
#include "io/CaseDictionary.hpp"
#include "run/BinaryCollisionRun.hpp"
#include "run/CaseRunner.hpp"

int main(int argc, char** argv) {
    using namespace pendular;
    return io::runApplication(
        argc, argv, "binaryCollision",
        "Collides two equal spheres and compares the measured restitution and contact time "
        "with the linear spring-dashpot closed forms (Eqs. 5-7 of the study).",
        {.restart = false, .dryRun = true}, [](const io::CommandLineOptions& options) {
            const auto dict = io::CaseDictionary::read(options.caseDir, options.overrides);
            run::BinaryCollisionRun run(options.caseDir, dict);
            run::CaseRunner::run(
                options, "binaryCollision", [&] { return run.plan(); }, [&] { run.execute(); },
                std::cout);
        });
}
