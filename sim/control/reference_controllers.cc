#include "sim/control/reference_controllers.h"

namespace t2m::sim {

void ZeroController::Act(const ObservationLayout&, const double*,
                         double* action) {
  for (int i = 0; i < kNumHandJoints; ++i) action[i] = 0;
}

void RandomController::Act(const ObservationLayout&, const double*,
                           double* action) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int i = 0; i < kNumHandJoints; ++i) action[i] = uniform(rng_);
}

}  // namespace t2m::sim
