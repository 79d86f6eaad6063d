// libFuzzer: the env YAML parser on arbitrary text. Any input must either
// parse to valid parameters or throw std::invalid_argument; nothing else.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sim/task/env_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const t2m::sim::EnvParams p = t2m::sim::ParseEnvConfig(text, {}, "fuzz");
    p.Validate();  // what parsed must be valid
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
