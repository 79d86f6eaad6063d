// Shared validation helper for parameter structs: throws
// std::invalid_argument naming the field, its value and the expected range.
// No parameter of the toolkit may be NaN or infinite, so a non-finite value
// fails whatever the range says (.inf passes a ">= 0" test otherwise).
#ifndef T2M_COMMON_PARAM_CHECK_H_
#define T2M_COMMON_PARAM_CHECK_H_

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace t2m::common {

// A value as a user wrote it: 1e-08 and 1e+300, not 0.000000 and 300 digits.
inline std::string ValueText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

inline void Require(bool ok, const std::string& field, double value,
                    const std::string& expected) {
  if (!std::isfinite(value))
    throw std::invalid_argument(field + " = " + ValueText(value) +
                                " is not a finite number: expected " +
                                expected);
  if (!ok)
    throw std::invalid_argument(field + " = " + ValueText(value) +
                                " is out of range: expected " + expected);
}

}  // namespace t2m::common

#endif  // T2M_COMMON_PARAM_CHECK_H_
