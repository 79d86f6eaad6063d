#include "sim/task/env_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"
#include "common/input_file.h"
#include "sim/task/env_fields.h"
#include "sim/task/task_version.h"

namespace t2m::sim {
namespace {

// `task: {version: N}` (or `task.version: N`) in the document, then the last
// `--set task.version=N`; 1 when neither says.
int TaskVersionOf(const YAML::Node& root,
                  const std::vector<std::string>& overrides,
                  const std::string& source) {
  EnvParams probe;
  if (root.IsMap()) {
    YAML::Node only(YAML::NodeType::Map);
    if (root["task"]) only["task"] = root["task"];
    if (root["task.version"]) only["task.version"] = root["task.version"];
    EnvFields().bindings().ApplyMap(probe, only, "", source);
  }
  for (const std::string& o : overrides)
    if (o.rfind("task.version=", 0) == 0)
      EnvFields().bindings().ApplyOverride(probe, o);
  return probe.task_version;
}

}  // namespace

EnvParams ParseEnvConfig(const std::string& text,
                         const std::vector<std::string>& overrides,
                         const std::string& source) {
  return ParseEnvConfigNode(common::LoadYaml(text, source), overrides, source);
}

EnvParams ParseEnvConfigNode(const YAML::Node& root,
                             const std::vector<std::string>& overrides,
                             const std::string& source) {
  const auto& bindings = EnvFields().bindings();
  EnvParams params;
  // The task version first: its defaults are what the other keys apply over.
  try {
    params.task_version = TaskVersionOf(root, overrides, source);
    for (const TaskDefault& d : TaskVersionDefaults(params.task_version))
      bindings.ApplyOverride(params, d.key + "=" + d.value);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();  // ApplyMap's errors name the source
    throw std::invalid_argument(
        what.rfind(source + ":", 0) == 0 ? what : source + ": " + what);
  }
  try {
    if (root.IsMap()) {
      // A train config (or a run's config.yaml) also has a `ppo:` section,
      // which is the trainer's: the env reads everything else.
      YAML::Node env = YAML::Clone(root);
      env.remove("ppo");
      bindings.ApplyMap(params, env, "", source);
    } else if (!root.IsNull()) {
      bindings.ApplyMap(params, root, "", source);  // names the problem
    }
  } catch (const YAML::Exception& e) {  // anything yaml-cpp still refuses
    throw std::invalid_argument(source + ": malformed YAML: " + e.msg);
  }
  for (const std::string& o : overrides) bindings.ApplyOverride(params, o);
  try {
    params.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return params;
}

void RequireConfigFile(const std::string& path) {
  common::RequireRegularFile(path, "config");
}

EnvParams LoadEnvConfig(const std::string& path,
                        const std::vector<std::string>& overrides) {
  RequireConfigFile(path);
  YAML::Node probe;
  try {
    probe = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument("cannot read config '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": YAML syntax error: " + e.msg);
  }
  YAML::Emitter out;
  out << probe;
  return ParseEnvConfig(out.c_str(), overrides, path);
}

EnvParams LoadEnvConfigForLid(const std::string& path,
                              std::vector<std::string> overrides,
                              const std::string& lid_shape) {
  overrides.push_back("lid.shape=" + lid_shape);
  return path.empty() ? ParseEnvConfig("", overrides)
                      : LoadEnvConfig(path, overrides);
}

}  // namespace t2m::sim
