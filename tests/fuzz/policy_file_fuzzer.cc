// libFuzzer: a self-describing policy file (weights, normalizers, progress
// and the embedded training config, version and encoder) from arbitrary
// bytes, seeded with a tiny real one. Any file reads with a config the env
// parser takes, or throws std::runtime_error / std::invalid_argument.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "rl/policy_file.h"
#include "sim/task/env_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      "/tmp/t2m_fuzz_policy_" + std::to_string(::getpid()) + ".pt";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data),
              static_cast<std::streamsize>(size));
  }
  try {
    const t2m::rl::PolicyFileInfo info = t2m::rl::ReadPolicyFile(path);
    if (info.self_describing())
      t2m::sim::ParseEnvConfig(info.metadata.env_config, {}, "fuzz").Validate();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
