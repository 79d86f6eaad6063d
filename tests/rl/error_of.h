// The message of the exception `f` throws ("" when it throws none): the
// tests assert on one-line errors by their text.
#ifndef T2M_TESTS_RL_ERROR_OF_H_
#define T2M_TESTS_RL_ERROR_OF_H_

#include <exception>
#include <functional>
#include <string>

namespace t2m::rl {

inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace t2m::rl

#endif  // T2M_TESTS_RL_ERROR_OF_H_
