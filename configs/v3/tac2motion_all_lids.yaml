# One Tac2Motion policy for every lid (shape and radius drawn per episode),
# the paper's simulation (task.version 3: 60 Hz policy, 1000-step episodes,
# the baseline code's cap, only the appendix's three randomizations,
# contact-only tactile; every value and its source: sim/task/versions/v3.yaml).
task:
  version: 3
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
