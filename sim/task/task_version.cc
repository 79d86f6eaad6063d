#include "sim/task/task_version.h"

#include <stdexcept>

namespace t2m::sim {
namespace {

// The baseline code is ToruOwO/twisting-lids: its task config
// (minimal_stable_PPO/configs/task/DualURBottle.yaml), randomizer
// (isaacgymenvs/tasks/randomizer/twist.py) and env (dual_ur_bottle.py).
// docs/paper_readings.md says how each value was read.
const std::vector<TaskDefault> kVersion2 = {
    {"control.policy_rate", "10",
     "controlFrequencyInv 6 on the 1/60 s sim; the paper's robot: 10 Hz"},
    {"control.max_episode_steps", "200",
     "20 s (v1: 16.7 s); the baseline's 500 steps (50 s) cut for 2 cores"},
    {"lid.friction_loss", "0.1", "init_setup.obj_dof_friction 0.1"},
    {"randomization.lid_friction_min", "0.8", "object_dof_friction_lower"},
    {"randomization.lid_friction_max", "1.2", "object_dof_friction_upper"},
    {"lid.brake_torque", "0.003",
     "brake_torque -0.3: 0.3 N on a 2x2 cm pad (prismatic brake_joint), "
     "friction 1.25 at its 7.7 mm mean radius"},
    {"lid.max_speed", "3", "the cap joint's velocity limit, 3 rad/s"},
    {"randomization.actuator_kp", "[0.8, 1.1]", "p_gain_lower/upper"},
    {"randomization.joint_damping", "[0.7, 1.2]", "d_gain_lower/upper"},
    {"randomization.lid_sliding_friction", "[0.75, 1.25]",
     "friction_randomization_lower/upper (the object's)"},
    {"randomization.fingertip_friction", "[0.75, 1.25]",
     "the same range: MuJoCo takes the larger of the two frictions"},
    {"randomization.lid_mass", "[0.8, 1.2]", "mass_randomization_lower/upper"},
    {"randomization.lid_position", "0.01",
     "object_init_pos_noise 0.02 (Gaussian) halved: our pre-grasp is fixed "
     "to the nominal lid"},
    {"randomization.joint_noise_std", "0.4",
     "dofpos_noise_scale 0.4: rad on the raw joint positions, per step"},
    {"randomization.action_latency", "0.1", "action_latency_prob"},
    {"randomization.frame_latency", "0.1", "frame_latency_prob"},
    {"init.joint_range", "0.05", "hand_init_qpos_noise_scale 0.05"},
    {"tactile.observation", "contact",
     "the paper's cd is zero beyond eps; no contact sensor sees farther"},
};

}  // namespace

const std::vector<TaskDefault>& TaskVersionDefaults(int version) {
  static const std::vector<TaskDefault> kVersion1;
  if (version == 1) return kVersion1;
  if (version == 2) return kVersion2;
  throw std::invalid_argument("task.version " + std::to_string(version) +
                              ": expected 1 (the v1 task) or 2 (the paper's)");
}

std::string TaskVersionReference() {
  std::string out =
      "## Task versions\n\n"
      "`task.version: 2` (the paper's task) starts from these values instead "
      "of the defaults above; a config's own keys apply over them. A config "
      "without `task.version` is v1, the task of every policy trained before "
      "2026-12-19.\n\n"
      "| key | v2 value | source |\n|---|---|---|\n";
  for (const TaskDefault& d : TaskVersionDefaults(2))
    out += "| `" + d.key + "` | " + d.value + " | " + d.source + " |\n";
  return out;
}

}  // namespace t2m::sim
