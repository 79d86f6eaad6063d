# Tac2Motion on the 40 mm square lid, the hand's task: the paper's simulation
# (task.version 3, sim/task/versions/v3.yaml) with the real Shadow Hand's
# URDF joint speeds in the joint loop (2 rad/s on finger J1-J4, LFJ5, THJ2;
# 4 rad/s on THJ5/4/3/1; control.joint_speed_limit): a policy the real
# hand can execute. The v3 policies ignore the limits (the paper's sim does).
task:
  version: 3
control:
  joint_speed_limit: true
lid:
  shape: square
  radius: 0.040
reward:
  variant: tac2motion
tactile:
  encoder: models/tactile_encoder_contact.pt
