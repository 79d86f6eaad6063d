# One Tac2Motion policy for every lid (beyond the paper, issue 19): each
# episode draws the shape (cylinder, square, hexagon) and the radius (an
# evenly spaced grid of 35, 37.5, 40 and 42.5 mm, one scene each), so 30 and
# 45 mm stay unseen for evaluation. `lid:` is the nominal lid (evaluation's
# default and the grasp of the demos).
lid:
  shape: cylinder
  radius: 0.040
reward:
  variant: tac2motion
randomization:
  action_noise: true
  action_noise_std: 0.2
  joint_noise: true
  joint_noise_std: 0.02
  lid_friction: true
  lid_friction_min: 0.9
  lid_friction_max: 1.5
  lid_shapes: [cylinder, square, hexagon]
  lid_radius: true
  lid_radius_min: 0.035
  lid_radius_max: 0.0425
  lid_radius_count: 4
# The frozen tactile embedding (paths are relative to the repository root);
# retrain it with `tac2motion tactile pretrain --out models/tactile_encoder.pt`.
tactile:
  encoder: models/tactile_encoder.pt
