# Tendon-driven joints have far more friction and damping than a
# simulated hinge: joint damping x3 (0.15), friction loss x4 (0.04 N m).
description: "sticky joints: joint damping 0.15 N m s/rad (x3), friction loss 0.04 N m (x4)"
set:
  hand.joint_damping: 0.15
  hand.joint_friction_loss: 0.04
