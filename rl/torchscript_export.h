// A policy file as a self-contained TorchScript module for Python users
// (`torch.jit.load` in python3-torch): forward(obs) applies the training
// normalizer, the ±obs_clip clip, the actor's mean and the [-1, 1] action
// clip, exactly as PolicyController does. Its input is the env's actor
// observation (the tactile encoder's output included, as the env gives it).
#ifndef T2M_RL_TORCHSCRIPT_EXPORT_H_
#define T2M_RL_TORCHSCRIPT_EXPORT_H_

#include <string>

namespace t2m::rl {

struct ExportSummary {
  int obs_dim = 0, action_dim = 0, layers = 0;
};

// Reads `policy_path` (a policy or checkpoint), writes the module to
// `out_path` atomically. The module also carries the policy's embedded
// config (attribute `config_yaml`, "" when it has none) and the toolkit
// version. Throws std::runtime_error naming the file on a bad input.
ExportSummary ExportTorchScript(const std::string& policy_path,
                                const std::string& out_path);

}  // namespace t2m::rl

#endif  // T2M_RL_TORCHSCRIPT_EXPORT_H_
