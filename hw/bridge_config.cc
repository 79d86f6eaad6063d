#include "hw/bridge_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"
#include "common/param_check.h"

namespace t2m::hw {
using common::Require;
namespace {

using Bindings = common::ConfigBindings<BridgeConfig>;

Bindings MakeBindings() {
  Bindings b;
  b.Field<int>("dds.domain_id",
               [](BridgeConfig& c) -> int& { return c.dds.domain_id; });
  b.Field<bool>("dds.loopback_only",
                [](BridgeConfig& c) -> bool& { return c.dds.loopback_only; });
  b.Field<bool>("dds.shared_memory",
                [](BridgeConfig& c) -> bool& { return c.dds.shared_memory; });
  b.Field<std::string>("dds.topic_prefix", [](BridgeConfig& c) -> std::string& {
    return c.dds.topic_prefix;
  });
  b.Field<bool>("dds.security.enabled", [](BridgeConfig& c) -> bool& {
    return c.dds.security.enabled;
  });
  b.Field<std::string>("dds.security.identity_ca",
                       [](BridgeConfig& c) -> std::string& {
                         return c.dds.security.identity_ca;
                       });
  b.Field<std::string>("dds.security.identity_certificate",
                       [](BridgeConfig& c) -> std::string& {
                         return c.dds.security.identity_certificate;
                       });
  b.Field<std::string>("dds.security.private_key",
                       [](BridgeConfig& c) -> std::string& {
                         return c.dds.security.private_key;
                       });
  b.Field<std::string>("dds.security.permissions_ca",
                       [](BridgeConfig& c) -> std::string& {
                         return c.dds.security.permissions_ca;
                       });
  b.Field<std::string>("dds.security.governance",
                       [](BridgeConfig& c) -> std::string& {
                         return c.dds.security.governance;
                       });
  b.Field<std::string>("dds.security.permissions",
                       [](BridgeConfig& c) -> std::string& {
                         return c.dds.security.permissions;
                       });
  b.Bind("hand.kind", [](BridgeConfig& c, const YAML::Node& n) {
    c.hand.kind = ParseHandKind(n.as<std::string>());
  });
  b.Field<double>("hand.rate",
                  [](BridgeConfig& c) -> double& { return c.hand.rate; });
  b.Field<double>("hand.ema",
                  [](BridgeConfig& c) -> double& { return c.hand.ema; });
  b.Field<double>("hand.watchdog_timeout", [](BridgeConfig& c) -> double& {
    return c.hand.safety.watchdog_timeout;
  });
  b.Field<double>("hand.stale_after", [](BridgeConfig& c) -> double& {
    return c.hand.safety.stale_after;
  });
  b.Field<double>("hand.max_step", [](BridgeConfig& c) -> double& {
    return c.hand.safety.max_step;
  });
  b.Field<double>("hand.limit_margin", [](BridgeConfig& c) -> double& {
    return c.hand.safety.limit_margin;
  });
  b.Field<double>("deploy.rate",
                  [](BridgeConfig& c) -> double& { return c.deploy.rate; });
  b.Field<double>("deploy.state_timeout", [](BridgeConfig& c) -> double& {
    return c.deploy.state_timeout;
  });
  b.Bind("deploy.tactile", [](BridgeConfig& c, const YAML::Node& n) {
    c.deploy.tactile = ParseTactileSource(n.as<std::string>());
  });
  using Text = std::string;
  b.Field<Text>("ros.master_uri",
                [](BridgeConfig& c) -> Text& { return c.ros.master_uri; });
  b.Field<Text>("ros.node_name",
                [](BridgeConfig& c) -> Text& { return c.ros.node_name; });
  b.Field<Text>("ros.joint_states_topic", [](BridgeConfig& c) -> Text& {
    return c.ros.joint_states_topic;
  });
  b.Field<Text>("ros.controller",
                [](BridgeConfig& c) -> Text& { return c.ros.controller; });
  b.Field<Text>("ros.joint_prefix",
                [](BridgeConfig& c) -> Text& { return c.ros.joint_prefix; });
  b.Field<double>("ros.time_from_start", [](BridgeConfig& c) -> double& {
    return c.ros.time_from_start;
  });
  b.Field<double>("ros.state_timeout", [](BridgeConfig& c) -> double& {
    return c.ros.state_timeout;
  });
  return b;
}

}  // namespace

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
  Require(c.dds.domain_id >= 0 && c.dds.domain_id <= 232, "dds.domain_id",
          c.dds.domain_id, "[0, 232]");
  Require(c.hand.rate >= 1 && c.hand.rate <= 1000, "hand.rate", c.hand.rate,
          "[1, 1000] Hz");
  Require(c.hand.ema > 0 && c.hand.ema <= 1, "hand.ema", c.hand.ema, "(0, 1]");
  Require(c.hand.safety.watchdog_timeout > 0, "hand.watchdog_timeout",
          c.hand.safety.watchdog_timeout, "> 0 s");
  Require(c.hand.safety.stale_after > 0, "hand.stale_after",
          c.hand.safety.stale_after, "> 0 s");
  Require(c.hand.safety.limit_margin >= 0 && c.hand.safety.limit_margin <= 0.5,
          "hand.limit_margin", c.hand.safety.limit_margin, "[0, 0.5] rad");
  Require(c.hand.safety.max_step > 0, "hand.max_step", c.hand.safety.max_step,
          "> 0 rad");
  Require(c.deploy.rate >= 1 && c.deploy.rate <= 1000, "deploy.rate",
          c.deploy.rate, "[1, 1000] Hz");
  Require(c.ros.time_from_start > 0 && c.ros.time_from_start <= 1,
          "ros.time_from_start", c.ros.time_from_start, "(0, 1] s");
  Require(c.ros.state_timeout > 0, "ros.state_timeout", c.ros.state_timeout,
          "> 0 s");
  if (c.ros.node_name.empty() || c.ros.joint_states_topic.empty() ||
      c.ros.controller.empty())
    throw std::invalid_argument(
        "bridge config: ros.node_name, ros.joint_states_topic and "
        "ros.controller must not be empty");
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
  static const Bindings bindings = MakeBindings();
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

BridgeConfig LoadBridgeConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument("bridge config: cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return ParseBridgeConfig(text.str(),
                           std::filesystem::path(path).parent_path().string());
}

}  // namespace t2m::hw
