#include "sim/control/reference_controllers.h"

#include <algorithm>

namespace t2m::sim {

void ZeroController::Act(const ObservationLayout&, const double*,
                         double* action) {
  for (int i = 0; i < kNumHandJoints; ++i) action[i] = 0;
}

void RandomController::Act(const ObservationLayout&, const double*,
                           double* action) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::normal_distribution<double> normal(0, 1);
  for (int i = 0; i < kNumHandJoints; ++i)
    action[i] = gaussian_ ? std::clamp(normal(rng_), -1.0, 1.0) : uniform(rng_);
}

}  // namespace t2m::sim
