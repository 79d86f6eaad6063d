#include "apps/controller_choice.h"

#include <spdlog/spdlog.h>

#include <cstdio>

#include "optimization/gait_controller.h"
#include "optimization/gait_nlp.h"
#include "optimization/trajectory_io.h"
#include "rl/policy_controller.h"
#include "rl/tactile_autoencoder.h"
#include "sim/lid_env.h"
#include "sim/scripted_twist.h"

namespace t2m::apps {
namespace {

class ZeroController : public sim::Controller {
 public:
  void Act(const sim::ObservationLayout&, const double*,
           double* action) override {
    for (int i = 0; i < sim::kNumHandJoints; ++i) action[i] = 0;
  }
};

}  // namespace

void AddControllerOptions(CLI::App& command, ControllerChoice& choice) {
  command.add_option("--policy", choice.policy,
                     "trained policy (runs/<name>/policy.pt)");
  command.add_option("--controller", choice.controller,
                     "scripted | gait | zero (instead of --policy)");
  command.add_option("--trajectory", choice.trajectory,
                     "gait trajectory.csv for --controller gait (default: "
                     "solve the gait NLP)");
}

std::string ControllerLabel(const ControllerChoice& choice) {
  return choice.policy.empty() ? choice.controller : choice.policy;
}

sim::ControllerFactory MakeControllerFactory(const ControllerChoice& choice,
                                             const sim::EnvParams& env,
                                             double control_rate) {
  if (choice.policy.empty() == choice.controller.empty())
    throw std::invalid_argument("give exactly one of --policy or --controller");
  if (!choice.policy.empty()) {
    const int k = env.scene.taxels_per_finger;
    const auto encoder = rl::MakeTactileEncoder(env.tactile.encoder, k);
    const int obs_dim = sim::ObservationLayout::Make(encoder->dim(), k,
                                                     env.scene.lid.num_guides)
                            .obs_dim;
    rl::PolicyController check(choice.policy, obs_dim);  // fail early
    return [path = choice.policy, obs_dim] {
      return std::make_unique<rl::PolicyController>(path, obs_dim);
    };
  }
  const std::string& c = choice.controller;
  if (c == "zero") return [] { return std::make_unique<ZeroController>(); };
  if (c != "scripted" && c != "gait")
    throw std::invalid_argument("--controller '" + c +
                                "': expected scripted, gait or zero");
  auto scene = std::make_shared<const sim::Scene>(env.scene);
  const auto pregrasp = sim::LidEnv::PregraspPose(*scene, env);
  if (c == "scripted") {
    return [scene, pregrasp, env] {
      sim::ScriptedTwistParams sp;
      sp.action_scale = env.control.action_scale;
      return std::make_unique<sim::ScriptedTwistController>(*scene, pregrasp,
                                                            sp);
    };
  }
  optimization::GaitTrajectory gait;
  if (!choice.trajectory.empty()) {
    gait = optimization::ReadTrajectoryCsv(choice.trajectory);
    if (gait.lid_shape != sim::LidShapeName(env.scene.lid.shape))
      spdlog::warn("trajectory {} was optimized for a {} lid, running on a {}",
                   choice.trajectory, gait.lid_shape,
                   sim::LidShapeName(env.scene.lid.shape));
  } else {
    const auto solved = optimization::SolveGait(
        *scene, optimization::DefaultGait(), optimization::GaitNlpParams{});
    std::printf("  %s: gait NLP %s, %d iterations, %.2f s\n",
                sim::LidShapeName(env.scene.lid.shape).c_str(),
                solved.solver_message.c_str(), solved.iterations,
                solved.seconds);
    if (!solved.ok())
      throw std::runtime_error("gait NLP failed (" + solved.solver_message +
                               ")");
    gait = solved.trajectory;
  }
  optimization::GaitControllerParams tracker =
      optimization::TrackerParamsFor(env);
  tracker.policy_dt = 1.0 / control_rate;
  tracker.time_scale = optimization::TimeScaleFor(gait, tracker);
  if (tracker.time_scale > 1)
    spdlog::info("gait played {:.2f}x slower to fit {:.0f} Hz control",
                 tracker.time_scale, control_rate);
  return [gait, pregrasp, tracker] {
    return std::make_unique<optimization::GaitController>(gait, pregrasp,
                                                          tracker);
  };
}

}  // namespace t2m::apps
