// The frozen encoder half of a pretrained TactileAutoencoder as a
// sim::TactileEncoder. The weights are copied out of libtorch and evaluated
// in plain C++: the env calls it in every step on worker threads, where a
// libtorch call per env would cost more than the tactile sensing itself.
#ifndef T2M_RL_LEARNED_TACTILE_ENCODER_H_
#define T2M_RL_LEARNED_TACTILE_ENCODER_H_

#include <vector>

#include "rl/tactile_autoencoder.h"
#include "sim/sensing/tactile_encoder.h"

namespace t2m::rl {

class LearnedTactileEncoder : public sim::TactileEncoder {
 public:
  explicit LearnedTactileEncoder(TactileAutoencoder& model);
  int dim() const override { return latent_; }
  void Encode(const sim::TactileReadings& readings, double* out) const override;

 private:
  static constexpr int kMaxWidth = 1024;  // stack buffers in Encode
  int input_, hidden_, latent_;
  std::vector<float> w1_, b1_, w2_, b2_;  // row-major [out × in]
};

}  // namespace t2m::rl

#endif  // T2M_RL_LEARNED_TACTILE_ENCODER_H_
