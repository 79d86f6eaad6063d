# Reward variant 'crr_rr' on the 40 mm square lid (method.md defaults).
lid:
  shape: square
  radius: 0.040
reward:
  variant: crr_rr
randomization:
  action_noise: true
  action_noise_std: 0.2
  joint_noise: true
  joint_noise_std: 0.02
  lid_friction: true
  lid_friction_min: 0.9
  lid_friction_max: 1.5
# The frozen tactile embedding (paths are relative to the repository root);
# retrain it with `tac2motion tactile pretrain --out models/tactile_encoder.pt`.
tactile:
  encoder: models/tactile_encoder.pt
