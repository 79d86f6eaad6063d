#include "hw/reality.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "common/config_bindings.h"
#include "common/input_file.h"
#include "sim/task/env_fields.h"

namespace t2m::hw {
namespace {

constexpr double kMaxLatencyMs = 1000;

int Ticks(double seconds, double rate) {
  return static_cast<int>(std::lround(seconds * rate));
}

double ReadNumber(const YAML::Node& node, const std::string& where) {
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw std::invalid_argument("");
    return v;
  } catch (const std::exception&) {
    throw std::invalid_argument(where + ": expected a number, got '" +
                                node.as<std::string>("?") + "'");
  }
}

void ReadLink(const YAML::Node& node, const std::string& file,
              LinkParams& link) {
  if (!node.IsMap())
    throw std::invalid_argument(file + ": link: expected a map");
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      throw std::invalid_argument(file + ": link: expected names as keys");
    const std::string key = kv.first.Scalar();
    std::string where = file;
    where += ": link." + key;
    if (key == "command_latency_ms") {
      link.command_latency_ms = ReadNumber(kv.second, where);
    } else if (key == "state_latency_ms") {
      link.state_latency_ms = ReadNumber(kv.second, where);
    } else if (key == "state_rate") {
      link.state_rate = ReadNumber(kv.second, where);
    } else if (key == "command_drop") {
      link.command_drop = ReadNumber(kv.second, where);
    } else if (key == "seed") {
      const double seed = ReadNumber(kv.second, where);
      // A cast of a negative or huge double is undefined behaviour.
      if (!(seed >= 0 && seed <= 9.0e15) || seed != std::floor(seed))
        throw std::invalid_argument(where +
                                    ": expected an integer in [0, 9e15]");
      link.seed = static_cast<uint64_t>(seed);
    } else {
      throw std::invalid_argument(
          where +
          ": unknown key (command_latency_ms, state_latency_ms, "
          "state_rate, command_drop, seed)");
    }
  }
}

}  // namespace

bool LinkParams::IsIdeal() const {
  return command_latency_ms == 0 && state_latency_ms == 0 && state_rate == 0 &&
         command_drop == 0;
}

int LinkParams::CommandDelayTicks(double hand_rate) const {
  return Ticks(command_latency_ms / 1e3, hand_rate);
}

int LinkParams::StateDelayTicks(double hand_rate) const {
  return Ticks(state_latency_ms / 1e3, hand_rate);
}

int LinkParams::StateEveryTicks(double hand_rate) const {
  return state_rate > 0 ? std::max(1, Ticks(1.0 / state_rate, hand_rate)) : 1;
}

void ValidateLink(const LinkParams& link, double hand_rate) {
  auto in = [](double v, double lo, double hi, const std::string& what) {
    if (!(v >= lo && v <= hi))
      throw std::invalid_argument(
          "reality: link." + what + " = " + std::to_string(v) + " outside [" +
          std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  in(link.command_latency_ms, 0, kMaxLatencyMs, "command_latency_ms");
  in(link.state_latency_ms, 0, kMaxLatencyMs, "state_latency_ms");
  in(link.command_drop, 0, 0.99, "command_drop");
  if (link.state_rate != 0) in(link.state_rate, 1, hand_rate, "state_rate");
}

Reality LoadReality(const std::string& path) {
  return ParseReality(common::ReadInputFile(path, "reality"), path);
}

Reality ParseReality(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("reality '" + path + "': " + e.what());
  }
  if (!root.IsMap())
    throw std::invalid_argument("reality '" + path + "': expected a map");
  Reality r;
  r.name = std::filesystem::path(path).stem().string();
  // Scalars only: yaml-cpp's own conversion error names no key.
  auto scalar = [&](const YAML::Node& node, const std::string& key) {
    if (!node.IsScalar())
      throw std::invalid_argument(path + ": " + key + ": expected a value");
    return node.Scalar();
  };
  // "<path>: <what>: given twice; keep one" (yaml-cpp keeps a repeat).
  auto given_twice = [&path](const std::string& what) {
    std::string message = path;
    message.append(": ").append(what).append(": given twice; keep one");
    return std::invalid_argument(message);
  };
  std::set<std::string> keys;
  for (const auto& kv : root) {
    const std::string key = scalar(kv.first, "a key");
    if (!keys.insert(key).second) throw given_twice(key);
    if (key == "description") {
      r.description = scalar(kv.second, key);
    } else if (key == "set") {
      if (!kv.second.IsMap())
        throw std::invalid_argument(path + ": set: expected a map key: value");
      std::set<std::string> names;
      for (const auto& s : kv.second) {
        const std::string name = scalar(s.first, "set: a key");
        const std::string value = scalar(s.second, "set: " + name);
        if (!names.insert(name).second) throw given_twice("set: " + name);
        // The key and its value's type, named with this file (a wrong one
        // would otherwise surface later as a bare "--set" error).
        std::string source = path;
        source += ": set";
        std::string value_source = source;
        value_source.append(": ").append(name);
        sim::EnvParams scratch;
        sim::EnvFields().bindings().Apply(
            scratch, name, common::LoadYaml(value, value_source), source);
        std::string assignment = name;
        assignment.append("=").append(value);
        r.env_overrides.push_back(assignment);
      }
    } else if (key == "randomize" || key == "sensor_noise") {
      const std::string value = scalar(kv.second, key);
      if (value != "true" && value != "false") {
        std::string message = path;
        message.append(": ").append(key).append(
            ": expected true or false, not '");
        message.append(value).append("'");
        throw std::invalid_argument(message);
      }
      (key == "randomize" ? r.randomize : r.sensor_noise) = value == "true";
    } else if (key == "link") {
      ReadLink(kv.second, path, r.link);
    } else {
      std::string message = path;
      message +=
          ": " + key +
          ": unknown key (description, set, randomize, sensor_noise, link)";
      throw std::invalid_argument(message);
    }
  }
  if (r.description.empty())
    throw std::invalid_argument(path + ": description: required (one line)");
  return r;
}

}  // namespace t2m::hw
