# Task v2, "the robot-rate task": the paper's task as the baseline code it
# builds on has it (Lin et al., ToruOwO/twisting-lids: its task config
# minimal_stable_PPO/configs/task/DualURBottle.yaml, randomizer
# isaacgymenvs/tasks/randomizer/twist.py, env dual_ur_bottle.py), with its
# 10 Hz policy (the paper's real robot's rate). docs/paper_readings.md says
# how each value was read. Values apply over v1's defaults (EnvParams{}).
version: 2
name: robot-rate (10 Hz, the baseline code's randomization)
base: 1
defaults:
  - key: control.policy_rate
    value: "10"
    source: "controlFrequencyInv 6 on the 1/60 s sim; the paper's robot: 10 Hz"
  - key: control.episode_seconds
    value: "20"
    source: "20 s (v1: 16.7 s); the baseline's 500 steps (50 s) cut for 2 cores"
  - key: lid.friction_loss
    value: "0.1"
    source: "init_setup.obj_dof_friction 0.1"
  - key: randomization.lid_friction_min
    value: "0.8"
    source: "object_dof_friction_lower"
  - key: randomization.lid_friction_max
    value: "1.2"
    source: "object_dof_friction_upper"
  - key: lid.brake_torque
    value: "0.003"
    source: "brake_torque -0.3: 0.3 N on a 2x2 cm pad (prismatic brake_joint), friction 1.25 at its 7.7 mm mean radius"
  - key: lid.max_speed
    value: "3"
    source: "the cap joint's velocity limit, 3 rad/s"
  - key: randomization.actuator_kp
    value: "[0.8, 1.1]"
    source: "p_gain_lower/upper"
  - key: randomization.joint_damping
    value: "[0.7, 1.2]"
    source: "d_gain_lower/upper"
  - key: randomization.lid_sliding_friction
    value: "[0.75, 1.25]"
    source: "friction_randomization_lower/upper (the object's)"
  - key: randomization.fingertip_friction
    value: "[0.75, 1.25]"
    source: "the same range: MuJoCo takes the larger of the two frictions"
  - key: randomization.lid_mass
    value: "[0.8, 1.2]"
    source: "mass_randomization_lower/upper"
  - key: randomization.lid_position
    value: "0.01"
    source: "object_init_pos_noise 0.02 (Gaussian) halved: our pre-grasp is fixed to the nominal lid"
  - key: randomization.joint_noise_std
    value: "0.4"
    source: "dofpos_noise_scale 0.4: rad on the raw joint positions, per step"
  - key: randomization.action_latency
    value: "0.1"
    source: "action_latency_prob"
  - key: randomization.frame_latency
    value: "0.1"
    source: "frame_latency_prob"
  - key: init.joint_range
    value: "0.05"
    source: "hand_init_qpos_noise_scale 0.05"
  - key: tactile.observation
    value: "contact"
    source: "the paper's cd is zero beyond eps; no contact sensor sees farther"
