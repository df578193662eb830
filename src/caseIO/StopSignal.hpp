#pragma once
// SIGINT/SIGTERM ask the solver to finish the current step, write it and stop
// (like stopAt writeNow) instead of dying mid-write. The run then exits with
// the shell's status for that signal, 128 + N (130 for SIGINT, 143 for
// SIGTERM), so a script can tell an interrupted run from a finished one.

namespace mps {

void installStopSignalHandlers();
// The signal received (0 if none).
int stopSignalReceived();
// "INT", "TERM" (the names of kill -l).
const char* stopSignalName(int sig);
// The exit status of a run stopped by `sig`: 128 + sig.
inline int stopSignalExitStatus(int sig) { return 128 + sig; }

} // namespace mps
