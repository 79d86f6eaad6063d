#include "rl/policy_controller.h"

#include <torch/torch.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "rl/checkpoint.h"
#include "sim/task/action_space.h"

namespace t2m::rl {

struct PolicyController::Impl {
  ActorCritic model{nullptr};
  Normalizers norms;
  std::vector<float> buffer;
  // A coupled-hand policy's 18 outputs → the env's 22 joint actions; any
  // other size (22, or a test task's) is passed through.
  std::optional<sim::ActionSpace> coupled;
};

PolicyController::PolicyController(const std::string& path,
                                   int expected_obs_dim)
    : impl_(std::make_unique<Impl>()) {
  CheckpointFile file = ReadCheckpointFile(path);
  const ActorCriticShape& shape = file.model->shape();
  if (expected_obs_dim > 0 && shape.obs_dim != expected_obs_dim)
    throw std::runtime_error("policy '" + path + "' expects observations of " +
                             std::to_string(shape.obs_dim) +
                             " values, the env gives " +
                             std::to_string(expected_obs_dim) +
                             " (different tactile encoder or taxel count?)");
  if (shape.action_dim == sim::kNumCoupledActions)
    impl_->coupled.emplace(sim::HandActuation::kCoupled);
  impl_->model = file.model;
  impl_->norms = std::move(file.norms);
  impl_->model->eval();
  impl_->buffer.resize(impl_->model->shape().obs_dim);
}

PolicyController::~PolicyController() = default;

int PolicyController::obs_dim() const { return impl_->model->shape().obs_dim; }

int PolicyController::action_dim() const {
  return impl_->model->shape().action_dim;
}

void PolicyController::ActBatch(const float* obs, int rows, float* actions) {
  const int n = obs_dim(), a = action_dim();
  std::vector<float> input(obs, obs + static_cast<size_t>(rows) * n);
  impl_->norms.obs.Normalize(input.data(), rows,
                             static_cast<float>(impl_->norms.obs_clip));
  torch::NoGradGuard no_grad;
  const torch::Tensor mean =
      impl_->model->Mean(torch::from_blob(input.data(), {rows, n}))
          .clamp(-1.0, 1.0)
          .contiguous();
  std::copy_n(mean.data_ptr<float>(), static_cast<size_t>(rows) * a, actions);
}

double PolicyController::obs_clip() const { return impl_->norms.obs_clip; }

void PolicyController::Act(const sim::ObservationLayout& layout,
                           const double* obs, double* action) {
  const int n = impl_->model->shape().obs_dim;
  if (layout.obs_dim != n)
    throw std::runtime_error(
        "observation size " + std::to_string(layout.obs_dim) +
        " does not match the policy's " + std::to_string(n));
  for (int i = 0; i < n; ++i) impl_->buffer[i] = static_cast<float>(obs[i]);
  impl_->norms.obs.Normalize(impl_->buffer.data(), 1,
                             static_cast<float>(impl_->norms.obs_clip));
  torch::NoGradGuard no_grad;
  const torch::Tensor input = torch::from_blob(impl_->buffer.data(), {1, n});
  const torch::Tensor mean = impl_->model->Mean(input).contiguous();
  const float* m = mean.data_ptr<float>();
  const int a = impl_->model->shape().action_dim;
  if (impl_->coupled)
    impl_->coupled->Expand(m, action);
  else
    std::copy_n(m, a, action);
  const int out = impl_->coupled ? sim::kNumHandJoints : a;
  for (int j = 0; j < out; ++j) action[j] = std::clamp(action[j], -1.0, 1.0);
}

}  // namespace t2m::rl
