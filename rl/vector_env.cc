#include "rl/vector_env.h"

#include "sim/eval/rotation_metrics.h"

namespace t2m::rl {

void BatchedLidEnv::StepMetrics(
    std::vector<std::pair<std::string, double>>& out) const {
  const auto& b = batch_->buffers();
  const int n = batch_->size();
  double lid = 0;
  for (int i = 0; i < n; ++i) lid += b.lid_delta[i];
  out.emplace_back("rs", lid / n);
  for (int t = 0; t < sim::kNumRewardTerms; ++t) {
    double sum = 0;
    for (int i = 0; i < n; ++i)
      sum += b.reward_terms[i * sim::kNumRewardTerms + t];
    out.emplace_back(std::string("r_") + sim::RewardTermName(t), sum / n);
  }
  // Finished episodes: success as the evaluator's SR, a full revolution
  // within the shape's time limit.
  double done = 0, success = 0;
  for (int i = 0; i < n; ++i) {
    if (b.terminated[i] || b.truncated[i]) {
      done += 1;
      const double limit =
          sim::SuccessTimeLimit(batch_->env(i).params().scene.lid.shape);
      const double t = batch_->finished_metrics(i).first_revolution_time;
      success += sim::RevolvedWithinLimit(t, limit) ? 1 : 0;
    }
  }
  out.emplace_back("episodes_done", done);
  out.emplace_back("episodes_revolved", success);
}

}  // namespace t2m::rl
