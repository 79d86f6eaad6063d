#include "optimization/gait/gait_ipopt.h"

#include <spdlog/spdlog.h>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "optimization/gait/ipopt_status.h"

namespace t2m::optimization {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt's view of a GaitProblem. Every callback catches everything: an
// exception must not unwind through Ipopt's frames, so it becomes a failed
// evaluation (Ipopt then stops with an evaluation error).
using PrimalDual = GaitWarmStart;

class GaitTnlp : public Ipopt::TNLP {
 public:
  // `start.x` is the starting point; with multipliers it is a warm start.
  GaitTnlp(GaitProblem& problem, PrimalDual start, bool exact_hessian)
      : problem_(problem), start_(std::move(start)), exact_(exact_hessian) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac = problem_.num_jacobian_nonzeros();
    nnz_h = exact_ ? static_cast<Index>(problem_.HessianRows().size()) : 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl,
                       Number* gu) override {
    return Guard([&] { problem_.Bounds(xl, xu, gl, gu); });
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z,
                          Number* z_lower, Number* z_upper, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_x) std::copy(start_.x.begin(), start_.x.begin() + n, x);
    if (init_z) {
      if (static_cast<Index>(start_.z_lower.size()) != n) return false;
      std::copy(start_.z_lower.begin(), start_.z_lower.end(), z_lower);
      std::copy(start_.z_upper.begin(), start_.z_upper.end(), z_upper);
    }
    if (init_lambda) {
      if (static_cast<Index>(start_.lambda.size()) != m) return false;
      std::copy(start_.lambda.begin(), start_.lambda.end(), lambda);
    }
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    return Guard([&] { f = problem_.Objective(x); });
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    return Guard([&] { problem_.ObjectiveGradient(x, grad); });
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return Guard([&] { problem_.Constraints(x, g); });
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* rows,
                  Index* cols, Number* values) override {
    return Guard([&] {
      if (values) {
        problem_.JacobianValues(x, values);
        return;
      }
      const auto& r = problem_.JacobianRows();
      const auto& c = problem_.JacobianColumns();
      for (Index e = 0; e < nele; ++e) rows[e] = r[e], cols[e] = c[e];
    });
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index,
              const Number* lambda, bool, Index nele, Index* rows, Index* cols,
              Number* values) override {
    if (!exact_) return false;
    return Guard([&] {
      if (values) {
        problem_.HessianValues(x, sigma, lambda, values);
        return;
      }
      const auto& r = problem_.HessianRows();
      const auto& c = problem_.HessianColumns();
      for (Index e = 0; e < nele; ++e) rows[e] = r[e], cols[e] = c[e];
    });
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                         const Number* z_lower, const Number* z_upper, Index m,
                         const Number* g, const Number* lambda,
                         Number objective, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    solution_.x.assign(x, x + n);
    solution_.z_lower.assign(z_lower, z_lower + n);
    solution_.z_upper.assign(z_upper, z_upper + n);
    solution_.lambda.assign(lambda, lambda + m);
    g_.assign(g, g + m);
    objective_ = objective;
  }

  Ipopt::SolverReturn status() const { return status_; }
  const PrimalDual& solution() const { return solution_; }
  const std::vector<double>& x() const { return solution_.x; }
  const std::vector<double>& g() const { return g_; }
  double objective() const { return objective_; }
  const std::string& error() const { return error_; }

 private:
  template <typename F>
  bool Guard(F&& body) {
    try {
      body();
      return true;
    } catch (const std::exception& e) {
      error_ = e.what();
    } catch (...) {
      error_ = "unknown exception";
    }
    return false;
  }

  GaitProblem& problem_;
  PrimalDual start_, solution_;
  bool exact_ = false;
  std::vector<double> g_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  double objective_ = 0;
  std::string error_;
};

}  // namespace

Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeGaitIpopt(const GaitNlpParams& p) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetStringValue("hessian_approximation",
                   p.exact_hessian ? "exact" : "limited-memory");
  o.SetNumericValue("tol", p.tolerance);
  o.SetNumericValue("constr_viol_tol", p.constraint_tolerance);
  o.SetIntegerValue("max_iter", p.max_iterations);
  o.SetNumericValue("max_cpu_time", p.max_seconds);
  o.SetIntegerValue("print_level", p.print_level);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetStringValue("mu_strategy", "adaptive");
  // Measured on this problem: a short history with the scalar2 initial
  // Hessian halves the iterations of Ipopt's default L-BFGS settings.
  o.SetStringValue("limited_memory_initialization", "scalar2");
  o.SetIntegerValue("limited_memory_max_history", 4);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return nullptr;
  return app;
}

void SetGaitWarmStart(Ipopt::IpoptApplication& app, const GaitNlpParams& p,
                      bool on, int warm_iterations) {
  Ipopt::OptionsList& o = *app.Options();
  o.SetStringValue("warm_start_init_point", on ? "yes" : "no");
  // A re-solve that has not converged by then is not going to in time: it
  // fails fast and the MPC keeps its plan (cold solves get the full budget).
  o.SetIntegerValue("max_iter", on ? std::min(p.max_iterations, warm_iterations)
                                   : p.max_iterations);
  if (!on) {
    o.SetNumericValue("mu_init", 0.1);  // Ipopt's default
    return;
  }
  // Start close to the previous barrier problem, not Ipopt's default
  // mu = 0.1 that would push the iterate back into the interior.
  o.SetNumericValue("mu_init", 1e-5);
  o.SetNumericValue("warm_start_bound_push", 1e-6);
  o.SetNumericValue("warm_start_bound_frac", 1e-6);
  o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
  o.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
  o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
}

GaitSolveResult RunGaitIpopt(Ipopt::IpoptApplication& app, GaitProblem& problem,
                             GaitWarmStart begin, bool exact_hessian,
                             GaitWarmStart& solution) {
  GaitSolveResult result;
  solution = {};
  Ipopt::SmartPtr<GaitTnlp> nlp =
      new GaitTnlp(problem, std::move(begin), exact_hessian);
  // Debian's sequential MUMPS keeps global state: two solves at once in one
  // process crash it ("PB allocation in DMUMPS_LOAD_INIT"). One at a time.
  static std::mutex mumps;
  std::lock_guard<std::mutex> one_at_a_time(mumps);
  const auto clock_start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app.OptimizeTNLP(nlp);
  result.seconds = std::chrono::duration<double>(
                       std::chrono::steady_clock::now() - clock_start)
                       .count();
  result.status = ToSolveStatus(status);
  result.solver_message = IpoptStatusName(status);
  if (!nlp->error().empty())
    result.solver_message += " (evaluation error: " + nlp->error() + ")";
  if (Ipopt::IsValid(app.Statistics()))
    result.iterations = app.Statistics()->IterationCount();
  if (nlp->x().empty()) return result;
  result.objective = nlp->objective();
  result.trajectory = problem.ToTrajectory(nlp->x().data());
  std::vector<double> xl(problem.num_variables()), xu(xl.size());
  std::vector<double> gl(problem.num_constraints()), gu(gl.size());
  problem.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  for (size_t r = 0; r < gl.size(); ++r)
    result.max_violation = std::max(
        {result.max_violation, gl[r] - nlp->g()[r], nlp->g()[r] - gu[r]});
  solution = nlp->solution();
  return result;
}

}  // namespace t2m::optimization
