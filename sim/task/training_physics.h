// One episode of the training distribution's physics for a process that
// steps a scene without an env: hwsim's `randomize: true` realities, so that
// a policy can be measured over DDS on the physics it trained on (the
// nominal reality is the unrandomized scene, easier than training). It draws
// what the env draws per episode: the lid's friction-loss scale
// (randomization.lid_friction) and EpisodeDynamics' scales. Observation and
// action noise are the env's, not the hand's, and are not drawn here.
#ifndef T2M_SIM_TASK_TRAINING_PHYSICS_H_
#define T2M_SIM_TASK_TRAINING_PHYSICS_H_

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>

#include "sim/scene/scene.h"
#include "sim/task/env_params.h"
#include "sim/task/episode_dynamics.h"

namespace t2m::sim {

struct TrainingPhysics {
  double lid_friction_loss = 1;  // scale on the lid hinge's friction loss
  EpisodeScales scales;          // 1 (and offsets 0) where not randomized
  // One line: every scale and the lid offset (mm), for hwsim's summary.
  std::string Describe() const;
};

// Whether `params` randomizes any physics that DrawTrainingPhysics draws.
bool RandomizesPhysics(const RandomizationParams& params);

// Draws one episode from `seed` and writes it into `workspace`, a copy of
// `scene`'s model (call mj_forward after: the lid may move). Throws
// std::invalid_argument if `params` randomizes no physics (nothing would
// differ from the nominal scene).
TrainingPhysics DrawTrainingPhysics(const Scene& scene,
                                    const RandomizationParams& params,
                                    uint64_t seed, mjModel* workspace);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_TRAINING_PHYSICS_H_
