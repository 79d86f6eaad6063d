// `--controller sampling`: a SamplingPlanner replanned at every control
// step from what is measured (the observation's joints and targets, the
// lid angle when known, else the planner's own prediction), with a replica
// of the env's action pipeline (filter and joint loop) driven by the actions
// it sends. In eval every candidate is rolled out (deterministic given the
// seed); in real time a plan stops at its budget, and the rollouts it could
// not start are dropped and counted.
#ifndef T2M_OPTIMIZATION_SAMPLING_SAMPLING_CONTROLLER_H_
#define T2M_OPTIMIZATION_SAMPLING_SAMPLING_CONTROLLER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "optimization/sampling/sampling_planner.h"
#include "optimization/tracking/gait_controller.h"
#include "sim/control/controller.h"
#include "sim/task/action_filter.h"
#include "sim/task/joint_target_loop.h"

namespace t2m::optimization {

struct SamplingStats {
  long long plans = 0, late = 0, rollouts = 0, dropped = 0;
  long long skipped = 0;         // steps whose measurement was not finite
  long long physics_resets = 0;  // rollouts whose physics failed
  double improvement = 0;        // Σ (start cost − best cost) over plans
  std::vector<double> plan_seconds;
};

class SamplingController : public sim::Controller {
 public:
  // `planning` from PlanningEnvParams at the rate Act() is called at;
  // `gait` the nominal (absent for nominal: previous).
  SamplingController(std::shared_ptr<const sim::Scene> scene,
                     const sim::EnvParams& planning,
                     const std::shared_ptr<const sim::TactileEncoder>& encoder,
                     const sim::JointValues& pregrasp,
                     std::optional<GaitController> gait,
                     const SamplingParams& params, bool real_time);

  void Reset(const sim::ControlContext& context) override;
  void Observe(const sim::ControlFeedback& feedback) override {
    feedback_ = feedback;
  }
  void Act(const sim::ObservationLayout& layout, const double* obs,
           double* action) override;
  // "sampling: 600 plans (0 late), 12.0 rollouts/plan, 0 dropped; plan p50
  //  9.8 ms, p95 11.2 ms; cost -1.23 per plan below the shifted plan"
  std::string Summary() const override;
  const SamplingStats& stats() const { return stats_; }
  const PlanReport& last_report() const { return last_; }

 private:
  // The state to plan from: measured where measured, else predicted.
  sim::MeasuredState Estimate(const sim::ObservationLayout& layout,
                              const double* obs);

  std::shared_ptr<const sim::Scene> scene_;  // the planner's envs use it
  sim::EnvParams planning_;
  SamplingPlanner planner_;
  std::optional<GaitController> gait_template_, gait_;
  bool real_time_;
  sim::ControlContext context_;
  sim::ControlFeedback feedback_;
  sim::ActionFilter filter_;  // the env's, replayed on the actions sent
  sim::JointTargetLoop loop_;
  int step_ = 0;
  double last_lid_angle_ = 0;
  SamplingStats stats_;
  PlanReport last_;
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_SAMPLING_SAMPLING_CONTROLLER_H_
