# The physics and joint sensing the policy trained on: its env's
# randomization (actuator gain, joint damping and friction, lid friction and
# mass, lid position) drawn per episode from hwsim --seed, and its
# joint-measurement noise (randomization.joint_noise_std on every published
# joint position), over an ideal link. Unlike `nominal` (the unrandomized
# scene, exact joints), this is what `eval` measures in-sim, so the two set
# the gap that DDS alone costs apart from the gap of the easier scene. The
# env's action noise and latencies are policy-side: benchmarks/sim2sim.sh
# runs deploy with --training-noise (sim/task/action_pipeline.h) into this
# reality, so that a deploy into it is the training env over DDS; the
# virtual torque is in hwsim's plant (sim/task/hand_plant.h) as in the env.
description: "trained: the policy's training physics and joint noise drawn per episode, ideal link"
randomize: true
sensor_noise: true
