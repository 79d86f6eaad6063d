// Command-line value checks with one-line messages. CLI11's Range lets NaN
// through (every comparison with NaN is false) and its NonNegativeNumber
// prints DBL_MAX in full; these say what is wrong in plain words.
#ifndef T2M_APPS_CLI_CHECKS_H_
#define T2M_APPS_CLI_CHECKS_H_

#include <CLI/CLI.hpp>
#include <cmath>
#include <sstream>
#include <string>

namespace t2m::apps {

// A finite number in [lo, hi].
inline CLI::Validator FiniteIn(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  return CLI::Validator(
      [lo, hi, r = range.str()](std::string& text) -> std::string {
        double v = 0;
        std::istringstream in(text);
        if (!(in >> v) || !in.eof() || !std::isfinite(v) || v < lo || v > hi)
          return "'" + text + "' is not a number in " + r;
        return "";
      },
      range.str());
}

// A value that says something: an empty one (--lid "", --suite "") would
// otherwise fall back to the default silently.
inline CLI::Validator NonEmpty() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text.empty() ? std::string(
                                  "an empty value (omit the option "
                                  "for its default)")
                            : std::string();
      },
      "");
}

// A seed: digits only (a "-1" would wrap around to 2^64 − 1).
inline CLI::Validator Seed() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() ||
            text.find_first_not_of("0123456789") != std::string::npos)
          return "'" + text + "' is not a non-negative integer";
        return "";
      },
      "UINT");
}

}  // namespace t2m::apps

#endif  // T2M_APPS_CLI_CHECKS_H_
