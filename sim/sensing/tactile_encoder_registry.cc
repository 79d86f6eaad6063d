#include "sim/sensing/tactile_encoder_registry.h"

#include <mutex>
#include <stdexcept>

namespace t2m::sim {
namespace {

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() > end.size() &&
         s.compare(s.size() - end.size(), end.size(), end) == 0;
}

bool IsPooled(const std::string& v) { return v == "pooled"; }
bool IsIdentity(const std::string& v) { return v == "identity"; }
bool IsPressure(const std::string& v) { return v == "pressure"; }
bool IsPretrainedFile(const std::string& v) { return EndsWith(v, ".pt"); }
bool IsEmbedded(const std::string& v) {
  return EndsWith(v, ".pt#tactile_encoder");
}

struct Registry {
  std::mutex mutex;
  std::vector<TactileEncoderKind> kinds;
};

Registry& TheRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry;  // never destroyed: used from static teardown
    r->kinds = {
        {"pooled", "per finger (G_i, max cd, min d in cm): 15 values", IsPooled,
         [](const std::string&, int) {
           return std::make_shared<const PooledTactileEncoder>();
         }},
        {"identity", "every taxel's cd: 5·k values", IsIdentity,
         [](const std::string&, int k) {
           return std::make_shared<const IdentityTactileEncoder>(k);
         }},
        {"pressure",
         "per fingertip the pressure reading in [0, 1]: 5 values "
         "(tactile.observation: pressure)",
         IsPressure,
         [](const std::string&, int) {
           return std::make_shared<const PressureTactileEncoder>();
         }},
        {"pretrained", "a pretrained autoencoder file (*.pt), frozen",
         IsPretrainedFile, nullptr},
        {"embedded",
         "the encoder a policy embeds (<policy.pt>#tactile_encoder)",
         IsEmbedded, nullptr},
    };
    return r;
  }();
  return *registry;
}

}  // namespace

std::vector<TactileEncoderKind> TactileEncoderKinds() {
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.kinds;
}

const TactileEncoderKind* FindTactileEncoderKind(const std::string& value) {
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  // The embedded kind is the more specific suffix: try kinds last to first.
  for (auto it = r.kinds.rbegin(); it != r.kinds.rend(); ++it)
    if (it->matches(value)) return &*it;
  return nullptr;
}

void CheckTactileEncoderName(const std::string& value) {
  if (FindTactileEncoderKind(value)) return;
  throw std::invalid_argument("tactile.encoder '" + value +
                              "' is unknown: expected pooled, identity, "
                              "pressure or a pretrained encoder file (*.pt)");
}

void ProvideTactileEncoderMaker(const std::string& kind,
                                TactileEncoderMaker make) {
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (TactileEncoderKind& k : r.kinds)
    if (k.name == kind) {
      k.make = std::move(make);
      return;
    }
  throw std::logic_error("no tactile encoder kind '" + kind + "'");
}

std::shared_ptr<const TactileEncoder> MakeTactileEncoder(
    const std::string& value, int taxels_per_finger) {
  CheckTactileEncoderName(value);
  TactileEncoderMaker make;
  std::string kind;
  {
    const TactileEncoderKind* found = FindTactileEncoderKind(value);
    std::lock_guard<std::mutex> lock(TheRegistry().mutex);
    make = found->make;
    kind = found->name;
  }
  if (!make)
    throw std::invalid_argument(
        "tactile.encoder '" + value + "' is a " + kind +
        " encoder, which needs rl/ (call rl::ProvideLearnedTactileEncoders)");
  return make(value, taxels_per_finger);
}

}  // namespace t2m::sim
