#include "common/config_bindings.h"

namespace t2m::common {

YAML::Node LoadYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace t2m::common
