// libFuzzer: gait schedule YAML, then knot resolution of what parsed.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "optimization/gait/gait_schedule.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto gait = t2m::optimization::ParseGaitSchedule(text);
    t2m::optimization::ValidateGait(gait);
    t2m::optimization::ResolveKnots(gait, 20);
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
