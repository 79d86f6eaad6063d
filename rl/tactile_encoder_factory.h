// The one factory for the tactile encoder an env, a policy or an evaluation
// uses. Declared without libtorch so that the apps that only need an encoder
// compile in seconds; the learned encoder is built in the .cc.
#ifndef T2M_RL_TACTILE_ENCODER_FACTORY_H_
#define T2M_RL_TACTILE_ENCODER_FACTORY_H_

#include <memory>
#include <string>

#include "sim/sensing/tactile_encoder.h"

namespace t2m::rl {

// "pooled" | "identity" (built into sim/) | a path to a pretrained
// autoencoder (*.pt), frozen | "<policy.pt>#tactile_encoder", the encoder
// embedded in a self-describing policy (rl/policy_file.h). Throws naming
// the value or the file.
std::shared_ptr<const sim::TactileEncoder> MakeTactileEncoder(
    const std::string& name, int taxels_per_finger);

}  // namespace t2m::rl

#endif  // T2M_RL_TACTILE_ENCODER_FACTORY_H_
