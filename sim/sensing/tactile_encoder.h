// Turns raw taxel readings into the tactile embedding z_t of the actor
// observation. Pluggable: the learned, frozen autoencoder lives in rl/ and
// implements this interface too.
#ifndef T2M_SIM_SENSING_TACTILE_ENCODER_H_
#define T2M_SIM_SENSING_TACTILE_ENCODER_H_

#include <memory>
#include <string>

#include "sim/sensing/tactile.h"

namespace t2m::sim {

class TactileEncoder {
 public:
  virtual ~TactileEncoder() = default;
  virtual int dim() const = 0;
  // Writes dim() values; must not allocate (called in the env's step).
  virtual void Encode(const TactileReadings& readings, double* out) const = 0;
};

// z = every taxel's cd (5·k values).
class IdentityTactileEncoder : public TactileEncoder {
 public:
  explicit IdentityTactileEncoder(int taxels_per_finger)
      : k_(taxels_per_finger) {}
  int dim() const override { return kNumFingers * k_; }
  void Encode(const TactileReadings& readings, double* out) const override;

 private:
  int k_;
};

// z = per finger (G_i, max_j cd, min_j d in cm): 15 values.
class PooledTactileEncoder : public TactileEncoder {
 public:
  int dim() const override { return 3 * kNumFingers; }
  void Encode(const TactileReadings& readings, double* out) const override;
};

// z = per fingertip the pressure sensor's reading in [0, 1]: 5 values (the
// real hand's PST sensors; tactile.observation: pressure).
class PressureTactileEncoder : public TactileEncoder {
 public:
  int dim() const override { return kNumFingers; }
  void Encode(const TactileReadings& readings, double* out) const override;
};

// Encoders are made by name through sim/sensing/tactile_encoder_registry.h.

}  // namespace t2m::sim

#endif  // T2M_SIM_SENSING_TACTILE_ENCODER_H_
