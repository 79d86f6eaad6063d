#include "optimization/sampling/sampling_params.h"

#include <stdexcept>

#include "optimization/mpc/planner_settings.h"

namespace t2m::optimization {
namespace {

using common::Range;
using Fields = common::ConfigFields<SamplingParams>;

Fields MakeFields() {
  Fields f;
  f.Custom(
      "nominal", "name",
      [](SamplingParams& p, const YAML::Node& n) {
        const std::string name = n.as<std::string>();
        if (name == "gait")
          p.nominal = SamplingNominal::kGait;
        else if (name == "previous")
          p.nominal = SamplingNominal::kPrevious;
        else
          throw std::invalid_argument("nominal '" + name +
                                      "': expected gait or previous");
      },
      [](const SamplingParams& p) {
        return std::string(p.nominal == SamplingNominal::kGait ? "gait"
                                                               : "previous");
      },
      "gait | previous",
      "what is perturbed: the Ipopt gait's actions, or the last plan alone");
  f.Number(
      "nominal_speed",
      [](SamplingParams& p) -> double& { return p.nominal_speed; },
      Range::Closed(0.25, 4), "",
      "the gait played this many times faster than the rate allows");
  f.Number(
      "rollouts", [](SamplingParams& p) -> int& { return p.rollouts; },
      Range::Closed(2, 4096), "", "candidates per iteration (plan included)");
  f.Number(
      "horizon", [](SamplingParams& p) -> int& { return p.horizon; },
      Range::Closed(1, 200), "policy steps", "rollout length");
  f.Number(
      "knots", [](SamplingParams& p) -> int& { return p.knots; },
      Range::Closed(0, 200), "",
      "spline knots over the horizon, linear between (0: one per step)");
  f.Number(
      "iterations", [](SamplingParams& p) -> int& { return p.iterations; },
      Range::Closed(1, 100), "", "1: predictive sampling; > 1: CEM refits");
  f.Number(
      "elites", [](SamplingParams& p) -> int& { return p.elites; },
      Range::Closed(1, 4096), "", "CEM: candidates the refit uses");
  f.Number(
      "noise_std", [](SamplingParams& p) -> double& { return p.noise_std; },
      Range::Closed(0, 2), "action units", "sampling std per step and joint");
  f.Number(
      "min_std", [](SamplingParams& p) -> double& { return p.min_std; },
      Range::Closed(0, 2), "action units", "CEM: floor of the refit std");
  f.Number(
      "threads", [](SamplingParams& p) -> int& { return p.threads; },
      Range::Closed(1, 256), "", "rollout threads (1: the caller's)");
  f.Number(
      "physics_substeps",
      [](SamplingParams& p) -> int& { return p.physics_substeps; },
      Range::Closed(0, 20), "",
      "planning model's physics steps per joint-loop tick (0: the env's)");
  f.Number(
      "budget_ms", [](SamplingParams& p) -> double& { return p.budget_ms; },
      Range::Closed(0, 1e5), "ms",
      "real time: a plan's budget (0: 0.8 of the control period)");
  f.Number(
      "rotation_weight",
      [](SamplingParams& p) -> double& { return p.rotation_weight; },
      Range::Closed(0, 1e6), "per rad", "cost of lid rotation (negative)");
  f.Number(
      "velocity_weight",
      [](SamplingParams& p) -> double& { return p.velocity_weight; },
      Range::Closed(0, 1e6), "per rad/s",
      "terminal cost of the lid's speed at the horizon's end (negative)");
  f.Number(
      "reward_weight",
      [](SamplingParams& p) -> double& { return p.reward_weight; },
      Range::Closed(0, 1e6), "",
      "cost per unit of the env's reward (negative)");
  f.Number(
      "termination_cost",
      [](SamplingParams& p) -> double& { return p.termination_cost; },
      Range::Closed(0, 1e9), "", "added when a rollout loses the lid");
  f.Number(
      "joint_gain", [](SamplingParams& p) -> double& { return p.joint_gain; },
      Range::OpenClosed(0, 1), "",
      "blend of measured into predicted joint positions (1: measured)");
  f.Number(
      "seed", [](SamplingParams& p) -> uint64_t& { return p.seed; },
      Range::AtLeast(0), "", "sampling seed (eval is deterministic given it)");
  return f;
}

}  // namespace

const common::ConfigFields<SamplingParams>& SamplingFields() {
  static const Fields fields = MakeFields();
  return fields;
}

SamplingParams ParseSamplingSettings(const std::vector<std::string>& settings) {
  SamplingParams p;
  ApplyPlannerSettings(SamplingFields(), settings, p);
  if (p.knots == 1)
    throw std::invalid_argument(
        "--planner-set: knots (1) must be 0 (one per step) or >= 2");
  if (p.elites > p.rollouts)
    throw std::invalid_argument(
        "--planner-set: elites (" + std::to_string(p.elites) +
        ") must not exceed rollouts (" + std::to_string(p.rollouts) + ")");
  return p;
}

}  // namespace t2m::optimization
