// The options every DDS bridge command shares (hwsim, deploy, hwping,
// estop, ros-adapter): the bridge config and, for those that simulate or
// observe, the env config.
#ifndef T2M_APPS_BRIDGE_OPTIONS_H_
#define T2M_APPS_BRIDGE_OPTIONS_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "hw/bridge_config.h"
#include "sim/task/env_params.h"

namespace t2m::apps {

struct BridgeOptions {
  std::string bridge;  // YAML; empty = defaults
  int domain = -1;     // overrides dds.domain_id when >= 0
  std::string lid = sim::LidShapeRegistry().front().name;
  std::string config;
  std::vector<std::string> overrides;

  // The bridge config with the command-line overrides, validated.
  hw::BridgeConfig Bridge() const;
  sim::EnvParams Env() const;
};

// --bridge, --domain; with `env` also --lid, --config, --set.
void AddBridgeOptions(CLI::App& cmd, BridgeOptions& o, bool env = true);

}  // namespace t2m::apps

#endif  // T2M_APPS_BRIDGE_OPTIONS_H_
