#include "optimization/mpc/plan_worker.h"

#include <spdlog/spdlog.h>

namespace t2m::optimization {

namespace {
std::unique_ptr<GaitPlanner> WarmSolver(const sim::Scene& scene,
                                        const GaitSchedule& gait,
                                        const GaitNlpParams& params,
                                        const GaitWarmStart& warm) {
  auto solver = std::make_unique<GaitSolver>(scene, gait, params);
  solver->WarmStartFrom(warm);
  return solver;
}
}  // namespace

PlanWorker::PlanWorker(const std::shared_ptr<const sim::Scene>& scene,
                       const GaitSchedule& gait, const GaitNlpParams& params,
                       const GaitWarmStart& warm)
    : PlanWorker(scene, WarmSolver(*scene, gait, params, warm)) {}

PlanWorker::PlanWorker(std::shared_ptr<const sim::Scene> scene,
                       std::unique_ptr<GaitPlanner> planner)
    : scene_(std::move(scene)),
      solver_(std::move(planner)),
      thread_([this] { Run(); }) {}

PlanWorker::~PlanWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    pending_.reset();
  }
  changed_.notify_all();
  thread_.join();
}

int64_t PlanWorker::Request(const GaitStart& start) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_ = start;
  pending_id_ = next_id_++;
  changed_.notify_all();
  return pending_id_;
}

std::optional<PlanResult> PlanWorker::Take(int64_t id, bool wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto finished = [&] { return done_ && done_->id == id; };
  auto alive = [&] { return id == pending_id_ || id == running_id_; };
  if (wait) changed_.wait(lock, [&] { return finished() || !alive(); });
  if (!finished()) return std::nullopt;
  std::optional<PlanResult> out = std::move(done_);
  done_.reset();
  return out;
}

void PlanWorker::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stop_ || pending_.has_value(); });
    if (stop_) return;
    const GaitStart start = *pending_;
    running_id_ = pending_id_;
    pending_.reset();
    pending_id_ = -1;
    lock.unlock();
    PlanResult result;
    result.id = running_id_;
    try {
      result.solve = solver_->Solve(start);
    } catch (const std::exception& e) {  // never out of the thread
      result.solve.status = SolveStatus::kFailed;
      result.solve.solver_message = e.what();
    }
    lock.lock();
    done_ = std::move(result);
    running_id_ = -1;
    changed_.notify_all();
  }
}

}  // namespace t2m::optimization
