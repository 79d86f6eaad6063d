// A config's fields, each declared once: its key, where it lives in the
// parameter struct, its unit, its allowed range and a line of help. From
// the declarations come the YAML/--set bindings (with the duplicate-key and
// unknown-key checks of config_bindings.h), the range validation and the
// generated reference (docs/config.md, `tac2motion config docs`). Checks
// that relate two fields (min <= max) stay in the struct's Validate().
#ifndef T2M_COMMON_CONFIG_FIELDS_H_
#define T2M_COMMON_CONFIG_FIELDS_H_

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "common/config_bindings.h"
#include "common/param_check.h"

namespace t2m::common {

// An interval; either end may be open or absent (infinite).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;

  static Range Closed(double a, double b) { return {a, b, false, false}; }
  static Range OpenClosed(double a, double b) { return {a, b, true, false}; }
  static Range ClosedOpen(double a, double b) { return {a, b, false, true}; }
  static Range Open(double a, double b) { return {a, b, true, true}; }
  static Range AtLeast(double a) { return Range{a}; }
  static Range Above(double a) {
    Range r{a};
    r.min_open = true;
    return r;
  }
  static Range Any() { return Range{}; }

  // A closed end admits rounding (1e-12 relative): a grid of radii computed
  // as min + step·i may land a hair beyond its bound.
  bool Contains(double v) const {
    auto slack = [](double b) { return 1e-12 * std::max(1.0, std::abs(b)); };
    return (min_open ? v > min : v >= min - slack(min)) &&
           (max_open ? v < max : v <= max + slack(max));
  }
  // "[0.03, 0.045]", "> 0", ">= 1", "any"
  std::string Text() const;
};

std::string FormatNumber(double v);  // shortest round-trip text

template <typename Params>
class ConfigFields {
 public:
  using Setter = typename ConfigBindings<Params>::Setter;
  struct Field {
    std::string key, type, unit, help, range;
    Setter set;
    std::function<std::string(const Params&)> show;  // the value as text
    std::function<void(const Params&)> check;        // throws when out of range
    bool listed = true;  // false for an alias (not in the reference)
  };

