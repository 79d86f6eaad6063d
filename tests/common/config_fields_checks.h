// The generic tests every declared config table gets (as crocoddyl's
// factory tests run over every model): each key's default round-trips
// through `--set`, and a value beyond each end of a number's declared range
// is refused with the key named. `parse(assignments)` parses the defaults
// with those "key=value" overrides and validates, throwing
// std::invalid_argument on a bad one.
#ifndef T2M_TESTS_COMMON_CONFIG_FIELDS_CHECKS_H_
#define T2M_TESTS_COMMON_CONFIG_FIELDS_CHECKS_H_

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/config_fields.h"

namespace t2m::testing {

template <typename Params>
using ParseWith =
    std::function<Params(const std::vector<std::string>& assignments)>;

template <typename Params>
void ExpectDefaultsRoundTrip(const common::ConfigFields<Params>& fields,
                             const ParseWith<Params>& parse) {
  const Params defaults{};
  for (const auto& f : fields.fields()) {
    if (!f.listed) continue;
    const std::string shown = f.show(defaults);
    const Params parsed = parse({f.key + "=" + shown});
    EXPECT_EQ(f.show(parsed), shown) << f.key;
  }
}

// Values just outside a range text: "[a, b]", "(a, b]", ">= a", "> a".
inline std::vector<std::string> OutsideOf(const std::string& range,
                                          bool integer) {
  std::vector<double> outside;
  if (range[0] == '[' || range[0] == '(') {
    const size_t comma = range.find(',');
    const double lo = std::stod(range.substr(1, comma - 1));
    const double hi = std::stod(range.substr(comma + 1));
    outside = {range[0] == '(' ? lo : lo - 1,
               range.back() == ')' ? hi : hi + 1};
  } else if (range.rfind(">=", 0) == 0) {
    outside = {std::stod(range.substr(2)) - 1};
  } else if (range.rfind(">", 0) == 0) {
    outside = {std::stod(range.substr(1))};
  }
  std::vector<std::string> text;
  for (double v : outside)
    text.push_back(integer ? std::to_string(static_cast<long>(std::floor(v)))
                           : std::to_string(v));
  return text;
}

// Returns how many out-of-range values were tried.
template <typename Params>
int ExpectRangesEnforced(const common::ConfigFields<Params>& fields,
                         const ParseWith<Params>& parse) {
  int tried = 0;
  for (const auto& f : fields.fields()) {
    if (f.type != "number" && f.type != "integer") continue;
    for (const std::string& value : OutsideOf(f.range, f.type == "integer")) {
      std::string error;
      try {
        parse({f.key + "=" + value});
      } catch (const std::invalid_argument& e) {
        error = e.what();
      }
      EXPECT_NE(error.find(f.key), std::string::npos)
          << f.key << "=" << value << " gave '" << error << "'";
      ++tried;
    }
  }
  return tried;
}

}  // namespace t2m::testing

#endif  // T2M_TESTS_COMMON_CONFIG_FIELDS_CHECKS_H_
