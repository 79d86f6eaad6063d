// YAML configuration → EnvParams. Keys are dotted paths ("lid.radius",
// "reward.variant", ...); unknown keys and bad values are errors naming the
// key and the file. Overrides use the same paths: "--set lid.radius=0.035".
#ifndef T2M_SIM_TASK_ENV_CONFIG_H_
#define T2M_SIM_TASK_ENV_CONFIG_H_

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "sim/task/env_params.h"

namespace t2m::sim {

// Throws std::invalid_argument with one line unless `path` is a regular
// file (a folder would read as an empty config, i.e. the defaults).
void RequireConfigFile(const std::string& path);

// Parses a YAML document (from a file if `is_path`), applies it over the
// defaults, then the overrides ("key=value"), then validates.
EnvParams LoadEnvConfig(const std::string& path,
                        const std::vector<std::string>& overrides = {});
EnvParams ParseEnvConfig(const std::string& yaml_text,
                         const std::vector<std::string>& overrides = {},
                         const std::string& source = "<string>");
// The same from a document already parsed (a train config's, whose `ppo:`
// section is the trainer's and is skipped here).
EnvParams ParseEnvConfigNode(const YAML::Node& root,
                             const std::vector<std::string>& overrides,
                             const std::string& source);

// What every command does: the config file (or the defaults when `path` is
// empty), then the overrides, then lid.shape = `lid_shape`.
EnvParams LoadEnvConfigForLid(const std::string& path,
                              std::vector<std::string> overrides,
                              const std::string& lid_shape);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ENV_CONFIG_H_
