#include "apps/bridge_options.h"

#include "sim/task/env_config.h"

namespace t2m::apps {

hw::BridgeConfig BridgeOptions::Bridge() const {
  hw::BridgeConfig c =
      bridge.empty() ? hw::BridgeConfig{} : hw::LoadBridgeConfig(bridge);
  if (domain >= 0) c.dds.domain_id = domain;
  hw::ValidateBridgeConfig(c);
  return c;
}

sim::EnvParams BridgeOptions::Env() const {
  return sim::LoadEnvConfigForLid(config, overrides, lid);
}

void AddBridgeOptions(CLI::App& cmd, BridgeOptions& o, bool env) {
  cmd.add_option("--bridge", o.bridge, "bridge config YAML (configs/bridge/)");
  cmd.add_option("--domain", o.domain, "DDS domain id (overrides the config)")
      ->check(CLI::Range(0, 232));
  if (!env) return;
  cmd.add_option("--lid", o.lid, sim::LidShapeChoices())
      ->check(CLI::IsMember(sim::LidShapeNames()));
  cmd.add_option("--config", o.config, "env config (scene, tactile, control)");
  cmd.add_option("--set", o.overrides, "env override key=value");
}

}  // namespace t2m::apps
