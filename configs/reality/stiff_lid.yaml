# The baseline code's cap (task v2's nominal): dof friction 0.1 N m,
# the brake's 0.003 N m and the 3 rad/s speed limit.
description: "stiff lid: friction 0.1 N m, brake 0.003 N m, 3 rad/s limit (the baseline code's cap)"
set:
  lid.friction_loss: 0.1
  lid.brake_torque: 0.003
  lid.max_speed: 3
