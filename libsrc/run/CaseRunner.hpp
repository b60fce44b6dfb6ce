// What every solver does with a checked case: describe it (--dry-run), or lock it and run.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "io/CommandLineOptions.hpp"
#include "run/RunPlan.hpp"

namespace pendular::run {

/// The step between reading a case and running it, shared by the solvers' main()s. With
/// --dry-run it prints the run's plan (and who holds the case, if a run does) and writes
/// nothing. Otherwise it derives the plan too (so that what a plan refuses, e.g. a static bed's
/// checks of its time step, is refused before any file), then takes the case lock
/// (io::CaseLock: a second run on the case stops with exit status 2 before it opens any file)
/// and calls execute, holding the lock until it returns.
class CaseRunner {
public:
    /// plan may cost a packing, which execute then reuses (StaticBedRun::prepare).
    static void run(const io::CommandLineOptions& options, const std::string& appName,
                    const std::function<RunPlan()>& plan, const std::function<void()>& execute,
                    std::ostream& out);
};

}  // namespace pendular::run
