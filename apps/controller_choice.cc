#include "apps/controller_choice.h"

#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <random>

#include "optimization/gait_controller.h"
#include "optimization/gait_nlp.h"
#include "optimization/mpc_controller.h"
#include "optimization/trajectory_io.h"
#include "rl/policy_controller.h"
#include "rl/policy_file.h"
#include "rl/tactile_encoder_factory.h"
#include "sim/control/scripted_twist.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"
#include "sim/task/policy_interface.h"

namespace t2m::apps {
namespace {

class ZeroController : public sim::Controller {
 public:
  void Act(const sim::ObservationLayout&, const double*,
           double* action) override {
    for (int i = 0; i < sim::kNumHandJoints; ++i) action[i] = 0;
  }
};

// Uniform actions in [-1, 1]: the floor any controller should beat.
class RandomController : public sim::Controller {
 public:
  explicit RandomController(uint64_t seed) : rng_(seed) {}
  void Act(const sim::ObservationLayout&, const double*,
           double* action) override {
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (int i = 0; i < sim::kNumHandJoints; ++i) action[i] = uniform(rng_);
  }

 private:
  std::mt19937_64 rng_;
};

// The MPC: one cold solve here (the open-loop gait and its primal-dual
// solution), shared by every controller as its first warm start. A
// --trajectory gives the NLP parameters and schedule (e.g. a tuned gait).
sim::ControllerFactory MakeMpcFactory(
    const ControllerChoice& choice,
    const std::shared_ptr<const sim::Scene>& scene,
    const sim::JointValues& pregrasp) {
  optimization::GaitNlpParams nlp;  // as the open-loop gait's (K = 24)
  optimization::GaitSchedule schedule = optimization::DefaultGait();
  if (!choice.trajectory.empty()) {
    const auto given = optimization::ReadTrajectoryCsv(choice.trajectory);
    nlp = given.params;
    schedule = given.gait;
  }
  optimization::GaitSolver solver(*scene, schedule, nlp);
  const auto solved = solver.Solve();
  std::printf("  %s: MPC's first gait NLP %s, %d iterations, %.2f s\n",
              sim::LidShapeName(scene->params().lid.shape).c_str(),
              solved.solver_message.c_str(), solved.iterations, solved.seconds);
  if (!solved.ok())
    throw std::runtime_error("gait NLP failed (" + solved.solver_message + ")");
  optimization::MpcParams params;
  params.wait_for_plans = !choice.real_time;
  return [scene, gait = solved.trajectory, warm = solver.last_solution(),
          pregrasp, params] {
    return std::make_unique<optimization::MpcController>(scene, gait, warm,
                                                         pregrasp, params);
  };
}

}  // namespace

void AddControllerOptions(CLI::App& command, ControllerChoice& choice) {
  command.add_option("--policy", choice.policy,
                     "trained policy (runs/<name>/policy.pt)");
  command.add_option("--controller", choice.controller,
                     "scripted | gait | mpc | zero | random (instead of "
                     "--policy)");
  command.add_option("--trajectory", choice.trajectory,
                     "gait trajectory.csv for --controller gait (default: "
                     "solve the gait NLP)");
}

sim::EnvParams EnvParamsFor(const ControllerChoice& choice,
                            const std::string& config,
                            std::vector<std::string> overrides,
                            const std::string& lid_shape) {
  if (!lid_shape.empty()) overrides.push_back("lid.shape=" + lid_shape);
  auto from_file = [&] {
    return config.empty() ? sim::ParseEnvConfig("", overrides)
                          : sim::LoadEnvConfig(config, overrides);
  };
  if (choice.policy.empty()) return from_file();
  const rl::PolicyMetadata metadata =
      rl::ReadPolicyFile(choice.policy).metadata;
  if (metadata.empty()) {
    if (!config.empty()) return from_file();
    throw std::invalid_argument(
        "policy '" + choice.policy +
        "' carries no training config (written before policies described "
        "themselves): give --config <its config.yaml>, or embed it once with "
        "`tac2motion policy convert " +
        choice.policy + " --config <its config.yaml>`");
  }
  const std::string source = choice.policy + " (its training config)";
  const sim::EnvParams trained =
      sim::ParseEnvConfig(metadata.env_config, {}, source);
  sim::EnvParams env = config.empty() ? sim::ParseEnvConfig(metadata.env_config,
                                                            overrides, source)
                                      : from_file();
  const std::string difference = sim::FirstInterfaceDifference(trained, env);
  if (!difference.empty())
    throw std::invalid_argument(
        (config.empty() ? std::string("--set") : "--config " + config) +
        " contradicts what policy '" + choice.policy +
        "' was trained with: " + difference);
  // The encoder the policy was trained with, wherever this runs from.
  if (!metadata.encoder_bytes.empty())
    env.tactile.encoder = rl::EmbeddedEncoderName(choice.policy);
  return env;
}

std::string ControllerLabel(const ControllerChoice& choice) {
  return choice.policy.empty() ? choice.controller : choice.policy;
}

sim::ControllerFactory MakeControllerFactory(const ControllerChoice& choice,
                                             const sim::EnvParams& env,
                                             double control_rate,
                                             uint64_t seed) {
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
  if (c == "random") {
    auto made = std::make_shared<std::atomic<uint64_t>>(0);
    return [made, seed] {
      return std::make_unique<RandomController>(seed * 7919 + (*made)++);
    };
  }
  if (c != "scripted" && c != "gait" && c != "mpc")
    throw std::invalid_argument(
        "--controller '" + c +
        "': expected scripted, gait, mpc, zero or random");
  auto scene = std::make_shared<const sim::Scene>(env.scene);
  const auto pregrasp = sim::LidEnv::PregraspPose(*scene, env);
  if (c == "scripted") {
    return [scene, pregrasp] {
      return std::make_unique<sim::ScriptedTwistController>(*scene, pregrasp);
    };
  }
  if (c == "mpc") return MakeMpcFactory(choice, scene, pregrasp);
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
  const double time_scale = optimization::TimeScaleFor(
      gait, sim::ControlContextFor(env, control_rate));
  if (time_scale > 1)
    spdlog::info("gait played {:.2f}x slower to fit {:.0f} Hz control",
                 time_scale, control_rate);
  return [gait, pregrasp] {
    return std::make_unique<optimization::GaitController>(gait, pregrasp);
  };
}

}  // namespace t2m::apps
