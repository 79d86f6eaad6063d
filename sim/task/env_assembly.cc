#include "sim/task/env_assembly.h"

#include <stdexcept>

#include "common/memory_check.h"
#include "common/request_limits.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/lid_variants.h"

namespace t2m::sim {

EnvAssembly::EnvAssembly(const EnvParams& params)
    : EnvAssembly(params, MakeTactileEncoder(params.tactile.encoder,
                                             params.scene.taxels_per_finger)) {}

EnvAssembly::EnvAssembly(const EnvParams& params,
                         std::shared_ptr<const TactileEncoder> encoder)
    : params_(params), encoder_(std::move(encoder)) {
  params_.Validate();
  if (!encoder_) throw std::invalid_argument("EnvAssembly needs an encoder");
  scene_ = std::make_shared<const Scene>(params_.scene);
  pregrasp_ = LidEnv::PregraspPose(*scene_, params_);
  layout_ = ObservationLayout::Make(
      encoder_->dim(), params_.scene.taxels_per_finger,
      static_cast<int>(scene_->index().guide_site.size()));
}

std::unique_ptr<LidEnv> EnvAssembly::MakeEnv(
    std::shared_ptr<mjModel> workspace) const {
  return std::make_unique<LidEnv>(*scene_, params_, encoder_, pregrasp_,
                                  std::move(workspace));
}

std::unique_ptr<BatchedEnv> EnvAssembly::MakeBatch(int num_envs,
                                                   int num_threads,
                                                   uint64_t seed) const {
  // Every batch, whoever asks for it (train, env rollout, the Python API),
  // passes the same free-memory check before allocating.
  common::RequireCount(num_envs, 1, common::kMaxEnvs, "num_envs");
  common::RequireCount(num_threads, 1, common::kMaxThreads, "num_threads");
  const size_t variants = LidVariants(params_).size();
  common::RequireMemory(
      double(num_envs) * double(variants) * common::kBytesPerEnv,
      std::to_string(num_envs) + " envs" +
          (variants > 1 ? " x " + std::to_string(variants) + " lid variants"
                        : std::string()));
  return std::make_unique<BatchedEnv>(scene_, params_, num_envs, num_threads,
                                      seed, encoder_);
}

}  // namespace t2m::sim
