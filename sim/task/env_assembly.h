// The one place a lid-twisting env is put together from its parameters:
// the compiled scene, the tactile encoder the config names, the pre-grasp
// pose, and from them single envs and batches (lid variants included).
// Every command, hwsim, the evaluator and the trainer start here, so an env
// built anywhere is the env trained on.
#ifndef T2M_SIM_TASK_ENV_ASSEMBLY_H_
#define T2M_SIM_TASK_ENV_ASSEMBLY_H_

#include <cstdint>
#include <memory>

#include "sim/scene/scene.h"
#include "sim/sensing/tactile_encoder.h"
#include "sim/task/batched_env.h"
#include "sim/task/env_params.h"
#include "sim/task/lid_env.h"
#include "sim/task/observation_layout.h"

namespace t2m::sim {

class EnvAssembly {
 public:
  // Validates `params`, compiles the scene, makes the encoder
  // (params.tactile.encoder, through the encoder registry) and solves the
  // pre-grasp. Throws std::invalid_argument naming what is wrong.
  explicit EnvAssembly(const EnvParams& params);
  // As above with an encoder made elsewhere (e.g. one shared by commands
  // that evaluate several shapes); it must fit the config's taxels.
  EnvAssembly(const EnvParams& params,
              std::shared_ptr<const TactileEncoder> encoder);

  const EnvParams& params() const { return params_; }
  const Scene& scene() const { return *scene_; }
  const std::shared_ptr<const Scene>& shared_scene() const { return scene_; }
  const std::shared_ptr<const TactileEncoder>& encoder() const {
    return encoder_;
  }
  const JointValues& pregrasp() const { return pregrasp_; }
  // The actor/critic layout of every env this assembly makes.
  const ObservationLayout& layout() const { return layout_; }

  // One env; `workspace` may be shared by envs stepped on the same thread.
  std::unique_ptr<LidEnv> MakeEnv(
      std::shared_ptr<mjModel> workspace = nullptr) const;
  // N envs on a thread pool, drawing the config's lid variants.
  std::unique_ptr<BatchedEnv> MakeBatch(int num_envs, int num_threads,
                                        uint64_t seed) const;

 private:
  EnvParams params_;
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const TactileEncoder> encoder_;
  JointValues pregrasp_{};
  ObservationLayout layout_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ENV_ASSEMBLY_H_
