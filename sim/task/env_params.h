// Parameters of the lid-twisting environment (method.md, "Control",
// "Rewards", "Termination", "Domain randomization"). Units in comments.
#ifndef T2M_SIM_TASK_ENV_PARAMS_H_
#define T2M_SIM_TASK_ENV_PARAMS_H_

#include <array>
#include <string>
#include <vector>

#include "common/math_constants.h"
#include "sim/scene/scene_params.h"
#include "sim/sensing/fingertip_pressure.h"
#include "sim/task/virtual_torque.h"

namespace t2m::sim {

enum class RewardVariant { kTac2Motion, kCprRr, kCrrRr, kBaseline };
std::string RewardVariantName(RewardVariant v);
RewardVariant ParseRewardVariant(const std::string& name);

struct ControlParams {
  // Physics steps per joint-loop tick (1/120 s each: a 60 Hz tick). With
  // policy_rate 0 a policy step is one tick (60 Hz, the v1 task).
  int substeps = 2;
  // Hz at which the policy acts; 0 = every tick. The paper's robot and the
  // baseline code's sim act at 10 Hz: 6 ticks per policy step, the target
  // held between them while the joint loop (joint_ema) tracks it.
  double policy_rate = 0;
  double joint_ema = 1.0;  // per tick, on the held target (1 = none)
  // The real hand's joint speed limits (Shadow's URDF: 2 rad/s on finger
  // J1-J4, LFJ5, THJ2; 4 rad/s on THJ5/4/3/1) in the joint loop: what the
  // hand cannot do is bounded, the action keeps its authority. Off in
  // v1-v3 (the paper's simulation ignores them).
  bool joint_speed_limit = false;
  double ema = 0.75;          // η: ā_t = η·a_t + (1−η)·ā_{t−1}
  double action_scale = 0.1;  // rad per unit action
  double action_clip = 1.0;
  // s: the episode's timeout (truncation), in seconds so that a change of
  // policy_rate keeps the episode as long (1000 steps at 60 Hz by default).
  double episode_seconds = 1000.0 / 60.0;
};

// λ weights (paper appendix) for the Tac2Motion variants, and the
// baseline's weights (Lin et al., baseline code). Each term's unweighted
// value is defined in reward_terms.h.
struct RewardWeights {
  RewardVariant variant = RewardVariant::kTac2Motion;
  double contact_pressure = 8.0;  // λ_cpr
  double contact_release = 2.0;   // λ_crr
  double rotation = 850.0;        // λ_rr
  double angle = 20.0;            // λ_angle
  double action = 0.001;          // λ_action
  double work = 1.0;              // λ_work
  double gaiting = 8.0;           // λ_gaiting
  // Baseline: twist 500·clamp(Δq, ±0.02) carries its own scale.
  double baseline_twist = 1.0;
  double baseline_distance = 2.5;  // fingertip-to-guide term
  double baseline_pose = 20.0;     // lid-axis pose penalty
  double baseline_action = 0.001;  // −Σa²
  double baseline_work = 1.0;      // −Σ|τ·q̇|·dt
};

struct RandomizationParams {
  bool action_noise = true;
  double action_noise_std = 0.2;  // on the normalized action
  bool joint_noise = true;
  // rad on the observed joint positions. The paper's 0.4 has no unit; as
  // radians it would swamp joint ranges of ~1.5 rad, so the default is 0.02
  // (configurable; docs/paper_readings.md says what each task uses).
  double joint_noise_std = 0.02;
  bool lid_friction = true;
  double lid_friction_min = 0.9;  // scale on the nominal lid friction loss
  double lid_friction_max = 1.5;
  // The lid drawn per episode, for one policy on every lid (issue 19): a
  // shape from `lid_shapes` (empty: lid.shape only) and, with `lid_radius`,
  // a radius from an evenly spaced grid in [min, max] (one scene per grid
  // point, built once). Evaluation always uses the lid it is given.
  std::vector<LidShape> lid_shapes;
  bool lid_radius = false;
  double lid_radius_min = 0.035;   // m
  double lid_radius_max = 0.0425;  // m
  int lid_radius_count = 4;        // grid points
  bool LidVaries() const { return !lid_shapes.empty() || lid_radius; }

