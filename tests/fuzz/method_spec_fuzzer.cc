// libFuzzer: `compare --method` specs from arbitrary text. Any spec parses
// to a non-empty name free of separators and a non-empty target (and a
// non-empty config after '@'), or throws std::invalid_argument.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "apps/method_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const t2m::apps::MethodSpec m = t2m::apps::ParseMethodSpec(text);
    if (m.name.empty() || m.target.empty() ||
        m.name.find_first_of(",\"\n\r|") != std::string::npos ||
        (text.find('@', text.find('=')) != std::string::npos &&
         m.config.empty()))
      std::abort();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
