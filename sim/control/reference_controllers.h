// The floors any controller should beat: no motion (zero actions) and
// random actions, uniform in [-1, 1] or N(0, 1) clipped to [-1, 1] (what an
// untrained PPO actor with ppo.init_log_std 0 sends: the load training's
// physics sees, for throughput comparisons).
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
  explicit RandomController(uint64_t seed, bool gaussian = false)
      : rng_(seed), gaussian_(gaussian) {}
  void Act(const ObservationLayout& layout, const double* obs,
           double* action) override;

 private:
  std::mt19937_64 rng_;
  bool gaussian_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_CONTROL_REFERENCE_CONTROLLERS_H_
