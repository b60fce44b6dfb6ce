// A run stopped by SIGINT/SIGTERM after writing its checkpoint.
#pragma once

#include <stdexcept>
#include <string>

namespace pendular::io {

/// Thrown by a run loop that stopped on a signal after writing checkpoint/state.h5; the
/// application reports it and exits with 128 + signal, as a shell does for a killed command,
/// so scripts see that the run did not finish. `--restart` continues it.
class Interrupted : public std::runtime_error {
public:
    Interrupted(const std::string& message, int signal)
        : std::runtime_error(message), signal_(signal) {}
    int signal() const { return signal_; }

private:
    int signal_;
};

}  // namespace pendular::io
