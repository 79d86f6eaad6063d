#include "apps/stop_signal.h"

#include <csignal>
#include <mutex>

namespace t2m::apps {
namespace {
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
// Only lock-free atomics are touched: safe in a signal handler.
extern "C" void OnStopSignal(int signal) {
  g_signal = signal;
  g_stop = true;
}
}  // namespace

const std::atomic<bool>& StopOnSignal() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    std::signal(SIGINT, OnStopSignal);
    std::signal(SIGTERM, OnStopSignal);
  });
  return g_stop;
}

int StopSignalNumber() { return g_signal.load(); }

}  // namespace t2m::apps