  // A number (double or int) with a range.
  // `ref` maps the struct to the field (a lambda returning a reference).
  template <typename Ref>
  void Number(const std::string& key, Ref ref, Range range,
              const std::string& unit, const std::string& help) {
    using T = std::remove_reference_t<std::invoke_result_t<Ref, Params&>>;
    const std::string unit_suffix = unit.empty() ? "" : " " + unit;
    Add({key, std::is_integral_v<T> ? "integer" : "number", unit, help,
         range.Text(),
         [ref, key](Params& p, const YAML::Node& n) {
           ref(p) = ReadValue<T>(n, key);
         },
         [ref](const Params& p) {
           const T v = ref(const_cast<Params&>(p));
           if constexpr (std::is_integral_v<T>) return std::to_string(v);
           return FormatNumber(static_cast<double>(v));
         },
         [ref, key, range, unit_suffix](const Params& p) {
           const double v = static_cast<double>(ref(const_cast<Params&>(p)));
           Require(range.Contains(v), key, v, range.Text() + unit_suffix);
         }});
  }
  template <typename Ref>
  void Flag(const std::string& key, Ref ref, const std::string& help) {
    Add({key, "flag", "", help, "true | false",
         [ref, key](Params& p, const YAML::Node& n) {
           ref(p) = ReadValue<bool>(n, key);
         },
         [ref](const Params& p) {
           return std::string(ref(const_cast<Params&>(p)) ? "true" : "false");
         },
         nullptr});
  }
  // An interval [lo, hi] (a YAML list of two numbers), both ends within
  // `range` and lo <= hi.
  template <typename Ref>
  void Interval(const std::string& key, Ref ref, Range range,
                const std::string& unit, const std::string& help) {
    const std::string unit_suffix = unit.empty() ? "" : " " + unit;
    Add({key, "interval", unit, help, "[lo, hi] in " + range.Text(),
         [ref, key](Params& p, const YAML::Node& n) {
           const auto v = ReadValue<std::vector<double>>(n, key);
           if (v.size() != 2)
             throw std::invalid_argument(key + " must be [lo, hi]");
           ref(p) = {v[0], v[1]};
         },
         [ref](const Params& p) {
           const std::array<double, 2>& v = ref(const_cast<Params&>(p));
           return "[" + FormatNumber(v[0]) + ", " + FormatNumber(v[1]) + "]";
         },
         [ref, key, range, unit_suffix](const Params& p) {
           const std::array<double, 2>& v = ref(const_cast<Params&>(p));
           for (double end : v)
             Require(range.Contains(end), key, end, range.Text() + unit_suffix);
           Require(v[0] <= v[1], key, v[0], "lo <= hi");
         }});
  }
  // Free text (a path, a name the config's reader checks).
  template <typename Ref>
  void Text(const std::string& key, Ref ref, const std::string& help) {
    Add({key, "text", "", help, "any",
         [ref, key](Params& p, const YAML::Node& n) {
           ref(p) = ReadValue<std::string>(n, key);
         },
         [ref](const Params& p) {
           const std::string& v = ref(const_cast<Params&>(p));
           return v.empty() ? std::string("\"\"") : v;
         },
         nullptr});
  }
  // Anything else (a name from a list, a list): its own setter, its shown
  // value and the text of what it accepts.
  void Custom(const std::string& key, const std::string& type, Setter set,
              std::function<std::string(const Params&)> show,
              const std::string& accepts, const std::string& help) {
    Add({key, type, "", help, accepts, std::move(set), std::move(show),
         nullptr});
  }
  // A second key for the same setter (e.g. `virtual_torque: on` beside
  // `virtual_torque.mode: on`), not listed in the reference.
  void Alias(const std::string& key, Setter set) {
    Add({key, "", "", "", "", std::move(set), nullptr, nullptr, false});
  }
  // Every field of a nested struct's table, under the same keys.
  template <typename Sub, typename Ref>
  void Include(const ConfigFields<Sub>& sub, Ref ref) {
    for (const auto& f : sub.fields()) {
      Field g{f.key,   f.type,  f.unit,  f.help,  f.range,
              nullptr, nullptr, nullptr, f.listed};
      g.set = [ref, set = f.set](Params& p, const YAML::Node& n) {
        set(ref(p), n);
      };
      if (f.show)
        g.show = [ref, show = f.show](const Params& p) {
          return show(ref(const_cast<Params&>(p)));
        };
      if (f.check)
        g.check = [ref, check = f.check](const Params& p) {
          check(ref(const_cast<Params&>(p)));
        };
      Add(std::move(g));
    }
  }

  const ConfigBindings<Params>& bindings() const { return bindings_; }
  const std::vector<Field>& fields() const { return fields_; }

  // Every declared range; throws std::invalid_argument naming the first
  // field out of its range.
  void Validate(const Params& p) const {
    for (const Field& f : fields_)
      if (f.check) f.check(p);
  }

  // A markdown table of every key with its default (from `defaults`).
  std::string Reference(const Params& defaults) const {
    std::string out =
        "| key | type | default | range | unit | meaning |\n"
        "|---|---|---|---|---|---|\n";
    for (const Field& f : fields_)
      if (f.listed)
        out.append("| `")
            .append(f.key)
            .append("` | ")
            .append(f.type)
            .append(" | ")
            .append(Escape(f.show(defaults)))
            .append(" | ")
            .append(Escape(f.range))
            .append(" | ")
            .append(f.unit)
            .append(" | ")
            .append(Escape(f.help))
            .append(" |\n");
    return out;
  }

 private:
  static std::string Escape(const std::string& s) {
    std::string out;
    for (char c : s) {
      if (c == '|') out += '\\';
      out += c;
    }
    return out;
  }
  void Add(Field f) {
    for (const Field& existing : fields_)
      if (existing.key == f.key)
        throw std::logic_error("config key '" + f.key + "' declared twice");
    bindings_.Bind(f.key, f.set);
    fields_.push_back(std::move(f));
  }

  ConfigBindings<Params> bindings_;
  std::vector<Field> fields_;
};

}  // namespace t2m::common

#endif  // T2M_COMMON_CONFIG_FIELDS_H_
