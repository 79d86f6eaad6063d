// `tac2motion eval`: the paper's RS/RT/SR table for a trained policy or a
// scripted controller, per lid shape and on average, plus CSV.
#include <cstdio>
#include <memory>
#include <sstream>

#include "apps/commands.h"
#include "optimization/gait_controller.h"
#include "optimization/gait_nlp.h"
#include "optimization/trajectory_io.h"
#include "rl/policy_controller.h"
#include "rl/tactile_autoencoder.h"
#include "sim/atomic_file.h"
#include "sim/env_config.h"
#include "sim/evaluator.h"
#include "sim/lid_env.h"
#include "sim/scripted_twist.h"

namespace t2m::apps {
namespace {

struct EvalOptions {
  std::string policy;
  std::string controller;  // scripted | gait | zero (when no --policy)
  std::string trajectory;  // for gait: a trajectory.csv instead of solving
  std::string config;
  std::vector<std::string> overrides;
  std::string lids = "cylinder,square,hexagon";
  std::string csv;
  sim::EvalParams eval;
};

class ZeroController : public sim::Controller {
 public:
  void Act(const sim::ObservationLayout&, const double*,
           double* action) override {
    for (int i = 0; i < sim::kNumHandJoints; ++i) action[i] = 0;
  }
};

void RunEval(const EvalOptions& o) {
  if (o.policy.empty() == o.controller.empty())
    throw std::invalid_argument("give exactly one of --policy or --controller");
  if (!o.controller.empty() && o.controller != "scripted" &&
      o.controller != "gait" && o.controller != "zero")
    throw std::invalid_argument("--controller '" + o.controller +
                                "': expected scripted, gait or zero");
  std::vector<sim::EvalResult> results;
  std::stringstream lids(o.lids);
  std::string shape;
  while (std::getline(lids, shape, ',')) {
    std::vector<std::string> overrides = o.overrides;
    overrides.push_back("lid.shape=" + shape);
    const sim::EnvParams params = o.config.empty()
                                      ? sim::ParseEnvConfig("", overrides)
                                      : sim::LoadEnvConfig(o.config, overrides);
    sim::ControllerFactory factory;
    std::shared_ptr<const sim::Scene> scene;
    std::array<double, sim::kNumHandJoints> pregrasp{};
    const int k = params.scene.taxels_per_finger;
    const auto encoder = rl::MakeTactileEncoder(params.tactile.encoder, k);
    if (!o.policy.empty()) {
      // Check the policy against this env's observation size once, up front.
      const int obs_dim = sim::ObservationLayout::Make(
                              encoder->dim(), k, params.scene.lid.num_guides)
                              .obs_dim;
      rl::PolicyController check(o.policy, obs_dim);
      factory = [path = o.policy, obs_dim] {
        return std::make_unique<rl::PolicyController>(path, obs_dim);
      };
    } else if (o.controller == "scripted") {
      scene = std::make_shared<const sim::Scene>(params.scene);
      pregrasp = sim::LidEnv::PregraspPose(*scene, params);
      factory = [scene, pregrasp, params] {
        sim::ScriptedTwistParams sp;
        sp.action_scale = params.control.action_scale;
        return std::make_unique<sim::ScriptedTwistController>(*scene, pregrasp,
                                                              sp);
      };
    } else if (o.controller == "gait") {
      // The model-based controller: an NLP gait per shape (or a saved one).
      scene = std::make_shared<const sim::Scene>(params.scene);
      pregrasp = sim::LidEnv::PregraspPose(*scene, params);
      optimization::GaitTrajectory gait;
      if (!o.trajectory.empty()) {
        gait = optimization::ReadTrajectoryCsv(o.trajectory);
      } else {
        const auto solved = optimization::SolveGait(
            *scene, optimization::DefaultGait(), optimization::GaitNlpParams{});
        std::printf("  %s: gait NLP %s, %d iterations, %.2f s\n", shape.c_str(),
                    solved.solver_message.c_str(), solved.iterations,
                    solved.seconds);
        if (!solved.ok())
          throw std::runtime_error("gait NLP failed for " + shape);
        gait = solved.trajectory;
      }
      factory = [gait, pregrasp, params] {
        return std::make_unique<optimization::GaitController>(
            gait, pregrasp, optimization::TrackerParamsFor(params));
      };
    } else {
      factory = [] { return std::make_unique<ZeroController>(); };
    }
    results.push_back(sim::Evaluate(params, factory, o.eval, encoder));
    const sim::EvalResult& r = results.back();
    std::printf(
        "  %s: fingers in contact %.2f ± %.2f, deepest hand-lid penetration "
        "%.1f ± %.1f mm\n",
        shape.c_str(), r.fingers_in_contact.mean, r.fingers_in_contact.std,
        1e3 * r.deepest_penetration.mean, 1e3 * r.deepest_penetration.std);
    std::printf("evaluated %s: %d agents x %d steps\n", shape.c_str(),
                o.eval.agents, o.eval.steps);
  }
  const std::string method = o.policy.empty() ? o.controller : o.policy;
  std::printf("\n%s", sim::FormatPaperTable({method}, {results}).c_str());
  if (!o.csv.empty()) {
    sim::WriteFileAtomically(o.csv, sim::FormatEvalCsv({method}, {results}));
    std::printf("wrote %s\n", o.csv.c_str());
  }
}

}  // namespace

void RegisterEvalCommands(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand(
      "eval", "RS / RT / SR of a controller (paper's table)");
  eval->add_option("--policy", o->policy,
                   "trained policy (runs/<name>/policy.pt)");
  eval->add_option("--controller", o->controller,
                   "scripted | gait | zero (instead of --policy)");
  eval->add_option("--trajectory", o->trajectory,
                   "gait trajectory.csv for --controller gait");
  eval->add_option("--config", o->config, "env config (randomization etc.)");
  eval->add_option("--set", o->overrides, "env override key=value");
  eval->add_option("--lid", o->lids, "comma-separated shapes");
  eval->add_option("--agents", o->eval.agents, "agents per shape")
      ->check(CLI::Range(1, 100000));
  eval->add_option("--steps", o->eval.steps, "policy steps per agent")
      ->check(CLI::Range(1, 1000000));
  eval->add_option("--seed", o->eval.seed, "evaluation seed");
  eval->add_option("--threads", o->eval.threads, "worker threads")
      ->check(CLI::Range(1, 256));
  eval->add_option("--csv", o->csv, "write the results as CSV");
  eval->callback([o] { RunEval(*o); });
}

}  // namespace t2m::apps
