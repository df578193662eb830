#pragma once
// SIGINT/SIGTERM ask the solver to finish the current step, write it and stop
// (like stopAt writeNow) instead of dying mid-write.

namespace mps {

void installStopSignalHandlers();
// The signal received (0 if none).
int stopSignalReceived();

} // namespace mps
