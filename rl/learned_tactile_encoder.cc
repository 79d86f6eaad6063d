#include "rl/learned_tactile_encoder.h"

#include <torch/torch.h>

#include <cmath>
#include <stdexcept>

namespace t2m::rl {
namespace {

std::vector<float> Flat(const torch::Tensor& t) {
  const auto c = t.detach().contiguous().to(torch::kFloat32);
  return std::vector<float>(c.data_ptr<float>(),
                            c.data_ptr<float>() + c.numel());
}

}  // namespace

LearnedTactileEncoder::LearnedTactileEncoder(TactileAutoencoder& model)
    : input_(model->input_dim()),
      hidden_(model->hidden()),
      latent_(model->latent()) {
  if (input_ > kMaxWidth || hidden_ > kMaxWidth)
    throw std::invalid_argument("tactile encoder wider than " +
                                std::to_string(kMaxWidth));
  const auto params = model->named_parameters();
  w1_ = Flat(params["encoder.0.weight"]);
  b1_ = Flat(params["encoder.0.bias"]);
  w2_ = Flat(params["encoder.2.weight"]);
  b2_ = Flat(params["encoder.2.bias"]);
}

void LearnedTactileEncoder::Encode(const sim::TactileReadings& readings,
                                   double* out) const {
  float x[kMaxWidth], h[kMaxWidth];
  TactileFeatures(readings, x);
  for (int j = 0; j < hidden_; ++j) {
    float s = b1_[j];
    for (int i = 0; i < input_; ++i) s += w1_[j * input_ + i] * x[i];
    h[j] = s > 0 ? s : std::expm1(s);  // ELU(α = 1)
  }
  for (int j = 0; j < latent_; ++j) {
    float s = b2_[j];
    for (int i = 0; i < hidden_; ++i) s += w2_[j * hidden_ + i] * h[i];
    out[j] = std::tanh(s);
  }
}

}  // namespace t2m::rl
