# Everything a real hand is likely to differ by at once, at moderate values.
description: "all combined: coupled, kp x0.8, sticky joints, friction 0.7, soft contacts, heavy lid, 30 ms, 5% drops"
set:
  hand.actuation: coupled
  hand.kp_scale: 0.8
  hand.joint_damping: 0.1
  hand.joint_friction_loss: 0.03
  scene.fingertip_friction: 0.7
  hand.contact_timeconst: 0.03
  hand.contact_dmin: 0.7
  lid.mass: 0.06
link:
  command_latency_ms: 16.7
  state_latency_ms: 16.7
  command_drop: 0.05
