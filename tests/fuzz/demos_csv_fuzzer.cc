// libFuzzer: the warm-start demos.csv reader on arbitrary bytes (2 obs,
// 2 state, 2 action columns).
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "rl/demo_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      "/tmp/t2m_fuzz_demos_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data),
              static_cast<std::streamsize>(size));
  }
  try {
    t2m::rl::LoadDemos(path, 2, 2, 2, 0.99, 0.01);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
