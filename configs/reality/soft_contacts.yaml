# Compliant fingertip pads: contact time constant 0.05 s (MuJoCo default
# 0.02) and solimp dmin 0.5 (default 0.9): the pads sink in.
description: "soft contacts: solref time constant 0.05 s, solimp dmin 0.5"
set:
  hand.contact_timeconst: 0.05
  hand.contact_dmin: 0.5
