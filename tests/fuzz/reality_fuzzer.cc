// libFuzzer: a reality file (hwsim --reality) from arbitrary text. Any
// input parses to a reality whose link validates and whose `set:` keys the
// env parser takes, or throws std::invalid_argument; nothing else.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hw/reality.h"
#include "sim/task/env_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const t2m::hw::Reality r = t2m::hw::ParseReality(text, "fuzz.yaml");
    t2m::hw::ValidateLink(r.link, 60);
    (void)r.link.CommandDelayTicks(60);
    (void)r.link.StateEveryTicks(60);
    t2m::sim::ParseEnvConfig("", r.env_overrides, "fuzz").Validate();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
