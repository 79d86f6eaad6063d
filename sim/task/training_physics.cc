#include "sim/task/training_physics.h"

#include <cstdio>
#include <random>
#include <stdexcept>

namespace t2m::sim {

std::string TrainingPhysics::Describe() const {
  const EpisodeScales& s = scales;
  char text[320];
  std::snprintf(text, sizeof(text),
                "lid friction loss x%.3f, actuator kp x%.3f, joint damping "
                "x%.3f, joint friction x%.3f, fingertip friction x%.3f, lid "
                "sliding friction x%.3f, lid mass x%.3f, lid offset "
                "(%+.1f, %+.1f) mm",
                lid_friction_loss, s.actuator_kp, s.joint_damping,
                s.joint_friction, s.fingertip_friction, s.lid_sliding_friction,
                s.lid_mass, 1e3 * s.lid_offset[0], 1e3 * s.lid_offset[1]);
  return text;
}

bool RandomizesPhysics(const RandomizationParams& params) {
  const bool friction = params.lid_friction && (params.lid_friction_min != 1 ||
                                                params.lid_friction_max != 1);
  return friction || params.DynamicsVary();
}

TrainingPhysics DrawTrainingPhysics(const Scene& scene,
                                    const RandomizationParams& params,
                                    uint64_t seed, mjModel* workspace) {
  if (!RandomizesPhysics(params))
    throw std::invalid_argument(
        "training physics: the env randomizes no physics (randomization.*), "
        "so a randomized reality would be the nominal one");
  std::mt19937_64 rng(seed);
  TrainingPhysics drawn;
  // The same distributions as the env's (not its stream: the env also
  // draws the start angle between the two).
  drawn.lid_friction_loss = DrawLidFrictionScale(params, rng);
  EpisodeDynamics dynamics(scene, params);
  dynamics.Draw(rng);
  dynamics.Apply(workspace);
  if (dynamics.active()) drawn.scales = dynamics.scales();
  ApplyLidFrictionScale(scene, drawn.lid_friction_loss, workspace);
  return drawn;
}

}  // namespace t2m::sim
