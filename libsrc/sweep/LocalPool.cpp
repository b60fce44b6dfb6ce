// Points run as child processes of this process, up to a number at once (regimeMap --jobs).
#include "sweep/LocalPool.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <thread>

namespace pendular::sweep {

LocalPool::LocalPool(int jobs) : jobs_(std::max(jobs, 1)) {}

void LocalPool::start(const PointJob& job) {
    const pid_t pid = PointRunner::start(job.solver, job.directory, job.restart);
    running_.emplace(pid, Running{job, std::chrono::steady_clock::now()});
}

std::optional<PointCompletion> LocalPool::wait(double timeoutSeconds) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(timeoutSeconds));
    while (!running_.empty()) {
        int status = 0;
        const pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid > 0) {
            const auto it = running_.find(pid);
            if (it == running_.end()) continue;  // not one of ours
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start)
                    .count();
            PointCompletion c{it->second.job.task,
                              PointRunner::outcome(status, it->second.job.directory,
                                                   it->second.job.solver, wall)};
            running_.erase(it);
            return c;
        }
        if (std::chrono::steady_clock::now() >= deadline) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return std::nullopt;
}

void LocalPool::interrupt(int signal) {
    for (const auto& [pid, r] : running_) kill(pid, signal);
}

std::string LocalPool::describe() const {
    return std::to_string(jobs_) + " local process" + (jobs_ == 1 ? "" : "es");
}

}  // namespace pendular::sweep
