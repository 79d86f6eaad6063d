// libFuzzer: loading a policy/checkpoint file from arbitrary bytes. Any file
// must load (and then act with finite actions) or throw std::runtime_error.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rl/policy_controller.h"
#include "sim/task/observation_layout.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      "/tmp/t2m_fuzz_checkpoint_" + std::to_string(::getpid()) + ".pt";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data),
              static_cast<std::streamsize>(size));
  }
  try {
    t2m::rl::PolicyController policy(path);
    t2m::sim::ObservationLayout layout;
    layout.obs_dim = policy.obs_dim();
    std::vector<double> obs(layout.obs_dim, 0.5);
    double action[256];
    policy.Act(layout, obs.data(), action);
    for (int i = 0; i < 22 && i < 256; ++i)
      if (!std::isfinite(action[i])) std::abort();  // loaded weights are finite
  } catch (const std::runtime_error&) {
  }
  return 0;
}
