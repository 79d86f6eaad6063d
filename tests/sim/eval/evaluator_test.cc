// The evaluator: a controller that throws on a worker fails the evaluation
// with its error; an evaluation without an encoder is refused.
#include "sim/eval/evaluator.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

namespace t2m::sim {
namespace {

TEST(Evaluator, AControllerThatThrowsFailsTheEvaluationCleanly) {
  EnvParams p;
  EvalParams e;
  e.agents = 4;
  e.steps = 2;
  e.threads = 2;
  EXPECT_THROW(Evaluate(
                   p,
                   []() -> std::unique_ptr<Controller> {
                     throw std::runtime_error("cannot load the policy");
                   },
                   e, MakeBuiltinTactileEncoder("pooled", 8)),
               std::runtime_error);
}

TEST(Evaluator, NeedsAnEncoder) {
  EvalParams e;
  e.agents = 1;
  e.steps = 1;
  EXPECT_THROW(Evaluate(
                   EnvParams{}, [] { return std::unique_ptr<Controller>(); }, e,
                   nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace t2m::sim
