// SIGINT/SIGTERM turn into a request to write a checkpoint and stop at the end of the step.
#pragma once

#include <string>

namespace pendular::run {

/// Installs handlers for SIGINT and SIGTERM that only set a flag; the run loop polls it after
/// each step, writes a checkpoint and stops cleanly. The flag is the one piece of process-wide
/// state in pendular: a signal handler can reach nothing else.
///
/// A run loop also installs a watchdog (installWithWatchdog): a process that does not poll
/// the flag within the grace time after the signal (a step that does not end, a long set-up)
/// is ended by that signal, after one line on stderr, without a checkpoint (the last one stays):
/// a signal is never ignored for longer than the grace. The grace is at least minGrace and
/// grows with the measured time of a step (setGrace), so a slow but sound step still ends
/// cleanly. Sweeps, which poll in their wait loops and must outlive their points' checkpoints,
/// install no watchdog.
class StopRequest {
public:
    /// Shortest grace [s] after a signal.
    static constexpr double minGrace = 5.0;

    /// Installs the handlers (idempotent) and clears the flag; no watchdog.
    static void install();
    /// The same with the watchdog, for a run loop of appName (named in the watchdog's line).
    static void installWithWatchdog(const std::string& appName);
    /// Grace [s] of the watchdog from now on: max(minGrace, seconds); 0 turns it off (the end
    /// of a run, which polls no more).
    static void setGrace(double seconds);
    /// True once SIGINT or SIGTERM arrived; a poll that sees it stops the watchdog.
    static bool requested();
    /// The signal that arrived (0 if none).
    static int signal();
};

}  // namespace pendular::run
