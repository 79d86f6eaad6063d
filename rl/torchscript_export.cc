#include "rl/torchscript_export.h"

#include <torch/script.h>
#include <torch/torch.h>

#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.h"
#include "rl/checkpoint.h"
#include "rl/policy_file.h"

namespace t2m::rl {
namespace {

torch::Tensor ToDouble(const std::vector<double>& values) {
  return torch::tensor(values, torch::kFloat64);
}

// forward() for `layers` linear layers with ELU between them. The
// normalizer runs in float64 like RunningMeanStd::Normalize, so the
// module's actions match the C++ inference to float rounding.
std::string ForwardSource(int layers) {
  std::ostringstream src;
  src << "def forward(self, obs: Tensor) -> Tensor:\n"
         "    assert obs.size(-1) == self.obs_dim, 'expected observations of ' "
         "+ "
         "str(self.obs_dim) + ' values, got ' + str(obs.size(-1))\n"
         "    z = (obs.double() - self.obs_mean) * self.obs_inv_std\n"
         "    x = torch.clamp(z, -self.obs_clip, self.obs_clip)"
         ".float()\n";
  for (int i = 0; i < layers; ++i) {
    src << "    x = torch.matmul(x, self.w" << i << ".t()) + self.b" << i
        << "\n";
    if (i + 1 < layers) src << "    x = torch.elu(x)\n";
  }
  src << "    return torch.clamp(x, -1.0, 1.0)\n";
  return src.str();
}

}  // namespace

ExportSummary ExportTorchScript(const std::string& policy_path,
                                const std::string& out_path) {
  CheckpointFile file = ReadCheckpointFile(policy_path);
  ActorCritic& model = file.model;
  const Normalizers& norms = file.norms;
  const ActorCriticShape& shape = model->shape();

  torch::jit::Module module("Tac2MotionPolicy");
  std::vector<double> inv_std(shape.obs_dim);
  for (int j = 0; j < shape.obs_dim; ++j)
    inv_std[j] = 1.0 / std::sqrt(norms.obs.var()[j] + norms.obs.epsilon());
  module.register_buffer("obs_mean", ToDouble(norms.obs.mean()));
  module.register_buffer("obs_inv_std", ToDouble(inv_std));
  module.register_attribute("obs_clip", c10::FloatType::get(), norms.obs_clip);
  module.register_attribute("obs_dim", c10::IntType::get(),
                            int64_t{shape.obs_dim});
  module.register_attribute("action_dim", c10::IntType::get(),
                            int64_t{shape.action_dim});
  module.register_attribute("config_yaml", c10::StringType::get(),
                            file.metadata.env_config);
  module.register_attribute("toolkit_version", c10::StringType::get(),
                            ToolkitVersion());

  // The actor's Linear layers in order: "actor.<k>.weight" / ".bias".
  torch::NoGradGuard no_grad;
  int layers = 0;
  for (const auto& item : model->named_parameters(true)) {
    const std::string& key = item.key();
    if (key.rfind("actor.", 0) != 0) continue;
    const bool weight =
        key.size() > 7 && key.substr(key.size() - 7) == ".weight";
    const std::string name =
        (weight ? "w" : "b") + std::to_string(weight ? layers : layers - 1);
    module.register_parameter(name, item.value().detach().clone(), false);
    if (weight) ++layers;
  }
  if (layers != static_cast<int>(shape.actor_hidden.size()) + 1)
    throw std::runtime_error("'" + policy_path + "': found " +
                             std::to_string(layers) +
                             " actor layers, its header says " +
                             std::to_string(shape.actor_hidden.size() + 1));
  module.define(ForwardSource(layers));
  module.eval();

  std::ostringstream bytes;
  module.save(bytes);
  common::WriteFileAtomically(out_path, bytes.str());
  return {shape.obs_dim, shape.action_dim, layers};
}

}  // namespace t2m::rl
