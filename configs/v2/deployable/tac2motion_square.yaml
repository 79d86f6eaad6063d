# The deployable Tac2Motion hybrid on the square lid: the paper's task (v2,
# 10 Hz, the task's randomization) on the real Shadow Hand's coupled
# fingers (hand.actuation coupled: an 18-d action, J0 = J1 + J2 per FF..LF;
# sim/task/action_space.h). Deploy with --hand real. The rest as
# configs/v2/tac2motion_square.yaml:
task:
  version: 2
lid:
  shape: square
  radius: 0.040
reward:
  variant: tac2motion
# The frozen tactile embedding trained on contact-only readings
# (`tac2motion tactile pretrain --config configs/v2/tac2motion_cylinder.yaml
#  --set tactile.encoder=pooled --out models/tactile_encoder_contact.pt`).
tactile:
  encoder: models/tactile_encoder_contact.pt
hand:
  actuation: coupled
