# One Tac2Motion policy for every lid (shape and radius drawn per episode),
# the paper's task (task.version 2; docs/config.md, "Task versions").
task:
  version: 2
lid:
  shape: cylinder
  radius: 0.040
reward:
  variant: tac2motion
randomization:
  lid_shapes: [cylinder, square, hexagon]
  lid_radius: true
  lid_radius_min: 0.035
  lid_radius_max: 0.0425
  lid_radius_count: 4
tactile:
  encoder: models/tactile_encoder_contact.pt
