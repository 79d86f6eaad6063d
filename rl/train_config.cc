#include "rl/train_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"
#include "common/input_file.h"
#include "sim/task/env_config.h"

namespace t2m::rl {

static TrainConfig ParseTrainConfigImpl(
    const std::string& text, const std::vector<std::string>& overrides,
    const std::string& source) {
  TrainConfig config;
  config.source_text = text;
  const auto& bindings = PpoFields().bindings();
  const YAML::Node root = common::LoadYaml(text, source);
  std::vector<std::string> env_overrides;
  for (const std::string& o : overrides)
    if (o.rfind("ppo.", 0) != 0) env_overrides.push_back(o);
  if (root.IsMap() && root["ppo"])
    bindings.ApplyMap(config.ppo, root["ppo"], "ppo.", source);
  // The env parser reads everything but the ppo section, from the same
  // parsed document.
  config.env = sim::ParseEnvConfigNode(root, env_overrides, source);
  for (const std::string& o : overrides)
    if (o.rfind("ppo.", 0) == 0) bindings.ApplyOverride(config.ppo, o);
  try {
    config.ppo.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return config;
}

TrainConfig ParseTrainConfig(const std::string& text,
                             const std::vector<std::string>& overrides,
                             const std::string& source) {
  try {
    return ParseTrainConfigImpl(text, overrides, source);
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a name
    throw std::invalid_argument(source + ": malformed YAML: " + e.msg);
  }
}

TrainConfig LoadTrainConfig(const std::string& path,
                            const std::vector<std::string>& overrides) {
  return ParseTrainConfig(common::ReadInputFile(path, "config"), overrides,
                          path);
}

}  // namespace t2m::rl