  // Per-episode scales on the hand's and the lid's physics, uniform in
  // [lo, hi]; [1, 1] is off (nothing drawn). The baseline code's ranges
  // (Lin et al., twisting-lids randomizer): P gain 0.8-1.1, D gain 0.7-1.2,
  // object friction 0.75-1.25, mass 0.8-1.2 (sim/task/episode_dynamics.h).
  std::array<double, 2> actuator_kp{1, 1};         // position-actuator gain
  std::array<double, 2> joint_damping{1, 1};       // hand joint damping
  std::array<double, 2> joint_friction{1, 1};      // hand joint dry friction
  std::array<double, 2> fingertip_friction{1, 1};  // distal pads' sliding
  std::array<double, 2> lid_sliding_friction{1, 1};
  std::array<double, 2> lid_mass{1, 1};
  double lid_position = 0;  // m, uniform ± offset of bottle and lid in x, y
  // Per step, 0 = off: Gaussian noise on every actor observation value, and
  // the probabilities that a step applies the previous step's action
  // (action latency), that the actor sees the previous observation (frame
  // latency), and that a step's action is lost so the targets hold.
  double observation_noise_std = 0;
  double action_latency = 0;
  double frame_latency = 0;
  double action_drop = 0;
  bool DynamicsVary() const;
  bool ObservationDelayedOrNoisy() const {
    return observation_noise_std > 0 || frame_latency > 0;
  }
};

struct InitParams {
  double pregrasp_standoff = 0.006;  // m, pads hover this far outside the rim
  double joint_range = 0.03;         // rad, uniform ± noise on the pre-grasp
  double lid_angle_range = common::kPi;  // rad, uniform ± initial angle
};

// What the actor's tactile encoder is given. `distance`: every taxel's
// distance to the nearest guide (the v1 task's input: a learned encoder sees
// min(d, 3 cm), the pooled one min d, so the actor perceives the guides up to
// 3 cm away without touching them). `contact`: distances clamped to ε, so
// a taxel farther than ε reads exactly as "no contact" (the paper's cd is
// zero beyond ε; no contact sensor sees farther). Rewards and the critic's
// privileged state keep the true distances either way. `pressure`: one
// reading per fingertip from the pad's contact normal force, as the real
// hand's PST sensors give (sim/sensing/fingertip_pressure.h; the encoder
// must be "pressure"); rewards and critic keep the taxel geometry.
enum class TactileObservation { kDistance, kContact, kPressure };
const char* TactileObservationName(TactileObservation observation);

struct TactileParams {
  double epsilon = 0.005;          // m, contact threshold ε
  std::string encoder = "pooled";  // "pooled" | "identity" | "pressure" | *.pt
  TactileObservation observation = TactileObservation::kDistance;
  PressureSensorParams pressure;  // tactile.observation: pressure
};

struct EnvParams {
  // Which task's defaults these are (sim/task/task_version.h): 1 = the v1
  // task of every policy trained before 2026-12-19, 2 = the paper's.
  int task_version = 1;
  SceneParams scene;
  ControlParams control;
  RewardWeights reward;
  RandomizationParams randomization;
  InitParams init;
  TactileParams tactile;
  // The paper's virtual torque from soft-finger patch contact
  // (`virtual_torque: auto|on|off`; auto is on for the Tac2Motion variants).
  VirtualTorqueParams virtual_torque;
  double termination_distance = 0.06;  // m, ρ

  void Validate() const;
  bool VirtualTorqueEnabled() const {
    return virtual_torque.mode == VirtualTorqueMode::kOn ||
           (virtual_torque.mode == VirtualTorqueMode::kAuto &&
            reward.variant != RewardVariant::kBaseline);
  }
  // Joint-loop ticks per policy step (1 unless control.policy_rate is set).
  int TicksPerPolicyStep() const;
  // s per policy step (physics timestep × substeps × ticks; 1/60 by default).
  double PolicyDt() const {
    return scene.timestep * control.substeps * TicksPerPolicyStep();
  }
  // Hz: the policy's rate, 1 / PolicyDt() (the one conversion).
  double PolicyRate() const { return 1.0 / PolicyDt(); }
  // Hz: the joint loop's tick rate, 1 / (scene.timestep × control.substeps);
  // hwsim's hand loop runs at it (sim/task/hand_plant.h).
  double JointLoopRate() const {
    return 1.0 / (scene.timestep * control.substeps);
  }
  // Policy steps in `seconds` at this rate (at least 1, saturating).
  int StepsIn(double seconds) const;
  // The episode's timeout in policy steps: StepsIn(episode_seconds).
  int MaxEpisodeSteps() const { return StepsIn(control.episode_seconds); }
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ENV_PARAMS_H_
