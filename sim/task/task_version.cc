#include "sim/task/task_version.h"

#include <yaml-cpp/yaml.h>

#include <map>
#include <stdexcept>

#include "sim/task/task_version_files.h"  // generated: kTaskVersionFiles

namespace t2m::sim {
namespace {

std::vector<TaskVersion> LoadAll() {
  std::vector<TaskVersion> versions(1);
  versions[0].name = "v1 (60 Hz, light lid, distance tactile; EnvParams{})";
  std::map<int, TaskVersion> by_number;
  for (const TaskVersionFile& f : kTaskVersionFiles) {
    TaskVersion v = ParseTaskVersion(f.text, f.name);
    if (v.version <= 1 || by_number.count(v.version))
      throw std::logic_error(std::string(f.name) + ": version " +
                             std::to_string(v.version) +
                             " is v1 or given twice");
    by_number[v.version] = std::move(v);
  }
  for (auto& [number, v] : by_number) {
    if (number != static_cast<int>(versions.size()) + 1)
      throw std::logic_error("task versions are not consecutive at v" +
                             std::to_string(number));
    if (v.base < 1 || v.base >= number)
      throw std::logic_error("task v" + std::to_string(number) +
                             ": base must be an earlier version");
    versions.push_back(std::move(v));
  }
  return versions;
}

std::vector<std::vector<TaskDefault>> ResolveAll(
    const std::vector<TaskVersion>& versions) {
  std::vector<std::vector<TaskDefault>> resolved(versions.size());
  for (size_t i = 1; i < versions.size(); ++i) {
    resolved[i] = resolved[versions[i].base - 1];  // applied first
    resolved[i].insert(resolved[i].end(), versions[i].own.begin(),
                       versions[i].own.end());
  }
  return resolved;
}

std::string Known() {
  std::string out;
  for (const TaskVersion& v : TaskVersions())
    out += (out.empty() ? "" : ", ") + std::to_string(v.version) + " (" +
           v.name + ")";
  return out;
}

}  // namespace

TaskVersion ParseTaskVersion(const std::string& yaml_text,
                             const std::string& source) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    TaskVersion v;
    v.version = root["version"].as<int>();
    v.base = root["base"].as<int>();
    v.name = root["name"].as<std::string>();
    for (const YAML::Node& d : root["defaults"]) {
      TaskDefault item{d["key"].as<std::string>(), d["value"].as<std::string>(),
                       d["source"].as<std::string>()};
      if (item.source.empty())
        throw std::invalid_argument(item.key + " has no source");
      v.own.push_back(std::move(item));
    }
    return v;
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source +
                                ": malformed task version file: " + e.msg);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

const std::vector<TaskVersion>& TaskVersions() {
  static const std::vector<TaskVersion> kVersions = LoadAll();
  return kVersions;
}

int LatestTaskVersion() { return static_cast<int>(TaskVersions().size()); }

const std::vector<TaskDefault>& TaskVersionDefaults(int version) {
  static const std::vector<std::vector<TaskDefault>> kResolved =
      ResolveAll(TaskVersions());
  if (version < 1 || version > LatestTaskVersion())
    throw std::invalid_argument("task.version " + std::to_string(version) +
                                ": expected one of " + Known());
  return kResolved[version - 1];
}

std::string TaskVersionReference() {
  std::string out =
      "## Task versions\n\n"
      "`task.version: N` starts from that version's values instead of the "
      "defaults above; a config's own keys apply over them. A config "
      "without `task.version` is v1, the task of every policy trained before "
      "2026-12-19. Each version is one data file, "
      "`sim/task/versions/vN.yaml`, applied over its base.\n";
  for (const TaskVersion& v : TaskVersions()) {
    if (v.version == 1) continue;
    out += "\n### v" + std::to_string(v.version) + ": " + v.name +
           "\n\nOver v" + std::to_string(v.base) +
           ":\n\n| key | value | source |\n|---|---|---|\n";
    for (const TaskDefault& d : v.own)
      out += "| `" + d.key + "` | " + d.value + " | " + d.source + " |\n";
  }
  return out;
}

}  // namespace t2m::sim
