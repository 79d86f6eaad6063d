// The closed-loop model-based controller: the gait NLP replanned at every
// gait-cycle boundary from the measured joint positions and lid angle (the
// holds land on the lid's faces as they will be), solved in a PlanWorker
// thread warm-started from the previous plan, and tracked like the
// open-loop gait between boundaries. Without a measured lid angle (the real
// hand) it uses a LidAngleEstimator on the holding fingertips.
#ifndef T2M_OPTIMIZATION_MPC_MPC_CONTROLLER_H_
#define T2M_OPTIMIZATION_MPC_MPC_CONTROLLER_H_

#include <memory>
#include <optional>
#include <vector>

#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_trajectory.h"
#include "optimization/mpc/lid_angle_estimator.h"
#include "optimization/mpc/plan_worker.h"
#include "sim/control/controller.h"

namespace t2m::optimization {

struct MpcParams {
  double approach_time = 0.3;  // s from the pre-grasp to the first knot
  double time_scale = 0;  // as GaitControllerParams: 0 = fit the control rate
  // per rad² pulling the plan's first knot to the measured q. Small: the
  // measured hand lags its targets, and a plan pulled onto the lag squeezes
  // less (10 cost the cylinder 9% of its RS, 0.1 nothing measurable).
  double hand_weight = 0.1;
  // true (simulation: eval, compare, gait demos): at a boundary, wait for the
  // plan requested one cycle earlier, so results do not depend on how fast
  // the machine solves. false (deploy, real time): never wait; a plan not
  // ready in time is counted late and the current plan repeats.
  bool wait_for_plans = true;
  // Keep the rim points of holds that run on into the next plan (polygons:
  // no periodic copy). Off: with the cycle's periodic closure q_K = q_0 it
  // makes most re-solves infeasible (docs/results/mpc.md); it needs a
  // non-periodic horizon.
  bool pin_held_contacts = false;
};

struct MpcStats {
  int64_t requested = 0, used = 0, failed = 0, late = 0;
  std::vector<double> solve_seconds;  // every finished re-solve
};

// At a plan boundary, the re-solve of `ticket` from `worker` (waiting for it
// when `wait`), counted in `stats`: late when not ready, failed, or used
// (its solve time kept either way). Returns the plan to switch to, or
// nothing: the current plan continues. `who` names the controller in the
// first few warnings of each kind (then they are only counted).
std::optional<GaitTrajectory> TakePlan(PlanWorker& worker, int64_t ticket,
                                       bool wait, const char* who,
                                       MpcStats& stats);

// "<who>: N re-solves used, F failed, L late; re-solve p50 … ms, p95 … ms;
// lid measured|estimated X rad"
std::string FormatMpcStats(const char* who, const MpcStats& stats,
                           bool lid_measured, double lid);

class MpcController : public sim::Controller {
 public:
  // `open_loop` is the cold-solved gait at lid angle 0 and `warm` its
  // solution (GaitSolver::last_solution), shared by every controller.
  MpcController(std::shared_ptr<const sim::Scene> scene,
                GaitTrajectory open_loop, GaitWarmStart warm,
                const sim::JointValues& pregrasp, const MpcParams& params = {});

  void Reset(const sim::ControlContext& context) override;
  void Observe(const sim::ControlFeedback& feedback) override;
  void Act(const sim::ObservationLayout& layout, const double* obs,
           double* action) override;

  // "N re-solves used, F failed, L late, re-solve p50 … ms p95 … ms, lid
  // measured|estimated X rad"
  std::string Summary() const override;
  const MpcStats& stats() const { return stats_; }
  const GaitTrajectory& plan() const { return plan_; }
  double lid_estimate() const { return lid_; }

 private:
  void OnCycleStart(const sim::JointValues& q);
  sim::JointValues TargetAt(double t) const;  // t since the cycle began

  std::shared_ptr<const sim::Scene> scene_;
  GaitTrajectory open_loop_, plan_;
  GaitWarmStart warm_;
  sim::JointValues pregrasp_;
  MpcParams params_;
  sim::ControlContext context_;
  std::unique_ptr<PlanWorker> worker_;
  LidAngleEstimator estimator_;
  MpcStats stats_;
  double time_scale_ = 1;
  int step_ = 0;
  double cycle_start_ = 0;  // s, when the current cycle began
  bool in_cycles_ = false;
  int cycles_ = 0;  // boundaries passed in this episode (stats_ spans all)
  int64_t pending_ = -1;  // request id of the next cycle's plan
  sim::ControlFeedback feedback_;
  double lid_ = 0, lid_at_last_cycle_ = 0;  // rad, measured or estimated
  sim::JointValues smoothed_{};
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_MPC_MPC_CONTROLLER_H_
