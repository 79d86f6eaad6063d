// Where each part of the actor observation o_t = [q, q̇, q^d_{t−1}, z_t, p]
// and of the critic state lives. The env returns raw values; normalization
// belongs to the trainer.
#ifndef T2M_SIM_TASK_OBSERVATION_LAYOUT_H_
#define T2M_SIM_TASK_OBSERVATION_LAYOUT_H_

#include <string>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

struct Slice {
  int offset = 0;
  int size = 0;
};

struct ObservationLayout {
  // Actor.
  Slice joint_position, joint_velocity, previous_target, tactile, lid_center;
  int obs_dim = 0;
  // Critic: the noise-free actor observation, then privileged values.
  Slice lid_angle, lid_velocity, friction_scale, tip_position, taxel_distance,
      guide_position, grasp_quality;
  int state_dim = 0;

  static ObservationLayout Make(int tactile_dim, int taxels_per_finger,
                                int num_guides);
  std::string Describe() const;  // one "name[offset:size]" per part
};

// What the actor observes, from wherever it is measured (the env's mjData or
// a real hand's messages): each pointer holds the slice's values.
struct ActorInputs {
  const double* joint_position = nullptr;   // 22, rad
  const double* joint_velocity = nullptr;   // 22, rad/s
  const double* previous_target = nullptr;  // 22, rad
  const double* tactile = nullptr;          // the encoder's embedding
  const double* lid_center = nullptr;       // 3, m
};

// The one place the actor observation is assembled (env and deploy node).
void WriteActorObservation(const ObservationLayout& layout,
                           const ActorInputs& in, double* out);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_OBSERVATION_LAYOUT_H_
