// The evaluation's length on the command line: `--seconds` (default 10 s,
// at each env's own policy rate) or `--steps` (policy steps), not both.
// Seconds are the default so that changing a task's rate keeps the length.
#ifndef T2M_APPS_EVAL_LENGTH_H_
#define T2M_APPS_EVAL_LENGTH_H_

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "apps/cli_checks.h"
#include "sim/eval/evaluator.h"

namespace t2m::apps {

inline void AddEvalLengthOptions(CLI::App& cmd, sim::EvalParams& eval) {
  CLI::Option* seconds =
      cmd.add_option("--seconds", eval.seconds,
                     "seconds per agent at the env's policy rate (default 10)")
          ->check(FiniteIn(1e-3, 1e5));
  cmd.add_option("--steps", eval.steps,
                 "policy steps per agent (instead of --seconds)")
      ->check(CLI::Range(1, 1000000))
      ->excludes(seconds);
}

// "10 s" or "600 policy steps", for the tables' headers.
inline std::string EvalLengthText(const sim::EvalParams& eval) {
  char text[64];
  if (eval.steps > 0)
    std::snprintf(text, sizeof(text), "%d policy steps", eval.steps);
  else
    std::snprintf(text, sizeof(text), "%g s", eval.seconds);
  return text;
}

}  // namespace t2m::apps

#endif  // T2M_APPS_EVAL_LENGTH_H_
