#include "apps/method_spec.h"

#include <stdexcept>

namespace t2m::apps {

MethodSpec ParseMethodSpec(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw std::invalid_argument("--method '" + spec +
                                "': expected name=policy.pt, "
                                "name=<controller> or "
                                "name=policy.pt@config.yaml");
  MethodSpec m;
  m.name = spec.substr(0, eq);
  // The name is a CSV cell and a table cell: no separators in it.
  if (m.name.find_first_of(",\"\n\r|") != std::string::npos)
    throw std::invalid_argument("--method '" + spec +
                                "': a name cannot hold , \" | or a newline");
  m.target = spec.substr(eq + 1);
  // "name=policy.pt@config.yaml": the env the method was trained in (a
  // baseline policy runs without the Tac2Motion variants' virtual torque).
  if (const auto at = m.target.rfind('@'); at != std::string::npos) {
    m.config = m.target.substr(at + 1);
    m.target = m.target.substr(0, at);
    if (m.config.empty())
      throw std::invalid_argument("--method '" + spec +
                                  "': nothing after '@' (name a config, or "
                                  "drop the '@')");
    if (m.target.empty())
      throw std::invalid_argument("--method '" + spec +
                                  "': no policy before '@'");
  }
  return m;
}

}  // namespace t2m::apps
