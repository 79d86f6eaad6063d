# The hybrid cylinder task (configs/tac2motion_cylinder.yaml, v1, 60 Hz) with
# the tactile input the real hand's fingertip sensors give: one pressure
# reading per fingertip (Shadow's PST), from the distal pad's contact normal
# force through a 10 N full scale with 0.05 N noise, instead of the taxels'
# distances to the lid's guides. Rewards and critic keep the taxel geometry.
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
tactile:
  observation: pressure
  encoder: pressure
  pressure_full_scale: 10.0
  pressure_gain: 1.0
  pressure_noise: 0.05
