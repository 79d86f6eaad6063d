#include "apps/stop_signal.h"

#include <csignal>

namespace t2m::apps {
namespace {
std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int) { g_stop = true; }
}  // namespace

const std::atomic<bool>& StopOnSignal() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return g_stop;
}

}  // namespace t2m::apps
