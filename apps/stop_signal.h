// SIGINT/SIGTERM → a stop flag that long-running loops poll, so that they
// finish their cycle, write their outputs and exit cleanly. The one signal
// handler of the program.
#ifndef T2M_APPS_STOP_SIGNAL_H_
#define T2M_APPS_STOP_SIGNAL_H_

#include <atomic>

namespace t2m::apps {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& StopOnSignal();
// The signal that asked to stop (SIGINT, SIGTERM), or 0: a stopped command
// exits with 128 + it, as a shell does.
int StopSignalNumber();

}  // namespace t2m::apps

#endif  // T2M_APPS_STOP_SIGNAL_H_
