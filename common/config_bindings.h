// The one way a YAML config becomes a parameter struct (the env, PPO,
// bridge and gait-schedule configs): a table from dotted keys ("lid.radius")
// to setters, a walker that turns nested maps into dotted keys, and one set
// of one-line errors naming the source and the key:
//   "<source>: unknown key 'lid.radios'", "<source>: bad value for 'x'",
//   "<source>: x = .nan is not a finite number", "<source>: duplicate key".
#ifndef T2M_COMMON_CONFIG_BINDINGS_H_
#define T2M_COMMON_CONFIG_BINDINGS_H_

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace t2m::common {

// Parses YAML text; a syntax error is "<source>: YAML syntax error: ...".
YAML::Node LoadYaml(const std::string& text, const std::string& source);

// A scalar (or list) as T; floating-point values must be finite (.nan and
// .inf parse as doubles). Throws YAML::Exception for a value of another type.
template <typename T>
T ReadValue(const YAML::Node& node, const std::string& key) {
  T value = node.as<T>();
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(value))
      throw std::invalid_argument(key + " = " + node.Scalar() +
                                  " is not a finite number");
  return value;
}

template <typename Params>
class ConfigBindings {
 public:
  using Setter = std::function<void(Params&, const YAML::Node&)>;

  // Any setter: it may throw std::invalid_argument (prefixed with the
  // source) or YAML::Exception ("bad value").
  void Bind(const std::string& key, Setter setter) {
    setters_[key] = std::move(setter);
  }
  // A field reached through an accessor (nested structs).
  template <typename T>
  void Field(const std::string& key, T& (*field)(Params&)) {
    Bind(key, [field, key](Params& p, const YAML::Node& n) {
      field(p) = ReadValue<T>(n, key);
    });
  }
  // A direct member of Params.
  template <typename T>
  void Member(const std::string& key, T Params::*member) {
    Bind(key, [member, key](Params& p, const YAML::Node& n) {
      p.*member = ReadValue<T>(n, key);
    });
  }

  void Apply(Params& p, const std::string& key, const YAML::Node& value,
             const std::string& source) const {
    const auto it = setters_.find(key);
    if (it == setters_.end())
      throw std::invalid_argument(source + ": unknown key '" + key + "'");
    try {
      it->second(p, value);
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(source + ": bad value for '" + key + "'");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(source + ": " + e.what());
    }
  }

  // Every leaf of `map` (nested maps give dotted keys after `prefix`). A
  // key given twice in any spelling (repeated, or nested and dotted:
  // `task: {version: 2}` beside `task.version: 1`) is an error naming both.
  void ApplyMap(Params& p, const YAML::Node& map, const std::string& prefix,
                const std::string& source) const {
    std::map<std::string, std::string> written;  // leaf key -> its spelling
    ApplyMapOnce(p, map, prefix, "", source, written);
  }

  // A command-line "key=value" (--set).
  void ApplyOverride(Params& p, const std::string& assignment) const {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--set '" + assignment +
                                  "': expected key=value");
    Apply(p, assignment.substr(0, eq),
          LoadYaml(assignment.substr(eq + 1), "--set"), "--set");
  }

 private:
  void ApplyMapOnce(Params& p, const YAML::Node& map, const std::string& prefix,
                    const std::string& spelled_prefix,
                    const std::string& source,
                    std::map<std::string, std::string>& written) const {
    if (!map.IsMap())
      throw std::invalid_argument(
          source + (prefix.empty()
                        ? ": expected a mapping at the top level"
                        : ": '" + prefix.substr(0, prefix.size() - 1) +
                              "' must be a mapping"));
    std::set<std::string> seen;  // yaml-cpp keeps duplicate keys silently
    for (const auto& item : map) {
      if (!item.first.IsScalar())  // e.g. "? [a, b]: 1" or a null key
        throw std::invalid_argument(source + ": a key under '" + prefix +
                                    "' is not a name");
      const std::string name = item.first.as<std::string>();
      const std::string key = prefix + name;
      if (!seen.insert(name).second)
        throw std::invalid_argument(source + ": duplicate key '" + key + "'");
      // How the file spells it: "task: version" (nested), "task.version".
      const std::string spelled = spelled_prefix + name;
      if (item.second.IsMap()) {
        ApplyMapOnce(p, item.second, key + ".", spelled + ": ", source,
                     written);
        continue;
      }
      // The same leaf spelled two ways.
      const auto [it, fresh] = written.emplace(key, spelled);
      if (!fresh)
        throw std::invalid_argument(source + ": key '" + key +
                                    "' is given twice (as '" + it->second +
                                    "' and as '" + spelled + "'); keep one");
      Apply(p, key, item.second, source);
    }
  }

  std::map<std::string, Setter> setters_;
};

}  // namespace t2m::common

#endif  // T2M_COMMON_CONFIG_BINDINGS_H_
