// SIGINT/SIGTERM turn into a request to write a checkpoint and stop at the end of the step.
#include "run/StopRequest.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>

namespace pendular::run {

namespace {
volatile std::sig_atomic_t received = 0;
volatile std::sig_atomic_t seen = 0;   // a poll saw the signal
volatile std::sig_atomic_t grace = 0;  // [s]; 0: no watchdog
// The watchdog's line, made before any signal (a handler may only write it).
char line[256] = {};
std::size_t lineLength = 0;

extern "C" void onSignal(int sig) {
    if (received != 0) return;
    received = sig;
    if (grace > 0) alarm(static_cast<unsigned>(grace));
}

extern "C" void onAlarm(int) {
    const int sig = received;
    if (seen != 0 || sig == 0) return;
    if (lineLength > 0) {
        [[maybe_unused]] const ssize_t w = write(STDERR_FILENO, line, lineLength);
    }
    // End as the signal itself would have: the parent (a shell, a sweep) sees it.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    _exit(128 + sig);
}
}  // namespace

void StopRequest::install() {
    received = 0;
    seen = 0;
    grace = 0;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

void StopRequest::installWithWatchdog(const std::string& appName) {
    install();
    const std::string text = appName +
                             ": error: no step ended within the grace time after the stop signal "
                             "(watchdog); stopped without writing a checkpoint (the last one "
                             "written stays)\n";
    lineLength = std::min(text.size(), sizeof line);
    std::memcpy(line, text.data(), lineLength);
    std::signal(SIGALRM, onAlarm);
    setGrace(minGrace);
}

void StopRequest::setGrace(double seconds) {
    grace =
        seconds > 0.0
            ? static_cast<std::sig_atomic_t>(std::ceil(std::min(std::max(seconds, minGrace), 1e6)))
            : 0;
}

bool StopRequest::requested() {
    if (received == 0) return false;
    if (seen == 0) {
        seen = 1;
        alarm(0);
    }
    return true;
}

int StopRequest::signal() { return received; }

}  // namespace pendular::run
