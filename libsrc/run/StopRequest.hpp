// SIGINT/SIGTERM turn into a request to write a checkpoint and stop at the end of the step.
#pragma once

namespace pendular::run {

/// Installs handlers for SIGINT and SIGTERM that only set a flag; the run loop polls it after
/// each step, writes a checkpoint and stops cleanly. The flag is the one piece of process-wide
/// state in pendular: a signal handler can reach nothing else.
class StopRequest {
public:
    /// Installs the handlers (idempotent) and clears the flag.
    static void install();
    /// True once SIGINT or SIGTERM arrived.
    static bool requested();
    /// The signal that arrived (0 if none).
    static int signal();
};

}  // namespace pendular::run
