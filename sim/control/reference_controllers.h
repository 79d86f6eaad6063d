// The floors any controller should beat: no motion (zero actions) and
// uniform random actions in [-1, 1].
#ifndef T2M_SIM_CONTROL_REFERENCE_CONTROLLERS_H_
#define T2M_SIM_CONTROL_REFERENCE_CONTROLLERS_H_

#include <cstdint>
#include <random>

#include "sim/control/controller.h"

namespace t2m::sim {

class ZeroController : public Controller {
 public:
  void Act(const ObservationLayout& layout, const double* obs,
           double* action) override;
};

class RandomController : public Controller {
 public:
  explicit RandomController(uint64_t seed) : rng_(seed) {}
  void Act(const ObservationLayout& layout, const double* obs,
           double* action) override;

 private:
  std::mt19937_64 rng_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_CONTROL_REFERENCE_CONTROLLERS_H_
