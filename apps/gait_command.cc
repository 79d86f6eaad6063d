// `tac2motion gait`: optimize a finger gait for a lid (Ipopt, optionally
// tuned by NLopt), track it in the env, and write the trajectory, a demo
// dataset for warm-starting RL, and the lid angle over time.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controllers/controller_registry.h"
#include "apps/output_paths.h"
#include "common/atomic_file.h"
#include "optimization/gait/gait_check.h"
#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/trajectory_io.h"
#include "optimization/mpc/mpc_controller.h"
#include "optimization/receding/receding_params.h"
#include "optimization/sampling/sampling_controller.h"
#include "optimization/tracking/gait_controller.h"
#include "optimization/tuning/gait_tuner.h"
#include "sim/eval/demo_recorder.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"

namespace t2m::apps {
namespace {

struct GaitOptions {
  std::string lid = sim::LidShapeRegistry().front().name;
  std::string out = "demos/cylinder";
  std::string config;
  std::vector<std::string> overrides;
  std::string gait_file;  // YAML schedule; empty = the default gait
  optimization::GaitNlpParams nlp;
  int tune_evaluations = 0;  // 0 = no NLopt tuning
  std::string tune_algorithm = "bobyqa";
  std::string controller = "gait";  // gait (open loop) | mpc (replanning)
  std::string hessian = "exact";    // exact | lbfgs
  std::vector<std::string> planner_settings;  // sampling: --planner-set
  sim::DemoParams demo;
};

void RunGait(const GaitOptions& o) {
  CheckWritableFolder(o.out);
  CheckOutputs({{"--out's trajectory.csv", o.out + "/trajectory.csv"},
                {"--out's demos.csv", o.out + "/demos.csv"},
                {"--out's lid_angle.csv", o.out + "/lid_angle.csv"}},
               {{"--config", o.config}, {"--gait", o.gait_file}});
  const sim::EnvParams env =
      sim::LoadEnvConfigForLid(o.config, o.overrides, o.lid);
  const optimization::GaitSchedule gait =
      o.gait_file.empty() ? optimization::DefaultGait()
                          : optimization::LoadGaitSchedule(o.gait_file);
  optimization::ValidateGaitParams(o.nlp);
  if (!o.planner_settings.empty() && o.controller != "sampling" &&
      o.controller != "receding")
    throw std::invalid_argument(
        "--planner-set is for --controller sampling or receding, not " +
        o.controller);
  // Their one-line errors before the solve.
  if (o.controller == "sampling")
    optimization::ParseSamplingSettings(o.planner_settings);
  if (o.controller == "receding")
    optimization::ParseRecedingSettings(o.planner_settings);
  sim::ValidateDemoParams(o.demo);
  const sim::EnvAssembly assembly(env);
  const sim::Scene& scene = assembly.scene();

  optimization::GaitNlpParams nlp = o.nlp;
  nlp.exact_hessian = o.hessian == "exact";
  if (o.tune_evaluations > 0) {
    optimization::GaitTuningParams tuning;
    tuning.max_evaluations = o.tune_evaluations;
    tuning.algorithm = o.tune_algorithm;
    tuning.closed_loop = o.controller == "mpc";
    const auto tuned = optimization::TuneGait(assembly, gait, nlp, tuning);
    std::printf(
        "tuning (%s, %zu evaluations, stopped: %s): best %.3f rad/s "
        "at period %.3f s, squeeze %.1f mm\n",
        o.tune_algorithm.c_str(), tuned.trials.size(),
        tuned.stop_reason.c_str(), tuned.best_speed, tuned.best.period,
        1e3 * tuned.best.squeeze);
    nlp = tuned.best;
  }
  const std::shared_ptr<const sim::Scene>& scene_ptr = assembly.shared_scene();
  optimization::GaitSolver solver(scene, gait, nlp);
  const optimization::GaitSolveResult solved = solver.Solve();
  std::printf(
      "gait NLP (%s, K = %d): %s after %d iterations in %.2f s, "
      "rotation %.3f rad per %.2f s cycle\n",
      gait.name.c_str(), nlp.knots, solved.solver_message.c_str(),
      solved.iterations, solved.seconds, solved.trajectory.rotation,
      nlp.period);
  if (!solved.ok())
    throw std::runtime_error(
        "gait NLP did not converge (" +
        std::string(optimization::SolveStatusName(solved.status)) +
        "); try another --period or --knots");
  const optimization::GaitCheck check =
      optimization::CheckGait(scene, solved.trajectory);
  std::printf("independent check: %s\n", check.Describe().c_str());

  const sim::JointValues& pregrasp = assembly.pregrasp();
  std::unique_ptr<sim::Controller> controller;
  if (o.controller == "mpc") {
    optimization::MpcParams mpc;
    mpc.time_scale = 1;  // as the open-loop demos: the optimized speed
    controller = std::make_unique<optimization::MpcController>(
        scene_ptr, solved.trajectory, solver.last_solution(), pregrasp, mpc);
  } else if (o.controller == "sampling") {
    const optimization::SamplingParams sampling =
        optimization::ParseSamplingSettings(o.planner_settings);
    optimization::GaitControllerParams playing;  // the optimized speed, ×
    playing.time_scale = 1 / sampling.nominal_speed;
    const sim::EnvParams planning =
        optimization::PlanningEnvParams(env, 0, sampling.physics_substeps);
    controller = std::make_unique<optimization::SamplingController>(
        optimization::PlanningScene(scene_ptr, planning), planning,
        assembly.encoder(), pregrasp,
        optimization::GaitController(solved.trajectory, pregrasp, playing),
        sampling, false);
  } else {
    controller = std::make_unique<optimization::GaitController>(
        solved.trajectory, pregrasp, optimization::AtOptimizedSpeed());
  }
  const sim::DemoSummary demos =
      sim::RecordDemos(assembly, *controller, o.demo);
  // The folder is written as a set, after all the work: a failure above
  // leaves an earlier run's three files as they were.
  std::filesystem::create_directories(o.out);
  const std::string trajectory_path = o.out + "/trajectory.csv";
  optimization::WriteTrajectoryCsv(trajectory_path, solved.trajectory);
  common::WriteFileAtomically(o.out + "/demos.csv", demos.demos_csv);
  common::WriteFileAtomically(o.out + "/lid_angle.csv", demos.lid_csv);
  const double seconds = o.demo.steps * env.PolicyDt();
  if (const std::string said = controller->Summary(); !said.empty())
    std::printf("%s\n", said.c_str());
  if (demos.kept < demos.recorded)
    std::printf(
        "kept the %d of %d episodes that turned the lid furthest (all "
        "recorded: mean lid rotation %.2f rad)\n",
        demos.kept, demos.recorded, demos.recorded_mean_rotation);
  std::printf(
      "tracked in the env (%s): %d episodes, mean lid rotation %.2f rad in "
      "%.1f s (%.3f rad/s), mean return %.1f\n",
      o.controller.c_str(), demos.kept, demos.mean_rotation, seconds,
      demos.mean_rotation / seconds, demos.mean_return);
  std::printf(
      "wrote %s\nwrote %s/demos.csv (%d rows)\nwrote %s/lid_angle.csv\n",
      trajectory_path.c_str(), o.out.c_str(), demos.rows, o.out.c_str());
}

}  // namespace

void RegisterGaitCommands(CLI::App& app) {
  auto o = std::make_shared<GaitOptions>();
  CLI::App* cmd = app.add_subcommand(
      "gait", "optimize a finger gait (Ipopt, NLopt) and record demos");
  cmd->add_option("--lid", o->lid, sim::LidShapeChoices())
      ->check(CLI::IsMember(sim::LidShapeNames()));
  cmd->add_option("--out", o->out, "output folder");
  cmd->add_option("--config", o->config, "env config");
  cmd->add_option("--set", o->overrides, "env override key=value");
  cmd->add_option("--gait", o->gait_file,
                  "gait schedule YAML (default built in)");
  cmd->add_option("--knots", o->nlp.knots, "knots per cycle")
      ->check(CLI::Range(4, 400));
  cmd->add_option("--period", o->nlp.period, "cycle period (s)");
  cmd->add_option("--squeeze", o->nlp.squeeze,
                  "holding squeeze depth (m, < 0)");
  cmd->add_option("--max-joint-velocity", o->nlp.max_joint_velocity, "rad/s");
  cmd->add_option("--hessian", o->hessian,
                  "exact (Newton steps, default) | lbfgs (Ipopt's "
                  "limited-memory approximation)")
      ->check(CLI::IsMember({"exact", "lbfgs"}));
  cmd->add_option("--ipopt-print-level", o->nlp.print_level, "0-12")
      ->check(CLI::Range(0, 12));
  cmd->add_option("--tune", o->tune_evaluations,
                  "NLopt evaluations over period/squeeze/offsets (0 = off)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--tune-algorithm", o->tune_algorithm, "bobyqa | cobyla")
      ->check(CLI::IsMember({"bobyqa", "cobyla"}));
  std::vector<std::string> sources;
  for (const ControllerEntry& e : ControllerRegistry())
    if (e.uses & kUseDemos) sources.push_back(e.name);
  cmd->add_option("--controller", o->controller,
                  ControllerChoices(kUseDemos) +
                      ": the demo source (gait: the optimized cycle, open "
                      "loop; mpc: replanned every cycle from the lid's "
                      "angle; receding: a non-periodic horizon re-solved "
                      "every few knots; sampling: rollouts on MuJoCo around "
                      "it); "
                      "tracks, tunes, records")
      ->check(CLI::IsMember(sources));
  cmd->add_option("--planner-set", o->planner_settings,
                  "key=value for --controller sampling or receding "
                  "(docs/config.md)");
  cmd->add_option("--keep-best", o->demo.keep_best,
                  "keep only the K recorded episodes that turned the lid "
                  "furthest (0: keep all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--episodes", o->demo.episodes, "demo episodes")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--steps", o->demo.steps, "policy steps per demo episode")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->demo.seed, "first demo episode seed")
      ->check(Seed());
  cmd->callback([o] { RunGait(*o); });
}

}  // namespace t2m::apps
