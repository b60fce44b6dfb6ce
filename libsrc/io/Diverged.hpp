// A run stopped because its state diverged (non-finite values, a particle faster than the step).
#pragma once

#include <stdexcept>
#include <string>

namespace pendular::io {

/// Thrown by a run loop whose state diverged (run::DivergenceGuard): the message says where
/// (strain or time, step), what diverged and which keys are the likely cause. Nothing of the
/// diverged state is written (no checkpoint, no summary; the last checkpoint stays). The
/// application reports it as an error and exits with status exitStatus, distinct from bad
/// input (2), other failures (1) and signals (128 + signal).
class Diverged : public std::runtime_error {
public:
    static constexpr int exitStatus = 3;
    explicit Diverged(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace pendular::io
