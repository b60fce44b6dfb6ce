// Points run as child processes of this process, up to a number at once (regimeMap --jobs).
#pragma once

#include <chrono>
#include <map>

#include "sweep/WorkerPool.hpp"

namespace pendular::sweep {

/// Up to `jobs` points at once, each in a child process (PointRunner), reaped with waitpid.
class LocalPool : public WorkerPool {
public:
    explicit LocalPool(int jobs);
    int slots() const override { return jobs_; }
    int idle() const override { return jobs_ - static_cast<int>(running_.size()); }
    void start(const PointJob& job) override;
    std::optional<PointCompletion> wait(double timeoutSeconds) override;
    void interrupt(int signal) override;
    std::string describe() const override;

private:
    struct Running {
        PointJob job;
        std::chrono::steady_clock::time_point start;
    };
    int jobs_;
    std::map<pid_t, Running> running_;
};

}  // namespace pendular::sweep
