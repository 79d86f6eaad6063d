# The physics the policy trained on: its env's randomization (actuator gain,
# joint damping and friction, lid friction and mass, lid position) drawn per
# episode from hwsim --seed, over an ideal link. Unlike `nominal` (the
# unrandomized scene), this is what `eval` measures in-sim, so the two set
# the gap that DDS alone costs apart from the gap of the easier scene.
description: "trained: the policy's training physics drawn per episode, ideal link"
randomize: true
