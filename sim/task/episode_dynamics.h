// The per-episode physics an env draws (RandomizationParams: actuator gain,
// joint damping and friction, fingertip and lid friction, lid mass, bottle
// and lid position) and writes into its workspace model before it steps.
// The nominal values come from the scene's model, so the writes are
// absolute: an env that shares a workspace with others (one per thread)
// always steps with its own episode's physics.
#ifndef T2M_SIM_TASK_EPISODE_DYNAMICS_H_
#define T2M_SIM_TASK_EPISODE_DYNAMICS_H_

#include <mujoco/mujoco.h>

#include <array>
#include <random>

#include "sim/scene/scene.h"
#include "sim/task/env_params.h"

namespace t2m::sim {

struct EpisodeScales {
  double actuator_kp = 1, joint_damping = 1, joint_friction = 1;
  double fingertip_friction = 1, lid_sliding_friction = 1, lid_mass = 1;
  std::array<double, 2> lid_offset{0, 0};  // m, x and y
};

class EpisodeDynamics {
 public:
  EpisodeDynamics(const Scene& scene, const RandomizationParams& params);

  // Whether any scale or offset is randomized (else Draw and Apply do
  // nothing and draw no random numbers: the v1 task's streams are kept).
  bool active() const { return active_; }
  // New episode: one uniform draw per randomized quantity, in a fixed order.
  void Draw(std::mt19937_64& rng);
  // This episode's values into `workspace` (a copy of the scene's model).
  void Apply(mjModel* workspace) const;
  const EpisodeScales& scales() const { return scales_; }

 private:
  const Scene& scene_;
  RandomizationParams params_;
  bool active_ = false;
  int bottle_geom_ = -1;
  EpisodeScales scales_;
};

// The lid hinge's friction-loss scale (randomization.lid_friction): one
// uniform draw when enabled, else 1 with no draw. The env and hwsim's
// trained reality both draw and write it through these two.
double DrawLidFrictionScale(const RandomizationParams& params,
                            std::mt19937_64& rng);
void ApplyLidFrictionScale(const Scene& scene, double scale,
                           mjModel* workspace);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_EPISODE_DYNAMICS_H_
