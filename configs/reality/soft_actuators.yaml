# A hand whose position loops are weaker than the model's (worn tendons,
# lower controller gains): kp x0.6, force limits x0.7.
description: "soft actuators: kp x0.6, force limits x0.7"
set:
  hand.kp_scale: 0.6
  hand.force_limit_scale: 0.7
