#include "optimization/gait/gait_nlp.h"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <vector>

#include "optimization/gait/gait_ipopt.h"
#include "optimization/gait/gait_problem.h"

namespace t2m::optimization {

constexpr int kWarmIterations = 30;  // measured: converged re-solves take ≤ 25

struct GaitSolver::Impl {
  Impl(const sim::Scene& scene, const GaitSchedule& gait,
       const GaitNlpParams& p)
      : problem(scene, gait, p), params(p), app(MakeGaitIpopt(p)) {}

  GaitProblem problem;
  GaitNlpParams params;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;  // null: failed to initialize
  GaitWarmStart last;  // the previous solution (empty: none)
};

GaitSolver::GaitSolver(const sim::Scene& scene, const GaitSchedule& gait,
                       const GaitNlpParams& params)
    : impl_(std::make_unique<Impl>(scene, gait, params)) {}

GaitSolver::~GaitSolver() = default;

bool GaitSolver::warm() const { return !impl_->last.x.empty(); }

void GaitSolver::ForgetSolution() { impl_->last = {}; }

const GaitWarmStart& GaitSolver::last_solution() const { return impl_->last; }

void GaitSolver::WarmStartFrom(const GaitWarmStart& start) {
  if (!start.empty() &&
      static_cast<int>(start.x.size()) != impl_->problem.num_variables())
    throw std::invalid_argument(
        "gait solver: warm start of another problem size");
  impl_->last = start;
}

GaitSolveResult GaitSolver::Solve(const GaitStart& start) {
  GaitProblem& problem = impl_->problem;
  GaitSolveResult result;
  if (!Ipopt::IsValid(impl_->app)) {
    result.solver_message = "Ipopt failed to initialize";
    return result;
  }
  problem.SetStart(start.lid_angle, start.has_hand ? &start.hand : nullptr,
                   start.hand_weight, start.has_held ? &start.held : nullptr);
  GaitWarmStart begin;
  const bool warm_start = warm();
  if (warm_start) {
    begin = impl_->last;  // the same cycle, its lid angles moved to now
    const double shift = start.lid_angle - impl_->last.lid_angle;
    for (int k = 0; k < problem.layout().knots; ++k)
      begin.x[problem.ThetaIndex(k)] += shift;
  } else {
    begin.x = problem.InitialGuess();
  }
  SetGaitWarmStart(*impl_->app, impl_->params, warm_start, kWarmIterations);
  GaitWarmStart solution;
  result = RunGaitIpopt(*impl_->app, problem, std::move(begin),
                        impl_->params.exact_hessian, solution);
  // Only a converged point is worth starting from; a failure goes cold.
  if (result.ok()) {
    impl_->last = std::move(solution);
    impl_->last.lid_angle = start.lid_angle;
  } else {
    impl_->last = {};
  }
  spdlog::debug("gait NLP: {} after {} iterations, {:.3f} s ({})",
                result.solver_message, result.iterations, result.seconds,
                warm_start ? "warm" : "cold");
  return result;
}

GaitSolveResult SolveGait(const sim::Scene& scene, const GaitSchedule& gait,
                          const GaitNlpParams& params) {
  return GaitSolver(scene, gait, params).Solve();
}

}  // namespace t2m::optimization
