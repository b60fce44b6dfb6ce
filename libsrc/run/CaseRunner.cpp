// What every solver does with a checked case: describe it (--dry-run), or lock it and run.
#include "run/CaseRunner.hpp"

#include "io/CaseLock.hpp"

namespace pendular::run {

void CaseRunner::run(const io::CommandLineOptions& options, const std::string& appName,
                     const std::function<RunPlan()>& plan, const std::function<void()>& execute,
                     std::ostream& out) {
    if (options.dryRun) {
        out << appName << " --dry-run: the case " << options.caseDir.string()
            << " is valid; nothing was written.\n";
        plan().print(out);
        if (const auto holder = io::CaseLock::holder(options.caseDir))
            out << "note: the case is in use by " << *holder << "; a run now would stop\n";
        return;
    }
    // The plan derives what the run will do (a static bed builds its bed and time step for
    // it), so what it refuses is refused before the lock, the case's first file, is written.
    (void)plan();
    const auto lock = io::CaseLock::acquire(options.caseDir, appName);
    execute();
}

}  // namespace pendular::run
