# The real Shadow Hand: one motor per FF/MF/RF/LF drives J1 and J2 through
# the tendon J0 = J1 + J2 (kp 0.5), a second tendon keeps J1 <= J2.
description: "coupled: the real hand's J0 tendon (J1 + J2 on one motor) for FF, MF, RF, LF"
set:
  hand.actuation: coupled
