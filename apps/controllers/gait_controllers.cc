// Factories of the Ipopt gait's controllers: the open-loop gait, the cycle
// MPC, the receding-horizon MPC and the sampling MPC around the gait.
// Each solves the gait NLP once (or reads a --trajectory) per command and
// lid; the controllers it makes share the solution.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "apps/controllers/controller_registry.h"
#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_trajectory.h"
#include "optimization/gait/trajectory_io.h"
#include "optimization/mpc/mpc_controller.h"
#include "optimization/receding/receding_mpc_controller.h"
#include "optimization/receding/receding_params.h"
#include "optimization/sampling/sampling_controller.h"
#include "optimization/tracking/gait_controller.h"

namespace t2m::apps {

namespace {

// The gait a controller plays or perturbs: the --trajectory, or the gait NLP
// solved for this lid.
optimization::GaitTrajectory GaitFor(const ControllerRequest& request,
                                     const char* who) {
  const sim::EnvAssembly& env = *request.env;
  const std::string shape = sim::LidShapeName(env.params().scene.lid.shape);
  if (!request.trajectory.empty()) {
    optimization::GaitTrajectory gait =
        optimization::ReadTrajectoryCsv(request.trajectory);
    if (gait.lid_shape != shape)
      spdlog::warn("trajectory {} was optimized for a {} lid, running on a {}",
                   request.trajectory, gait.lid_shape, shape);
    return gait;
  }
  const auto solved = optimization::SolveGait(
      env.scene(), optimization::DefaultGait(), optimization::GaitNlpParams{});
  std::printf("  %s: %s NLP %s, %d iterations, %.2f s\n", shape.c_str(), who,
              solved.solver_message.c_str(), solved.iterations, solved.seconds);
  if (!solved.ok())
    throw std::runtime_error("gait NLP failed (" + solved.solver_message + ")");
  return solved.trajectory;
}

}  // namespace

sim::ControllerFactory MakeGaitControllers(const ControllerRequest& request) {
  const sim::EnvAssembly& env = *request.env;
  const optimization::GaitTrajectory gait = GaitFor(request, "gait");
  const double time_scale = optimization::TimeScaleFor(
      gait, sim::ControlContextFor(env.params(), request.control_rate));
  if (time_scale > 1)
    spdlog::info("gait played {:.2f}x slower to fit {:.0f} Hz control",
                 time_scale, request.control_rate);
  return [gait, pregrasp = env.pregrasp()] {
    return std::make_unique<optimization::GaitController>(gait, pregrasp);
  };
}

// The planner's settings are checked here, once; its nominal gait solved
// once and shared; every controller has its own planning envs.
sim::ControllerFactory MakeSamplingControllers(
    const ControllerRequest& request) {
  const sim::EnvAssembly& env = *request.env;
  const optimization::SamplingParams params =
      optimization::ParseSamplingSettings(request.planner_settings);
  std::optional<optimization::GaitController> gait;
  if (params.nominal == optimization::SamplingNominal::kGait) {
    optimization::GaitTrajectory nominal =
        GaitFor(request, "sampling's nominal gait");
    optimization::GaitControllerParams playing;
    playing.time_scale = optimization::TimeScaleFor(
                             nominal, sim::ControlContextFor(
                                          env.params(), request.control_rate)) /
                         params.nominal_speed;
    gait.emplace(std::move(nominal), env.pregrasp(), playing);
  }
  const sim::EnvParams planning = optimization::PlanningEnvParams(
      env.params(), request.control_rate, params.physics_substeps);
  return [scene = optimization::PlanningScene(env.shared_scene(), planning),
          planning, encoder = env.encoder(), pregrasp = env.pregrasp(), gait,
          params, real_time = request.real_time] {
    return std::make_unique<optimization::SamplingController>(
        scene, planning, encoder, pregrasp, gait, params, real_time);
  };
}

namespace {

// The MPCs' first gait NLP: one cold solve here (the open-loop gait and its
// primal-dual solution), shared by every controller as its first warm
// start. A --trajectory gives the NLP parameters and schedule (e.g. a tuned
// gait).
struct SolvedCycle {
  optimization::GaitTrajectory gait;
  optimization::GaitWarmStart solution;
};

SolvedCycle SolveFirstCycle(const ControllerRequest& request, const char* who,
                            bool hand_velocity_limits,
                            double max_joint_velocity = 0) {
  const sim::EnvAssembly& env = *request.env;
  optimization::GaitNlpParams nlp;  // as the open-loop gait's (K = 24)
  optimization::GaitSchedule schedule = optimization::DefaultGait();
  if (!request.trajectory.empty()) {
    const auto given = optimization::ReadTrajectoryCsv(request.trajectory);
    nlp = given.params;
    schedule = given.gait;
    if (schedule.phases.empty())
      throw std::invalid_argument(
          "--trajectory " + request.trajectory +
          ": its knots do not spell a gait (phase indices must run 0, 1, "
          "... in order) so the MPC cannot re-solve it");
  }
  nlp.hand_velocity_limits = hand_velocity_limits;
  if (max_joint_velocity > 0) nlp.max_joint_velocity = max_joint_velocity;
  optimization::GaitSolver solver(env.scene(), schedule, nlp);
  const auto solved = solver.Solve();
  std::printf("  %s: %s gait NLP %s, %d iterations, %.2f s\n",
              sim::LidShapeName(env.params().scene.lid.shape).c_str(), who,
              solved.solver_message.c_str(), solved.iterations, solved.seconds);
  if (!solved.ok())
    throw std::runtime_error("gait NLP failed (" + solved.solver_message + ")");
  return {solved.trajectory, solver.last_solution()};
}

}  // namespace

sim::ControllerFactory MakeMpcControllers(const ControllerRequest& request) {
  const SolvedCycle cycle = SolveFirstCycle(request, "MPC's first", false);
  optimization::MpcParams params;
  params.wait_for_plans = !request.real_time;
  return [scene = request.env->shared_scene(), gait = cycle.gait,
          warm = cycle.solution, pregrasp = request.env->pregrasp(), params] {
    return std::make_unique<optimization::MpcController>(scene, gait, warm,
                                                         pregrasp, params);
  };
}

// Settings checked here, once; in real time each re-solve is bounded by
// most of the replanning interval.
sim::ControllerFactory MakeRecedingMpcControllers(
    const ControllerRequest& request) {
  const optimization::RecedingSettings settings =
      optimization::ParseRecedingSettings(request.planner_settings);
  const SolvedCycle cycle = SolveFirstCycle(request, "receding MPC's first",
                                            settings.hand_velocity_limits,
                                            settings.max_joint_velocity);
  if (settings.replan_knots >= cycle.gait.knots())
    throw std::invalid_argument("--planner-set: replan_knots (" +
                                std::to_string(settings.replan_knots) +
                                ") must be below K (" +
                                std::to_string(cycle.gait.knots()) + ")");
  optimization::RecedingMpcParams params;
  params.replan_knots = settings.replan_knots;
  params.hand_weight = settings.hand_weight;
  params.held_correction = settings.held_correction;
  params.wait_for_plans = !request.real_time;
  params.solver.terminal_weight = settings.terminal_weight;
  params.solver.warm_iterations = settings.warm_iterations;
  if (request.real_time) {
    const double knot_seconds =
        cycle.gait.dt() *
        optimization::TimeScaleFor(
            cycle.gait, sim::ControlContextFor(request.env->params(),
                                               request.control_rate));
    params.solver.max_solve_seconds =
        settings.max_solve_ms > 0 ? 1e-3 * settings.max_solve_ms
                                  : 0.8 * settings.replan_knots * knot_seconds;
  }
  return [scene = request.env->shared_scene(), gait = cycle.gait,
          warm = cycle.solution, pregrasp = request.env->pregrasp(), params] {
    return std::make_unique<optimization::RecedingMpcController>(
        scene, gait, warm, pregrasp, params);
  };
}

}  // namespace t2m::apps
