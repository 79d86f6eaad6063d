// The tactile embedding of the paper: a small autoencoder trained
// beforehand on taxel readings collected from rollouts (tactile_dataset.h,
// tactile_pretraining.h), then frozen; here the model and its file. Its
// input per taxel is (cd, min(d, 3 cm)/3 cm); the encoder is
// Linear-ELU-Linear-Tanh to `latent` values in [-1, 1].
#ifndef T2M_RL_TACTILE_AUTOENCODER_H_
#define T2M_RL_TACTILE_AUTOENCODER_H_

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

#include <memory>
#include <string>

#include "sim/sensing/tactile.h"

namespace t2m::rl {

inline constexpr double kTactileDistanceScale = 0.03;  // m, distance clip

// 2·5·k input features from one reading.
void TactileFeatures(const sim::TactileReadings& readings, float* out);

class TactileAutoencoderImpl : public torch::nn::Module {
 public:
  TactileAutoencoderImpl(int input_dim, int hidden, int latent);
  torch::Tensor Encode(const torch::Tensor& x) { return encoder_->forward(x); }
  torch::Tensor forward(const torch::Tensor& x) {
    return decoder_->forward(Encode(x));
  }
  int input_dim() const { return input_dim_; }
  int hidden() const { return hidden_; }
  int latent() const { return latent_; }

 private:
  int input_dim_, hidden_, latent_;
  torch::nn::Sequential encoder_{nullptr}, decoder_{nullptr};
};
TORCH_MODULE(TactileAutoencoder);

void SaveTactileAutoencoder(const std::string& path, TactileAutoencoder& model,
                            int taxels_per_finger);
// Throws with the file name if missing, corrupt, or made for another k.
TactileAutoencoder LoadTactileAutoencoder(const std::string& path,
                                          int taxels_per_finger);
// The same from a file's bytes (an encoder embedded in a policy); `name`
// stands for the file in errors.
TactileAutoencoder LoadTactileAutoencoderFromBytes(const std::string& bytes,
                                                   const std::string& name,
                                                   int taxels_per_finger);

}  // namespace t2m::rl

#endif  // T2M_RL_TACTILE_AUTOENCODER_H_
