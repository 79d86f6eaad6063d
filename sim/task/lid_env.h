// One lid-twisting environment: an mjData, the action filter, tactile
// sensing, rewards, termination and episode metrics. Step() does not
// allocate. Not thread-safe.
//
// Physics runs on a "workspace" mjModel copy: before it steps, an env writes
// its own randomized lid friction into it. Envs that are always stepped by
// the same thread may share one workspace (the batched env gives one per
// chunk), which keeps one model per core in cache instead of one per env.
#ifndef T2M_SIM_TASK_LID_ENV_H_
#define T2M_SIM_TASK_LID_ENV_H_

#include <array>
#include <memory>
#include <random>
#include <vector>

#include "sim/scene/scene.h"
#include "sim/sensing/tactile.h"
#include "sim/sensing/tactile_encoder.h"
#include "sim/task/action_pipeline.h"
#include "sim/task/env_params.h"
#include "sim/task/episode_dynamics.h"
#include "sim/task/hand_plant.h"
#include "sim/task/observation_layout.h"
#include "sim/task/reward.h"
#include "sim/task/virtual_torque.h"

namespace t2m::sim {

struct EpisodeMetrics {
  int steps = 0;
  double lid_rotation = 0;            // rad, cumulative Σ Δq_lid
  double first_revolution_time = -1;  // s, when rotation first reached 2π
  double return_sum = 0;
};

struct StepResult {
  RewardBreakdown reward;
  double lid_delta = 0;        // rad, this step's Δq_lid
  bool terminated = false;     // failure: fingertips farther than ρ
  bool truncated = false;      // timeout at control.episode_seconds
  bool physics_reset = false;  // NaN or instability: env was reset
  double virtual_torque = 0;   // N·m, mean over the substeps (0 when off)
};

// What a controller knows of the system when it plans from a measurement:
// the hand's joints, the lid's hinge and the action pipeline it drives (the
// filter's targets and ā, the joint loop's command). The rest (contact
// forces, the soft finger's bristles) starts from rest.
struct MeasuredState {
  JointValues joint_position{};   // rad
  JointValues joint_velocity{};   // rad/s
  JointValues target{};           // rad, the filter's held targets
  JointValues smoothed_action{};  // ā, the filter's EMA state
  JointValues command{};          // rad, the joint loop's last command
  double lid_angle = 0;           // rad
  double lid_velocity = 0;        // rad/s
};

class LidEnv {
 public:
  // `scene` must outlive the env; the pre-grasp pose is computed here.
  LidEnv(const Scene& scene, const EnvParams& params,
         std::shared_ptr<const TactileEncoder> encoder);
  // As above, with a pre-grasp pose computed elsewhere (shared by a batch)
  // and optionally a workspace model shared with envs on the same thread.
  LidEnv(const Scene& scene, const EnvParams& params,
         std::shared_ptr<const TactileEncoder> encoder,
         const JointValues& pregrasp,
         std::shared_ptr<mjModel> workspace = nullptr);

  // Starts an episode from a seed; deterministic given the seed.
  void Reset(uint64_t seed);
  // Puts the env in `state` (the episode's draws kept, metrics cleared), so
  // that a planner can roll out from what it measured. Does not allocate.
  void SetMeasuredState(const MeasuredState& state);
  // The state as a planner would measure it without noise (its inverse).
  MeasuredState CurrentState() const;
  // Applies one policy step (22 joint actions in [-1,1]; a coupled hand's
  // J0 follows the sum of its J1 and J2 targets); read the new
  // observation with ObservationDouble or WriteObservationAndState.
  StepResult Step(const double* action);

  // The actor observation (layout().obs_dim values) and the critic state
  // (layout().state_dim; it begins with the noise-free observation).
  void WriteObservationAndState(float* obs, float* state) const;
  void ObservationDouble(double* out) const;

  const ObservationLayout& layout() const { return layout_; }
  const EpisodeMetrics& metrics() const { return metrics_; }
  const TactileReadings& tactile() const { return tactile_; }
  // What the actor's encoder is given (tactile.observation: contact clamps
  // the distances to ε; pressure adds the fingertip pressure readings).
  const TactileReadings& actor_tactile() const {
    return params_.tactile.observation == TactileObservation::kDistance
               ? tactile_
               : actor_tactile_;
  }
  // Per fingertip, the pad's contact normal force (N) of the last physics
  // step; measured only for tactile.observation: pressure (0 otherwise).
  const std::array<double, kNumFingers>& pad_force() const {
    return pad_force_;
  }
  // The workspace model (its lid friction is this env's only while it steps).
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return plant_.data(); }
  // For fault injection in tests and tools (e.g. forcing a blow-up).
  mjData* mutable_data() { return plant_.data(); }
  const Scene& scene() const { return scene_; }
  const EnvParams& params() const { return params_; }
  const JointValues& targets() const { return actions_.targets(); }
  const JointValues& pregrasp() const { return pregrasp_; }
  double friction_scale() const { return friction_scale_; }
  // The soft-finger coupling, or null when the virtual torque is off.
  const VirtualTorque* virtual_torque() const {
    return plant_.virtual_torque();
  }
  // The joint loop and physics this env steps (hwsim steps the same class).
  const HandPlant& plant() const { return plant_; }
  double lid_start_angle() const { return lid_start_angle_; }
  // Why the last physics reset happened (null before any): for the log.
  const char* last_physics_failure() const { return last_physics_failure_; }

  static JointValues PregraspPose(const Scene& scene, const EnvParams& p);

 private:
  void WritePrivileged(float* state) const;  // state beyond the observation
  // This env's lid friction and spring reference into the workspace model.
  void ApplyLidParams();
  // Tactile, tip positions, observation noise (the kinematics are current).
  void Sense();
  // pad_force_ from the current contacts (tactile.observation: pressure).
  void MeasurePadForces();
  // The actor observation from the current state (no latency, no noise).
  void ComposeObservation(double* out) const;
  double Gaussian() { return normal_(rng_); }
  double Uniform() {
    return std::uniform_real_distribution<double>(0, 1)(rng_);
  }

  const Scene& scene_;
  EnvParams params_;
  std::shared_ptr<const TactileEncoder> encoder_;
  std::shared_ptr<mjModel> model_;
  HandPlant plant_;  // joint loop, physics, virtual torque (owns the mjData)
  const char* last_physics_failure_ = nullptr;
  ObservationLayout layout_;
  JointValues pregrasp_{};

  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double friction_scale_ = 1;
  double lid_start_angle_ = 0;  // rad, also the spring's rest angle
  ActionPipeline actions_;      // noise, latency, drops, then the filter
  JointValues joint_before_{};
  JointValues joint_delta_{}, torque_{}, joint_vel_{};
  JointValues measured_q_{};
  FingerPoints tip_position_{}, tip_previous_{}, tip_velocity_{};
  TactileReadings tactile_;
  TactileReadings actor_tactile_;  // the actor's view (see actor_tactile())
  std::array<double, kNumFingers> pad_force_{};  // N, for pressure sensing
  std::array<bool, kNumFingers> was_in_contact_{};
  std::vector<double> tactile_embedding_;
  EpisodeMetrics metrics_;
  EpisodeDynamics dynamics_;  // per-episode gains, frictions, mass, offset
  // Latency and drops (randomization.action_latency, frame_latency, ...).
  bool have_frame_ = false;
  std::vector<double> fresh_obs_, shown_obs_;
  // The variant's reward reads the pads' guide distances (the baseline's).
  bool needs_guide_distances_ = false;
  int max_episode_steps_ = 1;  // control.episode_seconds in policy steps
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_LID_ENV_H_
