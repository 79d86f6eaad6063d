// The MPC's solver thread. The control loop posts a replanning request (the
// measured start of a coming cycle) and later takes the result; the worker
// solves with its own GaitSolver, warm-started from its previous solution.
// A request not yet started is replaced by a newer one; nothing the control
// loop calls waits for Ipopt unless it asks to (simulation).
#ifndef T2M_OPTIMIZATION_MPC_PLAN_WORKER_H_
#define T2M_OPTIMIZATION_MPC_PLAN_WORKER_H_

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "optimization/gait/gait_nlp.h"

namespace t2m::optimization {

struct PlanResult {
  int64_t id = -1;
  GaitSolveResult solve;
};

class PlanWorker {
 public:
  // `scene` is shared with the controller; the solver starts warm from
  // `warm` (e.g. the open-loop gait's solution) when it is not empty.
  PlanWorker(const std::shared_ptr<const sim::Scene>& scene,
             const GaitSchedule& gait, const GaitNlpParams& params,
             const GaitWarmStart& warm);
  // Any planner (e.g. a RecedingGaitSolver on `scene`, which it must not
  // outlive: the worker keeps `scene` alive for it).
  PlanWorker(std::shared_ptr<const sim::Scene> scene,
             std::unique_ptr<GaitPlanner> planner);
  ~PlanWorker();  // finishes the solve in progress, then joins
  PlanWorker(const PlanWorker&) = delete;
  PlanWorker& operator=(const PlanWorker&) = delete;

  // Replaces any request that has not started; returns its id.
  int64_t Request(const GaitStart& start);
  // The result of request `id` if it has finished (with `wait`: once it
  // has); nullopt if it is still pending or was replaced.
  std::optional<PlanResult> Take(int64_t id, bool wait);

 private:
  void Run();

  std::shared_ptr<const sim::Scene> scene_;
  std::unique_ptr<GaitPlanner> solver_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<GaitStart> pending_;
  int64_t pending_id_ = -1, running_id_ = -1, next_id_ = 0;
  std::optional<PlanResult> done_;
  bool stop_ = false;
  std::thread thread_;  // last: starts after everything above exists
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_MPC_PLAN_WORKER_H_
