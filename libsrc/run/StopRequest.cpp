// SIGINT/SIGTERM turn into a request to write a checkpoint and stop at the end of the step.
#include "run/StopRequest.hpp"

#include <csignal>

namespace pendular::run {

namespace {
volatile std::sig_atomic_t received = 0;

extern "C" void onSignal(int sig) { received = sig; }
}  // namespace

void StopRequest::install() {
    received = 0;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

bool StopRequest::requested() { return received != 0; }

int StopRequest::signal() { return received; }

}  // namespace pendular::run
