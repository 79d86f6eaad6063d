#include "optimization/receding/receding_solver.h"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "optimization/gait/gait_ipopt.h"
#include "optimization/gait/gait_problem.h"

namespace t2m::optimization {

namespace {
GaitWarmStart ColdStart(const GaitProblem& problem) {
  GaitWarmStart start;
  start.x = problem.InitialGuess();
  return start;
}
}  // namespace

struct RecedingGaitSolver::Ipopt {
  ::Ipopt::SmartPtr<::Ipopt::IpoptApplication> app;
};

RecedingGaitSolver::RecedingGaitSolver(const sim::Scene& scene,
                                       const GaitTrajectory& cycle,
                                       const GaitWarmStart& solution,
                                       const RecedingSolverParams& params)
    : scene_(scene), cycle_(cycle), params_(params), ipopt_(new Ipopt) {
  if (cycle_.knots() < 4 || cycle_.gait.phases.empty())
    throw std::invalid_argument(
        "receding solver: needs a solved cycle with its gait schedule");
  if (!(params_.terminal_weight >= 0))
    throw std::invalid_argument(
        "receding solver: terminal_weight must be >= 0");
  if (params_.warm_iterations < 1)
    throw std::invalid_argument(
        "receding solver: warm_iterations must be >= 1");
  if (!(params_.max_solve_seconds >= 0))
    throw std::invalid_argument(
        "receding solver: max_solve_seconds must be >= 0");
  cycle_problem_ =
      std::make_unique<GaitProblem>(scene_, cycle_.gait, cycle_.params);
  problems_.resize(cycle_.knots());
  ipopt_->app = MakeGaitIpopt(cycle_.params);
  if (!solution.empty()) {
    if (static_cast<int>(solution.x.size()) != cycle_problem_->num_variables())
      throw std::invalid_argument(
          "receding solver: the cycle's solution has another size");
    cycle_solution_ = solution;
    ForgetSolution();
  }
}

RecedingGaitSolver::~RecedingGaitSolver() = default;

void RecedingGaitSolver::ForgetSolution() {
  last_ = cycle_solution_;  // empty without one: the next solve is cold
  last_problem_ = cycle_problem_.get();
  last_phase_ = 0;
}

GaitProblem& RecedingGaitSolver::Problem(int phase) {
  if (phase < 0 || phase >= cycle_.knots())
    throw std::invalid_argument("receding solver: phase " +
                                std::to_string(phase) + " outside [0, " +
                                std::to_string(cycle_.knots()) + ")");
  if (!problems_[phase]) {
    GaitHorizon horizon;
    horizon.receding = true;
    horizon.phase = phase;
    problems_[phase] = std::make_unique<GaitProblem>(scene_, cycle_.gait,
                                                     cycle_.params, horizon);
  }
  return *problems_[phase];
}

GaitSolveResult RecedingGaitSolver::Solve(const GaitStart& start) {
  GaitSolveResult result;
  if (!::Ipopt::IsValid(ipopt_->app)) {
    result.solver_message = "Ipopt failed to initialize";
    return result;
  }
  const int knots = cycle_.knots();
  double extra_seconds = 0;  // a restart's cycle solve
  GaitProblem& problem = Problem(start.phase);
  problem.SetStart(start.lid_angle, start.has_hand ? &start.hand : nullptr,
                   start.hand_weight, start.has_held ? &start.held : nullptr);
  const sim::JointValues& terminal =
      cycle_.q[(start.phase + knots - 1) % knots];
  problem.SetTerminal(&terminal, params_.terminal_weight);

  // One Ipopt run of `target` from `begin` (warm: with multipliers).
  auto run = [&](GaitProblem& target, GaitWarmStart begin, bool warm_start) {
    SetGaitWarmStart(*ipopt_->app, cycle_.params, warm_start,
                     params_.warm_iterations);
    const double budget = params_.max_solve_seconds > 0
                              ? params_.max_solve_seconds
                              : cycle_.params.max_seconds;
    ipopt_->app->Options()->SetNumericValue("max_cpu_time", budget);
    GaitWarmStart solution;
    GaitSolveResult r = RunGaitIpopt(*ipopt_->app, target, std::move(begin),
                                     cycle_.params.exact_hessian, solution);
    return std::make_pair(std::move(r), std::move(solution));
  };
  const bool restart = start.cold || !warm();
  if (restart && !cycle_solution_.empty()) {
    // First the cycle where the lid is now (warm from its solution at angle
    // 0, as the cycle MPC re-solves): measured, a horizon solved cold from
    // the NLP's guess, or from the cycle's solution at angle 0, could fail
    // (the hexagon's horizon from cycle knot 0 never converged).
    cycle_problem_->SetStart(start.lid_angle, nullptr, 0, nullptr);
    GaitWarmStart begin = cycle_solution_;
    for (int k = 0; k < knots; ++k)
      begin.x[cycle_problem_->ThetaIndex(k)] += start.lid_angle;
    auto [cycle, cycle_point] = run(*cycle_problem_, std::move(begin), true);
    if (cycle.ok() && start.cold && start.phase == 0) {
      // The first plan: the cycle itself, placed on the lid.
      last_ = std::move(cycle_point);
      last_.lid_angle = start.lid_angle;
      last_problem_ = cycle_problem_.get();
      last_phase_ = 0;
      return cycle;
    }
    if (cycle.ok()) {
      last_ = std::move(cycle_point);
      last_.lid_angle = start.lid_angle;
      last_problem_ = cycle_problem_.get();
      last_phase_ = 0;
    }
    extra_seconds = cycle.seconds;
  }
  auto [solved, solution] =
      warm() ? run(problem,
                   ShiftWarmStart(
                       *last_problem_, last_, problem,
                       ((start.phase - last_phase_) % knots + knots) % knots,
                       start.lid_angle, &cycle_),
                   true)
             : run(problem, ColdStart(problem), false);
  solved.seconds += extra_seconds;
  result = std::move(solved);
  // After a failure the next horizon restarts from the cycle (measured:
  // restarting from the last converged horizon, shifted ever further, or
  // from the cycle's solution at angle 0, whose faces are where the lid was
  // then, failed again and again on the polygons).
  if (result.ok()) {
    last_ = std::move(solution);
    last_.lid_angle = start.lid_angle;
    last_problem_ = &problem;
    last_phase_ = start.phase;
  } else {
    last_ = {};
  }
  spdlog::debug(
      "receding gait NLP (phase {}): {} after {} iterations, {:.3f} s",
      start.phase, result.solver_message, result.iterations, result.seconds);
  return result;
}

}  // namespace t2m::optimization
