// The tactile encoders an env can use, as a registry of kinds: the built-in
// "pooled" and "identity", a pretrained autoencoder file ("*.pt") and the
// encoder a self-describing policy embeds ("<policy.pt>#tactile_encoder").
// sim/ knows every kind (so a config validates without rl/) and makes the
// built-ins; rl/ provides the makers of the learned kinds
// (rl::ProvideLearnedTactileEncoders, which apps/main.cc calls once).
#ifndef T2M_SIM_SENSING_TACTILE_ENCODER_REGISTRY_H_
#define T2M_SIM_SENSING_TACTILE_ENCODER_REGISTRY_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/sensing/tactile_encoder.h"

namespace t2m::sim {

using TactileEncoderMaker = std::function<std::shared_ptr<const TactileEncoder>(
    const std::string& value, int taxels_per_finger)>;

struct TactileEncoderKind {
  std::string name;  // "pooled", "identity", "pretrained", "embedded"
  std::string help;  // one line for docs and errors
  bool (*matches)(const std::string& value) = nullptr;
  TactileEncoderMaker make;  // empty until its library provides it
};

// Every kind, in the order errors list them.
std::vector<TactileEncoderKind> TactileEncoderKinds();
// The kind `value` names, or null.
const TactileEncoderKind* FindTactileEncoderKind(const std::string& value);
// Throws std::invalid_argument "tactile.encoder 'x' is unknown: expected ..."
// unless a kind matches `value`.
void CheckTactileEncoderName(const std::string& value);
// Installs the maker of a kind (e.g. rl/ for "pretrained"); thread-safe.
void ProvideTactileEncoderMaker(const std::string& kind,
                                TactileEncoderMaker make);
// The encoder `value` names. Throws naming the value, or naming the library
// that must provide the kind's maker.
std::shared_ptr<const TactileEncoder> MakeTactileEncoder(
    const std::string& value, int taxels_per_finger);

}  // namespace t2m::sim

#endif  // T2M_SIM_SENSING_TACTILE_ENCODER_REGISTRY_H_
