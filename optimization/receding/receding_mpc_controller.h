// The NLP MPC over a receding, non-periodic horizon (`--controller
// receding`): every `replan_knots` knots of the gait's clock a new K-knot
// horizon is solved (RecedingGaitSolver, in a PlanWorker thread) for the
// moment it will start: knot 0 from the joint command in effect then, the
// lid from the measured angle plus the plan's progress until then, and the
// holds that run on into it kept where the pads actually are (HoldLocator
// on the measured joints; on the plan's targets for pads landing before
// it starts). The finger schedule advances with time: the horizon starts at
// that moment's cycle knot. Tracked between switches like the gait; a plan
// not converged or late is counted and the current one continues.
#ifndef T2M_OPTIMIZATION_RECEDING_RECEDING_MPC_CONTROLLER_H_
#define T2M_OPTIMIZATION_RECEDING_RECEDING_MPC_CONTROLLER_H_

#include <memory>
#include <string>
#include <vector>

#include "optimization/gait/gait_trajectory.h"
#include "optimization/gait/hold_locator.h"
#include "optimization/mpc/lid_angle_estimator.h"
#include "optimization/mpc/mpc_controller.h"
#include "optimization/mpc/plan_worker.h"
#include "optimization/receding/receding_solver.h"
#include "sim/control/controller.h"

namespace t2m::optimization {

struct RecedingMpcParams {
  double approach_time = 0.3;  // s from the pre-grasp to the first knot
  double time_scale = 0;  // as GaitControllerParams: 0 = fit the control rate
  // Knots between re-solves (at K = 24 and a 0.6 s cycle, 4 = every 0.1 s):
  // the horizon a plan is solved for starts this many knots after the
  // request, so a solve has that long in real time.
  int replan_knots = 4;
  double hand_weight = 0.1;  // per rad², q_0 toward the command in effect
  // rad: a hold running on into the horizon keeps the plan's rim point moved
  // toward where the measured pad is by at most this per re-solve.
  double held_correction = 0.05;
  // true (simulation): wait for each plan, so results do not depend on the
  // machine; false (deploy): never wait, count late plans, and bound each
  // re-solve by max_solve_seconds of wall time.
  bool wait_for_plans = true;
  RecedingSolverParams solver;
};

class RecedingMpcController : public sim::Controller {
 public:
  // `cycle` is the cold-solved gait (its NLP parameters give K, the period
  // and the joint-rate bounds) and `solution` its primal-dual point.
  RecedingMpcController(std::shared_ptr<const sim::Scene> scene,
                        GaitTrajectory cycle, GaitWarmStart solution,
                        const sim::JointValues& pregrasp,
                        const RecedingMpcParams& params = {});

  void Reset(const sim::ControlContext& context) override;
  void Observe(const sim::ControlFeedback& feedback) override;
  void Act(const sim::ObservationLayout& layout, const double* obs,
           double* action) override;

  // "receding mpc: N re-solves used, F failed, L late; re-solve p50 … ms,
  // p95 … ms; lid measured|estimated X rad"
  std::string Summary() const override;
  const MpcStats& stats() const { return stats_; }
  const GaitTrajectory& plan() const { return plan_; }
  int64_t plan_knot() const { return plan_knot_; }

 private:
  void TakeFirstPlan(bool approach_over);
  void OnBoundary(const sim::JointValues& q);
  void RequestHorizon(int64_t knot, const sim::JointValues& q);
  // The plan's lid angle (rad, world) at its knot index u (past its end:
  // the cycle repeated with its rotation).
  double PlanLidAt(int64_t u) const;

  std::shared_ptr<const sim::Scene> scene_;
  GaitTrajectory cycle_, plan_;
  GaitWarmStart solution_;
  sim::JointValues pregrasp_;
  RecedingMpcParams params_;
  sim::ControlContext context_;
  std::unique_ptr<PlanWorker> worker_;
  LidAngleEstimator estimator_;
  HoldLocator locator_;
  MpcStats stats_;
  double time_scale_ = 1, knot_seconds_ = 0;
  int step_ = 0;
  bool in_gait_ = false;
  bool first_plan_ = false;    // the first horizon replaced the cycle
  int64_t plan_knot_ = 0;      // gait-clock knot of the plan's knot 0
  int64_t next_boundary_ = 0;  // gait-clock knot of the next switch
  int64_t pending_ = -1;       // request id of the plan for next_boundary_
  sim::ControlFeedback feedback_;
  double lid_ = 0;  // rad, measured or estimated
  sim::JointValues smoothed_{};
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_RECEDING_RECEDING_MPC_CONTROLLER_H_
