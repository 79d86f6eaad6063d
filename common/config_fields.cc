#include "common/config_fields.h"

#include <cmath>
#include <cstdlib>

namespace t2m::common {

std::string FormatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  if (v == std::floor(v) && std::abs(v) < 1e15) {  // 10, not 1e+01
    std::snprintf(buffer, sizeof buffer, "%.0f", v);
    return buffer;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

std::string Range::Text() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max)
    return std::string(min_open ? "(" : "[") + FormatNumber(min) + ", " +
           FormatNumber(max) + (max_open ? ")" : "]");
  if (has_min) return (min_open ? "> " : ">= ") + FormatNumber(min);
  if (has_max) return (max_open ? "< " : "<= ") + FormatNumber(max);
  return "any";
}

}  // namespace t2m::common
