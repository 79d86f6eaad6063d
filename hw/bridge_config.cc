#include "hw/bridge_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"
#include "common/input_file.h"
#include "hw/bridge_fields.h"

namespace t2m::hw {

TactileSource ParseTactileSource(const std::string& name) {
  if (name == "hand") return TactileSource::kHand;
  if (name == "kinematic") return TactileSource::kKinematic;
  throw std::invalid_argument("deploy.tactile '" + name +
                              "': expected hand or kinematic");
}

const char* TactileSourceName(TactileSource source) {
  return source == TactileSource::kHand ? "hand" : "kinematic";
}

void ValidateBridgeConfig(const BridgeConfig& c) {
  BridgeFields().Validate(c);  // every key's declared range
  if (c.ros.node_name.empty() || c.ros.joint_states_topic.empty() ||
      c.ros.controller.empty())
    throw std::invalid_argument(
        "bridge config: ros.node_name, ros.joint_states_topic and "
        "ros.controller must not be empty");
  if (!(c.ros.pst_full_scale > c.ros.pst_zero))
    throw std::invalid_argument(
        "bridge config: ros.pst_full_scale = " +
        std::to_string(c.ros.pst_full_scale) +
        " must be above ros.pst_zero = " + std::to_string(c.ros.pst_zero));
  const SecurityParams& s = c.dds.security;
  if (s.enabled) {
    for (const std::string* file :
         {&s.identity_ca, &s.identity_certificate, &s.private_key,
          &s.permissions_ca, &s.governance, &s.permissions}) {
      if (file->empty() || !std::filesystem::exists(*file))
        throw std::invalid_argument("bridge config: security file '" + *file +
                                    "' does not exist (create test ones with "
                                    "scripts/make_test_pki.sh)");
    }
  }
}

BridgeConfig ParseBridgeConfig(const std::string& text,
                               const std::string& base_dir) {
  const auto& bindings = BridgeFields().bindings();
  const std::string source = "bridge config";
  const YAML::Node root = common::LoadYaml(text, source);
  BridgeConfig c;
  try {
    if (root && !root.IsNull()) bindings.ApplyMap(c, root, "", source);
  } catch (const YAML::Exception& e) {  // anything yaml-cpp still refuses
    throw std::invalid_argument(source + ": malformed YAML: " + e.msg);
  }
  // Security files are relative to the config's folder.
  SecurityParams& sec = c.dds.security;
  for (std::string* file :
       {&sec.identity_ca, &sec.identity_certificate, &sec.private_key,
        &sec.permissions_ca, &sec.governance, &sec.permissions})
    if (!file->empty() && std::filesystem::path(*file).is_relative())
      *file = (std::filesystem::path(base_dir) / *file).string();
  ValidateBridgeConfig(c);
  return c;
}

BridgeConfig WithResolvedRates(BridgeConfig config, double joint_loop_rate,
                               double policy_rate) {
  if (config.hand.rate <= 0) config.hand.rate = joint_loop_rate;
  if (config.deploy.rate <= 0) config.deploy.rate = policy_rate;
  return config;
}

BridgeConfig LoadBridgeConfig(const std::string& path) {
  return ParseBridgeConfig(common::ReadInputFile(path, "bridge config"),
                           std::filesystem::path(path).parent_path().string());
}

}  // namespace t2m::hw
