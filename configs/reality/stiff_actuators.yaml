# Higher gains than the model's: kp x1.6, force limits x1.3.
description: "stiff actuators: kp x1.6, force limits x1.3"
set:
  hand.kp_scale: 1.6
  hand.force_limit_scale: 1.3
