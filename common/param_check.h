// Shared validation helper for parameter structs: throws
// std::invalid_argument naming the field, its value and the expected range.
// No parameter of the toolkit may be NaN or infinite, so a non-finite value
// fails whatever the range says (.inf passes a ">= 0" test otherwise).
#ifndef T2M_COMMON_PARAM_CHECK_H_
#define T2M_COMMON_PARAM_CHECK_H_

#include <cmath>
#include <stdexcept>
#include <string>

namespace t2m::common {

inline void Require(bool ok, const std::string& field, double value,
                    const std::string& expected) {
  if (!std::isfinite(value))
    throw std::invalid_argument(field + " = " + std::to_string(value) +
                                " is not a finite number: expected " +
                                expected);
  if (!ok)
    throw std::invalid_argument(field + " = " + std::to_string(value) +
                                " is out of range: expected " + expected);
}

}  // namespace t2m::common

#endif  // T2M_COMMON_PARAM_CHECK_H_
