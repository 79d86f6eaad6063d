# The robustness suite for the paper's simulation (task.version 3; `eval
# --suite robustness` picks this file for a v3 policy). Each band is the
# policy's own env with these overrides. v3 trains with the appendix's three
# randomizations only (sim/task/versions/v3.yaml): action noise 0.2, joint
# noise 0.4 rad, lid friction x0.9-1.5 on the 0.1 N·m hinge (+ brake 0.003,
# 3 rad/s cap). First the baseline code's extra randomization (Lin et al.,
# twisting-lids: what a real hand differs by), one at a time and together;
# then beyond, toward a harder lid and a real hand.
bands:
  - name: nominal
    description: the training randomization as it is
    in_distribution: true
  - name: P gain x0.8-1.1
    description: the baseline code's actuator gain range (v3 trains at x1)
    set: ["randomization.actuator_kp=[0.8, 1.1]"]
  - name: D gain x0.7-1.2
    description: the baseline code's joint damping range
    set: ["randomization.joint_damping=[0.7, 1.2]"]
  - name: lid mass x0.8-1.2
    description: the baseline code's mass range
    set: ["randomization.lid_mass=[0.8, 1.2]"]
  - name: object friction x0.75-1.25
    description: the baseline code's sliding friction range, lid and pads
    set:
      - "randomization.lid_sliding_friction=[0.75, 1.25]"
      - "randomization.fingertip_friction=[0.75, 1.25]"
  - name: latency 0.1
    description: the baseline code's action and frame latency probability
    set: [randomization.action_latency=0.1, randomization.frame_latency=0.1]
  - name: lid offset 2 cm
    description: bottle and lid moved up to ±2 cm in x and y (the baseline code's σ)
    set: [randomization.lid_position=0.02]
  - name: baseline code's randomization
    description: every range above at once (task v2's randomization at 60 Hz)
    set:
      - "randomization.actuator_kp=[0.8, 1.1]"
      - "randomization.joint_damping=[0.7, 1.2]"
      - "randomization.lid_mass=[0.8, 1.2]"
      - "randomization.lid_sliding_friction=[0.75, 1.25]"
      - "randomization.fingertip_friction=[0.75, 1.25]"
      - randomization.action_latency=0.1
      - randomization.frame_latency=0.1
      - randomization.lid_position=0.01
  - name: lid damping 0.15
    description: hinge damping 0.15 N·m·s/rad (training 0.03)
    set: [lid.damping=0.15]
  - name: lid friction x3
    description: hinge dry friction 0.3 N·m (training 0.09-0.15)
    set: [lid.friction_loss=0.3]
  - name: large lid
    description: radius 45 mm (training 40 mm)
    set: [lid.radius=0.045]
  - name: small lid
    description: radius 30 mm
    set: [lid.radius=0.030]
  - name: joint noise 0.6 rad
    description: observed joint positions, per step (training 0.4)
    set: [randomization.joint_noise_std=0.6]
  - name: action noise 0.4
    description: on the normalized action, per step (training 0.2)
    set: [randomization.action_noise_std=0.4]
