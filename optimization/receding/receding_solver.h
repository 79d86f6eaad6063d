// The gait NLP over a receding horizon that is not a cycle: K knots from
// the cycle knot GaitStart::phase on, knot 0 from the command in effect,
// the holds that run into the horizon kept on their measured rim points,
// and a terminal pull toward the cycle's pose at the horizon's end instead
// of the closure q_K = q_0 (which assumes a round lid). Each solve is
// warm-started primal-dual from the previous solution shifted by the knots
// the horizon advanced (the first from the cold-solved cycle), so a
// re-solve costs a few Newton iterations.
#ifndef T2M_OPTIMIZATION_RECEDING_RECEDING_SOLVER_H_
#define T2M_OPTIMIZATION_RECEDING_RECEDING_SOLVER_H_

#include <memory>
#include <vector>

#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_trajectory.h"

namespace t2m::optimization {

class GaitProblem;

struct RecedingSolverParams {
  // per rad² of |q_{K−1} − cycle pose|²: the horizon ends where the gait
  // can go on (0: free end).
  double terminal_weight = 1.0;
  int warm_iterations = 30;  // a warm re-solve that needs more has failed
  // s of wall time per warm re-solve (Ipopt's max_cpu_time); 0 = the NLP's
  // max_seconds. Real time only: a limit in wall time makes results depend
  // on the machine.
  double max_solve_seconds = 0;
};

class RecedingGaitSolver : public GaitPlanner {
 public:
  // `cycle` is the cold-solved open-loop gait (its NLP parameters, schedule
  // and poses) and `solution` its primal-dual point (GaitSolver's
  // last_solution; may be empty: the first solve is then cold).
  RecedingGaitSolver(const sim::Scene& scene, const GaitTrajectory& cycle,
                     const GaitWarmStart& solution,
                     const RecedingSolverParams& params = {});
  ~RecedingGaitSolver() override;
  RecedingGaitSolver(const RecedingGaitSolver&) = delete;
  RecedingGaitSolver& operator=(const RecedingGaitSolver&) = delete;

  // Throws std::invalid_argument for a phase outside [0, K).
  GaitSolveResult Solve(const GaitStart& start) override;
  bool warm() const { return !last_.empty(); }
  // The next solve starts from the cycle's solution (cold without one).
  void ForgetSolution();

 private:
  GaitProblem& Problem(int phase);  // built on first use, then kept

  const sim::Scene& scene_;
  GaitTrajectory cycle_;
  RecedingSolverParams params_;
  std::unique_ptr<GaitProblem> cycle_problem_;          // the solution's layout
  std::vector<std::unique_ptr<GaitProblem>> problems_;  // [phase]
  struct Ipopt;
  std::unique_ptr<Ipopt> ipopt_;
  GaitWarmStart cycle_solution_;               // the cycle's, to restart from
  GaitWarmStart last_;                         // the last converged point
  const GaitProblem* last_problem_ = nullptr;  // its problem
  int last_phase_ = 0;
};

// The primal-dual point `from` (a solution of `source`, a cycle or a
// horizon) as a start for `target`, whose knot 0 is knot `shift` of
// `source`, with θ_0 moved to `lid_angle`. Knots past the source's end: a
// cycle's first ones one cycle on (the lid advanced by its Δ); a horizon's
// last knot moved on as `cycle` moves from there (without `cycle`, its
// first knots one cycle on). Multipliers follow their constraint blocks.
GaitWarmStart ShiftWarmStart(const GaitProblem& source,
                             const GaitWarmStart& from,
                             const GaitProblem& target, int shift,
                             double lid_angle,
                             const GaitTrajectory* cycle = nullptr);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_RECEDING_RECEDING_SOLVER_H_
