// Solving one finger-gaiting cycle with Ipopt (limited-memory Hessian,
// exact sparse constraint Jacobian from GaitProblem), cold or warm-started
// from the measured state (GaitSolver, the MPC's). Ipopt's status is
// mapped to the toolkit's own SolveStatus, with iterations and time.
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_NLP_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_NLP_H_

#include <memory>
#include <string>
#include <vector>

#include "optimization/gait/gait_params.h"
#include "optimization/gait/gait_trajectory.h"
#include "optimization/gait/solve_status.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

struct GaitSolveResult {
  SolveStatus status = SolveStatus::kFailed;
  std::string solver_message;  // Ipopt's own status name
  int iterations = 0;
  double seconds = 0;  // wall time of the Ipopt solve (not the IK guess)
  double objective = 0;
  double max_violation = 0;   // worst constraint violation at the solution
  GaitTrajectory trajectory;  // the last iterate (valid when solved)
  bool ok() const {
    return status == SolveStatus::kSolved || status == SolveStatus::kAcceptable;
  }
};

// A cold solve of the open-loop gait (lid at 0, no measured hand).
GaitSolveResult SolveGait(const sim::Scene& scene, const GaitSchedule& gait,
                          const GaitNlpParams& params);

// Where a re-solve starts: the state measured now.
struct GaitStart {
  // Receding horizons (RecedingGaitSolver): the cycle knot the horizon
  // starts at; `hand` is then the joint command in effect there.
  int phase = 0;
  // Receding: start over, not from the previous solution (the first plan,
  // on a lid not at the cycle's angle: at phase 0 it is the cycle re-solved
  // there).
  bool cold = false;
  double lid_angle = 0;  // rad, the lid now (holds land on its faces there)
  bool has_hand = false;
  sim::JointValues hand{};  // rad, measured joint positions
  double hand_weight = 10;  // per rad² of |q_0 − hand|² in the objective
  // Holds continuing into the cycle keep these rim points (polygons).
  bool has_held = false;
  HeldContacts held;
};

// A converged primal-dual point and the lid angle its cycle started at:
// what a warm start needs, copyable so that many solvers share one.
struct GaitWarmStart {
  std::vector<double> x, z_lower, z_upper, lambda;
  double lid_angle = 0;  // rad
  bool empty() const { return x.empty(); }
};

// What a PlanWorker solves with: the cycle (GaitSolver) or a receding
// horizon (RecedingGaitSolver). Not thread safe: one per worker.
class GaitPlanner {
 public:
  virtual ~GaitPlanner() = default;
  virtual GaitSolveResult Solve(const GaitStart& start) = 0;
};

// The gait NLP kept alive across solves, for the MPC: the first solve is
// cold (IK guess); every later one is warm-started primal-dual from the
// previous solution with its lid angles shifted to the new start, so a
// re-solve costs a few iterations. Not thread safe: one per worker.
class GaitSolver : public GaitPlanner {
 public:
  GaitSolver(const sim::Scene& scene, const GaitSchedule& gait,
             const GaitNlpParams& params);
  ~GaitSolver() override;
  GaitSolver(const GaitSolver&) = delete;
  GaitSolver& operator=(const GaitSolver&) = delete;

  GaitSolveResult Solve(const GaitStart& start) override;
  GaitSolveResult Solve() { return Solve(GaitStart{}); }
  bool warm() const;      // the next solve is warm-started
  void ForgetSolution();  // the next solve is cold
  // The last converged solution (empty after a failure), and a start taken
  // from another solver's.
  const GaitWarmStart& last_solution() const;
  void WarmStartFrom(const GaitWarmStart& start);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_NLP_H_
