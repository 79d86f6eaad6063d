# Task v3, "the paper's simulation": v2's physics (the baseline code's cap:
# dof friction 0.1, the brake, the 3 rad/s limit; contact-only tactile,
# eps 5 mm, rho 0.06) with the paper's timing and only the paper's
# randomization (its appendix, tables "Hyperparameters" and "Domain
# Randomization Parameters"). The timing is confirmed by the IsaacLab port
# of the authors' code (impala-shen/shadow_hand_open_bottle,
# sr_bottle_v1_env_cfg.py: decimation 2 on a 1/120 s step,
# episode_length_s 16.6666). specs/method.md, "Where the paper's simulation
# ran". Values apply over v2's.
version: 3
name: the paper's simulation (60 Hz, the appendix's three randomizations)
base: 2
defaults:
  - key: control.policy_rate
    value: "60"
    source: "appendix dt 0.0166; the port: decimation 2 on sim dt 1/120 s"
  - key: control.substeps
    value: "2"
    source: "the port: 2 physics steps of 1/120 s per policy step"
  - key: control.ema
    value: "0.75"
    source: "appendix: action EMA 0.75 (the baseline code's actionEMA)"
  - key: control.action_scale
    value: "0.1"
    source: "appendix: action scale 0.1"
  - key: control.episode_seconds
    value: "16.6667"
    source: "appendix: maximum episode length 1000 (x 1/60 s); the port: episode_length_s 16.6666"
  - key: randomization.lid_friction_min
    value: "0.9"
    source: "appendix, Domain Randomization: torsional friction x[0.9, 1.5]"
  - key: randomization.lid_friction_max
    value: "1.5"
    source: "appendix, Domain Randomization: torsional friction x[0.9, 1.5]"
  - key: randomization.action_noise_std
    value: "0.2"
    source: "appendix, Domain Randomization: action noise N(0, 0.2)"
  - key: randomization.joint_noise_std
    value: "0.4"
    source: "appendix, Domain Randomization: joint noise N(0, 0.4) (rad, as the baseline code adds it)"
  - key: randomization.actuator_kp
    value: "[1, 1]"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
  - key: randomization.joint_damping
    value: "[1, 1]"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
  - key: randomization.lid_sliding_friction
    value: "[1, 1]"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
  - key: randomization.fingertip_friction
    value: "[1, 1]"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
  - key: randomization.lid_mass
    value: "[1, 1]"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
  - key: randomization.lid_position
    value: "0"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
  - key: randomization.action_latency
    value: "0"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
  - key: randomization.frame_latency
    value: "0"
    source: "not in the appendix (the baseline code's; a robustness band on v3)"
