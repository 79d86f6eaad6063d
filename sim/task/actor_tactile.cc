#include "sim/task/actor_tactile.h"

#include <algorithm>

namespace t2m::sim {

void ApplyActorTactileView(const TactileParams& tactile,
                           TactileReadings& readings) {
  if (tactile.observation != TactileObservation::kContact) return;
  for (double& distance : readings.distance)
    distance = std::min(distance, tactile.epsilon);
}

}  // namespace t2m::sim
