#include "hw/bridge_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/param_check.h"

namespace t2m::hw {
using common::Require;
namespace {

void CheckKeys(const YAML::Node& node, const std::string& where,
               const std::set<std::string>& allowed) {
  if (!node.IsMap())
    throw std::invalid_argument("bridge config: '" + where + "' must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key))
      throw std::invalid_argument("bridge config: unknown key '" + where + "." +
                                  key + "'");
  }
}

template <typename T>
void Read(const YAML::Node& node, const char* key, const std::string& where,
          T& value) {
  if (!node[key]) return;
  try {
    value = node[key].as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument("bridge config: bad value for '" + where + "." +
                                key + "'");
  }
}

}  // namespace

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

static BridgeConfig ParseBridgeConfigImpl(const std::string& text,
                                          const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("bridge config: not YAML: ") +
                                e.what());
  }
  BridgeConfig c;
  if (!root || root.IsNull()) return c;
  CheckKeys(root, "", {"dds", "hand", "deploy"});
  if (const YAML::Node d = root["dds"]) {
    CheckKeys(d, "dds",
              {"domain_id", "loopback_only", "shared_memory", "topic_prefix",
               "security"});
    Read(d, "domain_id", "dds", c.dds.domain_id);
    Read(d, "loopback_only", "dds", c.dds.loopback_only);
    Read(d, "shared_memory", "dds", c.dds.shared_memory);
    Read(d, "topic_prefix", "dds", c.dds.topic_prefix);
    if (const YAML::Node s = d["security"]) {
      CheckKeys(s, "dds.security",
                {"enabled", "identity_ca", "identity_certificate",
                 "private_key", "permissions_ca", "governance", "permissions"});
      SecurityParams& sec = c.dds.security;
      const std::string w = "dds.security";
      Read(s, "enabled", w, sec.enabled);
      Read(s, "identity_ca", w, sec.identity_ca);
      Read(s, "identity_certificate", w, sec.identity_certificate);
      Read(s, "private_key", w, sec.private_key);
      Read(s, "permissions_ca", w, sec.permissions_ca);
      Read(s, "governance", w, sec.governance);
      Read(s, "permissions", w, sec.permissions);
      for (std::string* file :
           {&sec.identity_ca, &sec.identity_certificate, &sec.private_key,
            &sec.permissions_ca, &sec.governance, &sec.permissions})
        if (!file->empty() && std::filesystem::path(*file).is_relative())
          *file = (std::filesystem::path(base_dir) / *file).string();
    }
  }
  if (const YAML::Node h = root["hand"]) {
    CheckKeys(h, "hand",
              {"kind", "rate", "ema", "watchdog_timeout", "stale_after",
               "max_step", "limit_margin"});
    std::string kind = "sim";
    Read(h, "kind", "hand", kind);
    c.hand.kind = ParseHandKind(kind);
    Read(h, "rate", "hand", c.hand.rate);
    Read(h, "ema", "hand", c.hand.ema);
    Read(h, "watchdog_timeout", "hand", c.hand.safety.watchdog_timeout);
    Read(h, "stale_after", "hand", c.hand.safety.stale_after);
    Read(h, "max_step", "hand", c.hand.safety.max_step);
    Read(h, "limit_margin", "hand", c.hand.safety.limit_margin);
  }
  if (const YAML::Node d = root["deploy"]) {
    CheckKeys(d, "deploy", {"rate", "state_timeout"});
    Read(d, "rate", "deploy", c.deploy.rate);
    Read(d, "state_timeout", "deploy", c.deploy.state_timeout);
  }
  ValidateBridgeConfig(c);
  return c;
}

BridgeConfig ParseBridgeConfig(const std::string& text,
                               const std::string& base_dir) {
  try {
    return ParseBridgeConfigImpl(text, base_dir);
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a name
    throw std::invalid_argument("bridge config: malformed YAML: " + e.msg);
  }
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
