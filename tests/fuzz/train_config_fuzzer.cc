// libFuzzer: the train config (env sections + ppo:) on arbitrary text.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "rl/train_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const t2m::rl::TrainConfig c = t2m::rl::ParseTrainConfig(text, {}, "fuzz");
    c.ppo.Validate();
    c.env.Validate();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
