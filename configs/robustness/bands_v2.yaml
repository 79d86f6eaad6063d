# The robustness suite for the paper's task (task.version 2; `eval --suite
# robustness` picks this file for a v2 policy). Each band is the policy's own
# env with these overrides. The v2 training ranges (sim/task/task_version.cc):
# hinge friction 0.1 N·m x0.8-1.2 + brake pad 0.003, 3 rad/s limit, gains
# x0.8-1.1, damping x0.7-1.2, sliding friction x0.75-1.25, lid mass
# x0.8-1.2, lid offset ±1 cm, joint noise 0.4 rad, latencies 0.1. "in
# distribution" bands stay inside them; the rest go beyond, toward a harder
# lid and a real hand.
bands:
  - name: nominal
    description: the training randomization as it is
    in_distribution: true
  - name: no randomization
    description: the nominal lid and hand, no noise or latency (the same physics, no draws)
    in_distribution: true
    set:
      - "randomization.actuator_kp=[1, 1]"
      - "randomization.joint_damping=[1, 1]"
      - "randomization.lid_sliding_friction=[1, 1]"
      - "randomization.fingertip_friction=[1, 1]"
      - "randomization.lid_mass=[1, 1]"
      - randomization.lid_position=0
      - randomization.action_latency=0
      - randomization.frame_latency=0
  - name: lid friction x2
    description: hinge dry friction 0.2 N·m (training 0.08-0.12)
    set: [lid.friction_loss=0.2]
  - name: lid friction x3
    description: hinge dry friction 0.3 N·m
    set: [lid.friction_loss=0.3]
  - name: lid damping 0.15
    description: hinge damping 0.15 N·m·s/rad (training 0.03)
    set: [lid.damping=0.15]
  - name: brake x10
    description: the brake pad pressed with 3 N (0.03 N·m; training 0.003)
    set: [lid.brake_torque=0.03]
  - name: speed limit 2 rad/s
    description: the cap joint limited to 2 rad/s (training 3)
    set: [lid.max_speed=2]
  - name: slippery contact
    description: pad-lid sliding friction 0.5 (training 0.75-1.25 of 1.0)
    set: [scene.fingertip_friction=0.5, lid.friction=0.5]
  - name: very slippery contact
    description: pad-lid sliding friction 0.3
    set: [scene.fingertip_friction=0.3, lid.friction=0.3]
  - name: soft actuators
    description: every actuator gain x0.7 (training 0.8-1.1)
    set: [hand.kp_scale=0.7]
  - name: stiff actuators
    description: every actuator gain x1.25
    set: [hand.kp_scale=1.25]
  - name: joint damping x2
    description: hand joint damping 0.1 N·m·s/rad (training 0.035-0.06)
    set: [hand.joint_damping=0.1]
  - name: weak actuators
    description: every actuator's force limit x0.5
    set: [hand.force_limit_scale=0.5]
  - name: heavy lid
    description: lid mass 0.06 kg (training 0.024-0.036)
    set: [lid.mass=0.06]
  - name: small lid
    description: radius 35 mm (training 40 mm)
    set: [lid.radius=0.035]
  - name: large lid
    description: radius 45 mm
    set: [lid.radius=0.045]
  - name: lid offset 2 cm
    description: bottle and lid moved up to ±2 cm in x and y (training ±1 cm; the baseline code's σ)
    set: [randomization.lid_position=0.02]
  - name: joint noise 0.6 rad
    description: observed joint positions, per step (training 0.4)
    set: [randomization.joint_noise_std=0.6]
  - name: observation noise
    description: 0.005 on every observation value
    set: [randomization.observation_noise_std=0.005]
  - name: action latency 0.3
    description: 30% of steps apply the previous action (training 10%)
    set: [randomization.action_latency=0.3]
  - name: frame latency 0.3
    description: 30% of steps show the previous observation (training 10%)
    set: [randomization.frame_latency=0.3]
  - name: action drop 0.1
    description: 10% of actions lost, targets hold
    set: [randomization.action_drop=0.1]
