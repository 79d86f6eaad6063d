// libFuzzer: the DDS bridge YAML on arbitrary text.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hw/bridge_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const t2m::hw::BridgeConfig c = t2m::hw::ParseBridgeConfig(text, "fuzz");
    t2m::hw::ValidateBridgeConfig(c);
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
