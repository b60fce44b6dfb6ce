// Runs one sweep point through the library in a child process, and reads how it ended.
#include "sweep/PointRunner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "io/Application.hpp"
#include "io/CaseDictionary.hpp"
#include "io/CaseLock.hpp"
#include "run/SolverRegistry.hpp"

namespace pendular::sweep {

const char* PointOutcome::text(Status s) {
    switch (s) {
        case Status::done:
            return "done";
        case Status::failed:
            return "failed";
        case Status::interrupted:
            return "interrupted";
    }
    return "failed";
}

std::filesystem::path PointRunner::logFile(const std::filesystem::path& pointDir,
                                           const std::string& solver) {
    return pointDir / ("log." + solver);
}

pid_t PointRunner::start(const std::string& solver, const std::filesystem::path& pointDir,
                         bool restart) {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0)
        throw std::runtime_error(std::string("cannot start a point: fork: ") +
                                 std::strerror(errno));
    if (pid > 0) return pid;

    // A point does not outlive its sweep: if the sweep is killed (even with SIGKILL), the point
    // gets SIGTERM, writes its checkpoint and stops, and a rerun continues it.
    const pid_t parent = getppid();
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(128 + SIGTERM);
    // The child: output to the point's log, default signal handling, run, exit.
    const auto log = logFile(pointDir, solver);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | (restart ? O_APPEND : O_TRUNC), 0644);
    if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        ::close(fd);
    }
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    if (restart)
        std::cout << "regimeMap: continuing " << pointDir.string() << " from its checkpoint\n";
    const int status = io::runGuarded(solver, [&] {
        const auto& entry = run::SolverRegistry::find(solver);
        const auto dict = io::CaseDictionary::read(pointDir);
        const auto lock = io::CaseLock::acquire(pointDir, solver + " (regimeMap)");
        entry.entry(pointDir, dict, restart, true);
        return 0;
    });
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    _exit(status);
}

PointOutcome PointRunner::outcome(int waitStatus, const std::filesystem::path& pointDir,
                                  const std::string& solver, double wallTime) {
    PointOutcome o;
    o.wallTime = wallTime;
    if (WIFEXITED(waitStatus)) {
        const int code = WEXITSTATUS(waitStatus);
        if (code == 0) {
            o.status = PointOutcome::Status::done;
            return o;
        }
        if (code == 128 + SIGINT || code == 128 + SIGTERM) {
            o.status = PointOutcome::Status::interrupted;
            o.message = "stopped by signal " + std::to_string(code - 128) + " (checkpoint written)";
            return o;
        }
        // The last "<solver>: error: ..." of the log says why, with the lines that follow it
        // (a message of several lines, e.g. the reasons a restart is refused), joined by "; ".
        std::ifstream in(logFile(pointDir, solver));
        const std::string prefix = solver + ": error: ";
        for (std::string line; std::getline(in, line);) {
            const auto at = line.rfind(prefix);  // may follow a progress text on the same line
            if (at != std::string::npos) {
                o.message = line.substr(at + prefix.size());
            } else if (line.rfind("regimeMap: ", 0) == 0) {
                o.message.clear();  // a later attempt (a restart appends to the log)
            } else if (!o.message.empty()) {
                const auto text = line.find_first_not_of(" \t");
                if (text != std::string::npos) o.message += "; " + line.substr(text);
            }
        }
        o.message += (o.message.empty() ? "" : " ") + std::string("(exit status ") +
                     std::to_string(code) + ")";
        return o;
    }
    if (WIFSIGNALED(waitStatus)) {
        o.message = std::string("killed by signal ") + std::to_string(WTERMSIG(waitStatus)) + " (" +
                    strsignal(WTERMSIG(waitStatus)) + ")";
        return o;
    }
    o.message = "ended abnormally";
    return o;
}

}  // namespace pendular::sweep
