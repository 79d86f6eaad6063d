// SIGINT/SIGTERM → a stop flag that long-running loops poll, so that they
// finish their cycle, write their outputs and exit cleanly.
#ifndef T2M_APPS_STOP_SIGNAL_H_
#define T2M_APPS_STOP_SIGNAL_H_

#include <atomic>

namespace t2m::apps {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& StopOnSignal();

}  // namespace t2m::apps

#endif  // T2M_APPS_STOP_SIGNAL_H_
