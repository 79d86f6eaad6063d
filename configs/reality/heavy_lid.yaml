# A lid three times the nominal mass with twice the damping.
description: "heavy lid: mass 0.09 kg (x3), damping 0.06 N m s/rad (x2)"
set:
  lid.mass: 0.09
  lid.damping: 0.06
