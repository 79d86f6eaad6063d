#include "optimization/gait_nlp.h"

#include <spdlog/spdlog.h>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <vector>

#include "optimization/gait_problem.h"

namespace t2m::optimization {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt's view of a GaitProblem. Every callback catches everything: an
// exception must not unwind through Ipopt's frames, so it becomes a failed
// evaluation (Ipopt then stops with an evaluation error).
class GaitTnlp : public Ipopt::TNLP {
 public:
  GaitTnlp(GaitProblem& problem, std::vector<double> start)
      : problem_(problem), start_(std::move(start)) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac = problem_.num_jacobian_nonzeros();
    nnz_h = 0;  // limited-memory Hessian
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl,
                       Number* gu) override {
    return Guard([&] { problem_.Bounds(xl, xu, gl, gu); });
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*,
                          Number*, Index, bool, Number*) override {
    if (init_x) std::copy(start_.begin(), start_.begin() + n, x);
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
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                         const Number*, const Number*, Index m, const Number* g,
                         const Number*, Number objective,
                         const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_.assign(x, x + n);
    g_.assign(g, g + m);
    objective_ = objective;
  }

  Ipopt::SolverReturn status() const { return status_; }
  const std::vector<double>& x() const { return x_; }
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
  std::vector<double> start_, x_, g_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  double objective_ = 0;
  std::string error_;
};

SolveStatus MapStatus(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::kIterationLimit;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kTimeLimit;
    default:
      return SolveStatus::kFailed;
  }
}

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "Ipopt_Error";
  }
}

}  // namespace

const char* SolveStatusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kAcceptable:
      return "acceptable";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kIterationLimit:
      return "iteration limit";
    case SolveStatus::kTimeLimit:
      return "time limit";
    case SolveStatus::kFailed:
      return "failed";
  }
  return "failed";
}

GaitSolveResult SolveGait(const sim::Scene& scene, const GaitSchedule& gait,
                          const GaitNlpParams& params) {
  GaitProblem problem(scene, gait, params);
  Ipopt::SmartPtr<GaitTnlp> nlp = new GaitTnlp(problem, problem.InitialGuess());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", params.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol",
                                  params.constraint_tolerance);
  app->Options()->SetIntegerValue("max_iter", params.max_iterations);
  app->Options()->SetNumericValue("max_cpu_time", params.max_seconds);
  app->Options()->SetIntegerValue("print_level", params.print_level);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // Measured on this problem: a short history with the scalar2 initial
  // Hessian halves the iterations of Ipopt's default L-BFGS settings.
  app->Options()->SetStringValue("limited_memory_initialization", "scalar2");
  app->Options()->SetIntegerValue("limited_memory_max_history", 4);
  GaitSolveResult result;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.solver_message = "Ipopt failed to initialize";
    return result;
  }
  const auto begin = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
          .count();
  result.status = MapStatus(status);
  result.solver_message = IpoptStatusName(status);
  if (!nlp->error().empty())
    result.solver_message += " (evaluation error: " + nlp->error() + ")";
  if (Ipopt::IsValid(app->Statistics()))
    result.iterations = app->Statistics()->IterationCount();
  if (nlp->x().empty()) return result;
  result.objective = nlp->objective();
  result.trajectory = problem.ToTrajectory(nlp->x().data());
  std::vector<double> xl(problem.num_variables()), xu(xl.size());
  std::vector<double> gl(problem.num_constraints()), gu(gl.size());
  problem.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  for (size_t r = 0; r < gl.size(); ++r)
    result.max_violation = std::max(
        {result.max_violation, gl[r] - nlp->g()[r], nlp->g()[r] - gu[r]});
  spdlog::debug("gait NLP: {} after {} iterations, {:.3f} s",
                result.solver_message, result.iterations, result.seconds);
  return result;
}

}  // namespace t2m::optimization
