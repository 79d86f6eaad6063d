// Every registered controller has its pieces and runs (as crocoddyl's
// factory tests): a name, help, a factory that builds for every registered
// lid, and controllers whose actions are finite and within [-1, 1] for a
// short evaluation. Unknown names are refused listing the registered ones.
#include "apps/controllers/controller_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>

#include "apps/controller_choice.h"
#include "sim/eval/evaluator.h"
#include "sim/task/env_config.h"

namespace t2m::apps {
namespace {

// Wraps a controller and checks every action it writes.
class CheckedController : public sim::Controller {
 public:
  explicit CheckedController(std::unique_ptr<sim::Controller> inner)
      : inner_(std::move(inner)) {}
  void Reset(const sim::ControlContext& c) override { inner_->Reset(c); }
  void Observe(const sim::ControlFeedback& f) override { inner_->Observe(f); }
  void Act(const sim::ObservationLayout& l, const double* obs,
           double* action) override {
    inner_->Act(l, obs, action);
    for (int i = 0; i < sim::kNumHandJoints; ++i) {
      EXPECT_TRUE(std::isfinite(action[i]));
      EXPECT_LE(std::abs(action[i]), 1.0 + 1e-9);
    }
  }

 private:
  std::unique_ptr<sim::Controller> inner_;
};

class ControllerRegistryTest
    : public ::testing::TestWithParam<ControllerEntry> {};

TEST_P(ControllerRegistryTest, BuildsAndRunsOnEveryLid) {
  const ControllerEntry& entry = GetParam();
  EXPECT_FALSE(entry.help.empty());
  ASSERT_NE(entry.make, nullptr);
  EXPECT_EQ(FindController(entry.name, kUseEval).make, entry.make);
  for (const std::string& shape : sim::LidShapeNames()) {
    const sim::EnvAssembly env(sim::ParseEnvConfig("", {"lid.shape=" + shape}));
    ControllerChoice choice;
    choice.controller = entry.name;
    const sim::ControllerFactory made =
        MakeControllerFactory(choice, env, 60, kUseEval, 3);
    sim::EvalParams eval;
    eval.agents = 2;
    eval.steps = 20;
    eval.threads = 1;
    const sim::EvalResult r = sim::Evaluate(
        env, [&] { return std::make_unique<CheckedController>(made()); }, eval);
    ASSERT_EQ(r.agents.size(), 2u);
    EXPECT_EQ(r.agents[0].steps, 20) << entry.name << " on " << shape;
    EXPECT_TRUE(std::isfinite(r.rs.mean));
  }
}

}  // namespace

// gtest prints a parameter by its name, not its bytes (found by ADL, so in
// the type's namespace).
void PrintTo(const ControllerEntry& entry, std::ostream* out) {
  *out << entry.name;
}

namespace {

INSTANTIATE_TEST_SUITE_P(
    Registry, ControllerRegistryTest, ::testing::ValuesIn(ControllerRegistry()),
    [](const ::testing::TestParamInfo<ControllerEntry>& info) {
      return info.param.name;
    });

TEST(ControllerRegistry, NamesAreUniqueAndUnknownOnesAreListed) {
  std::set<std::string> names;
  for (const ControllerEntry& e : ControllerRegistry())
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
  try {
    FindController("pid", kUseEval);
    FAIL() << "pid found";
  } catch (const std::invalid_argument& e) {
    // "--controller 'pid': expected scripted, gait, mpc, zero or random"
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("--controller 'pid': expected scripted, gait, ", 0),
              0u)
        << what;
    for (const ControllerEntry& entry : ControllerRegistry())
      EXPECT_NE(what.find(entry.name), std::string::npos) << what;
  }
  EXPECT_EQ(ControllerChoices(kUseDemos).rfind("gait | mpc", 0), 0u);
}

TEST(ControllerRegistry, ExactlyOneOfPolicyOrController) {
  const sim::EnvAssembly env{sim::EnvParams{}};
  ControllerChoice none;
  EXPECT_THROW(MakeControllerFactory(none, env, 60, kUseEval),
               std::invalid_argument);
  ControllerChoice both;
  both.controller = "zero";
  both.policy = "models/tac2motion_hybrid_cylinder.pt";
  EXPECT_THROW(MakeControllerFactory(both, env, 60, kUseEval),
               std::invalid_argument);
}

}  // namespace
}  // namespace t2m::apps
