# The robustness suite (`tac2motion eval --suite robustness`): each band is
# the controller's own env (a policy's training config) with these overrides,
# evaluated on 100 agents by default. "in_distribution" marks the bands
# inside the v1 task's training ranges (lid friction loss x0.9-1.5 of
# 0.02 N·m, damping 0.03, joint noise 0.02 rad, action noise 0.2); the rest
# are beyond them, toward the baseline code's cap and randomization (Lin et
# al., twisting-lids) and toward a real hand. A new band is one entry here.
# `--suite robustness` uses this file for v1 policies and bands_v2.yaml for
# the paper's task (task.version 2), whose training ranges are wider.
bands:
  - name: nominal
    description: the training randomization as it is
    in_distribution: true
  - name: lid friction x3
    description: hinge dry friction 0.06 N·m (training 0.018-0.03)
    set: [lid.friction_loss=0.06]
  - name: lid friction x5
    description: hinge dry friction 0.1 N·m, the baseline code's cap
    set: [lid.friction_loss=0.1]
  - name: lid damping x5
    description: hinge damping 0.15 N·m·s/rad (training 0.03)
    set: [lid.damping=0.15]
  - name: speed limit 3 rad/s
    description: the baseline code's cap joint velocity limit
    set: [lid.max_speed=3]
  - name: brake 0.3
    description: 0.3 N·m of extra hinge dry friction (the baseline code's brake read as a torque; as a 0.3 N pad force it is 0.003 N·m)
    set: [lid.brake_torque=0.3]
  - name: baseline cap
    description: friction 0.1, brake pad 0.003 N·m, 3 rad/s together (twisting-lids; the v2 task's cap)
    set: [lid.friction_loss=0.1, lid.brake_torque=0.003, lid.max_speed=3]
  - name: slippery contact
    description: pad-lid sliding friction 0.5 (training 1.0; MuJoCo uses the larger of the two geoms', so both change)
    set: [scene.fingertip_friction=0.5, lid.friction=0.5]
  - name: very slippery contact
    description: pad-lid sliding friction 0.3
    set: [scene.fingertip_friction=0.3, lid.friction=0.3]
  - name: soft actuators
    description: every actuator gain x0.8 (baseline P gain range 0.8-1.1)
    set: [hand.kp_scale=0.8]
  - name: stiff actuators
    description: every actuator gain x1.25
    set: [hand.kp_scale=1.25]
  - name: joint damping x2
    description: hand joint damping 0.1 N·m·s/rad (training 0.05)
    set: [hand.joint_damping=0.1]
  - name: weak actuators
    description: every actuator's force limit x0.5
    set: [hand.force_limit_scale=0.5]
  - name: heavy lid
    description: lid mass 0.06 kg (training 0.03)
    set: [lid.mass=0.06]
  - name: small lid
    description: radius 35 mm (training 40 mm)
    set: [lid.radius=0.035]
  - name: large lid
    description: radius 45 mm
    set: [lid.radius=0.045]
  - name: lid offset 1 cm
    description: bottle and lid moved up to ±1 cm in x and y per episode
    set: [randomization.lid_position=0.01]
  - name: joint noise 0.1 rad
    description: observed joint positions, per step (training 0.02)
    set: [randomization.joint_noise_std=0.1]
  - name: observation noise
    description: 0.005 on every observation value (the baseline code's)
    set: [randomization.observation_noise_std=0.005]
  - name: action latency 0.1
    description: 10% of steps apply the previous action (baseline code)
    set: [randomization.action_latency=0.1]
  - name: frame latency 0.1
    description: 10% of steps show the previous observation (baseline code)
    set: [randomization.frame_latency=0.1]
  - name: action drop 0.1
    description: 10% of actions lost, targets hold
    set: [randomization.action_drop=0.1]
  - name: baseline randomization
    description: the baseline code's ranges together (gains, damping, friction, mass, position, latency)
    set:
      - "randomization.actuator_kp=[0.8, 1.1]"
      - "randomization.joint_damping=[0.7, 1.2]"
      - "randomization.lid_sliding_friction=[0.75, 1.25]"
      - "randomization.lid_mass=[0.8, 1.2]"
      - randomization.lid_position=0.02
      - randomization.action_latency=0.1
      - randomization.frame_latency=0.1
      - randomization.observation_noise_std=0.005
