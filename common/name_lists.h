// Lists of names as every registry prints them: "a, b or c" in errors,
// "a | b | c" in help texts, "a,b,c" as a default comma-separated value.
#ifndef T2M_COMMON_NAME_LISTS_H_
#define T2M_COMMON_NAME_LISTS_H_

#include <string>
#include <vector>

namespace t2m::common {

// "cylinder, square or hexagon" ("" for none, the name for one).
inline std::string OrList(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

// The names with `separator` between them: " | " or ",".
inline std::string Joined(const std::vector<std::string>& names,
                          const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += separator;
    out += names[i];
  }
  return out;
}

}  // namespace t2m::common

#endif  // T2M_COMMON_NAME_LISTS_H_
