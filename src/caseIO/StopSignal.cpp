#include "StopSignal.hpp"

#include <csignal>
#include <cstdlib>

namespace mps {

namespace {
volatile std::sig_atomic_t received = 0;
extern "C" void onStopSignal(int sig)
{
    if (received) std::_Exit(128 + sig);  // a second signal: the user really wants out
    received = sig;
}
} // namespace

void installStopSignalHandlers()
{
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
}

int stopSignalReceived() { return received; }

const char* stopSignalName(int sig)
{
    switch (sig) {
    case SIGINT: return "INT";
    case SIGTERM: return "TERM";
    default: return "unknown";
    }
}

} // namespace mps
