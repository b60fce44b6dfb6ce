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
/// nothing. Otherwise it takes the case lock (io::CaseLock: a second run on the case stops with
/// exit status 2 before it opens any file) and calls execute, holding the lock until it returns.
class CaseRunner {
public:
    /// plan is called only for --dry-run (a plan may cost a packing).
    static void run(const io::CommandLineOptions& options, const std::string& appName,
                    const std::function<RunPlan()>& plan, const std::function<void()>& execute,
                    std::ostream& out);
};

}  // namespace pendular::run
