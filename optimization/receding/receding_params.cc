#include "optimization/receding/receding_params.h"

#include "optimization/mpc/planner_settings.h"

namespace t2m::optimization {
namespace {

using common::Range;
using Fields = common::ConfigFields<RecedingSettings>;

Fields MakeFields() {
  Fields f;
  f.Number(
      "replan_knots",
      [](RecedingSettings& p) -> int& { return p.replan_knots; },
      Range::Closed(1, 100), "knots",
      "a new horizon every this many knots (must be < K)");
  f.Number(
      "hand_weight",
      [](RecedingSettings& p) -> double& { return p.hand_weight; },
      Range::Closed(0, 1e4), "per rad²",
      "pull of knot 0 toward the joint command in effect");
  f.Number(
      "terminal_weight",
      [](RecedingSettings& p) -> double& { return p.terminal_weight; },
      Range::Closed(0, 1e4), "per rad²",
      "pull of the horizon's last knot toward the cycle's pose there");
  f.Number(
      "held_correction",
      [](RecedingSettings& p) -> double& { return p.held_correction; },
      Range::Closed(0, 10), "rad",
      "most a kept hold moves from the plan's rim point toward the measured "
      "pad per re-solve");
  f.Flag(
      "hand_velocity_limits",
      [](RecedingSettings& p) -> bool& { return p.hand_velocity_limits; },
      "also bound each joint by the real hand's URDF velocity limit");
  f.Number(
      "max_joint_velocity",
      [](RecedingSettings& p) -> double& { return p.max_joint_velocity; },
      Range::Closed(0.1, 50), "rad/s", "the NLP's joint-rate bound");
  f.Number(
      "warm_iterations",
      [](RecedingSettings& p) -> int& { return p.warm_iterations; },
      Range::Closed(1, 1000), "", "Ipopt iterations of one warm re-solve");
  f.Number(
      "max_solve_ms",
      [](RecedingSettings& p) -> double& { return p.max_solve_ms; },
      Range::Closed(0, 1e5), "ms",
      "real time: wall time of one re-solve (0: 0.8 of the replan interval)");
  return f;
}

}  // namespace

const common::ConfigFields<RecedingSettings>& RecedingFields() {
  static const Fields fields = MakeFields();
  return fields;
}

RecedingSettings ParseRecedingSettings(
    const std::vector<std::string>& settings) {
  RecedingSettings p;
  ApplyPlannerSettings(RecedingFields(), settings, p);
  return p;
}

}  // namespace t2m::optimization
