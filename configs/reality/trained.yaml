# The physics and joint sensing the policy trained on: its env's
# randomization (actuator gain, joint damping and friction, lid friction and
# mass, lid position) drawn per episode from hwsim --seed, and its
# joint-measurement noise (randomization.joint_noise_std on every published
# joint position), over an ideal link. Unlike `nominal` (the unrandomized
# scene, exact joints), this is what `eval` measures in-sim, so the two set
# the gap that DDS alone costs apart from the gap of the easier scene. The
# env's action noise and latencies act inside its action interface and are
# not modelled here.
description: "trained: the policy's training physics and joint noise drawn per episode, ideal link"
randomize: true
sensor_noise: true
