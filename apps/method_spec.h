// `compare --method NAME=WHAT[@CONFIG]` as data: the syntax alone, without
// the file system, so it is checked (and fuzzed) before anything runs.
#ifndef T2M_APPS_METHOD_SPEC_H_
#define T2M_APPS_METHOD_SPEC_H_

#include <string>

namespace t2m::apps {

struct MethodSpec {
  std::string name;    // a table row and a CSV cell
  std::string target;  // a policy file or a controller name
  std::string config;  // the method's own env config ("" = compare's)
};

// Throws std::invalid_argument naming `spec` for a missing name or target,
// a name holding a separator (, " | newline) and an empty "@".
MethodSpec ParseMethodSpec(const std::string& spec);

}  // namespace t2m::apps

#endif  // T2M_APPS_METHOD_SPEC_H_
