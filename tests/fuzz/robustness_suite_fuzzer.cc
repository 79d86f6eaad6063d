// libFuzzer: a robustness-suite file (eval --suite) from arbitrary text.
// Any input parses to bands whose overrides the env parser takes, or
// throws std::invalid_argument; nothing else.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sim/eval/robustness_suite.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)t2m::sim::ParseRobustnessSuite(text, "fuzz.yaml");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
