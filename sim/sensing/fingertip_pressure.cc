#include "sim/sensing/fingertip_pressure.h"

#include <algorithm>

#include "sim/scene/scene.h"

namespace t2m::sim {

void FingertipNormalForces(const Scene& scene, const mjModel* model,
                           const mjData* data,
                           std::array<double, kNumFingers>& force) {
  const SceneIndex& index = scene.index();
  force.fill(0);
  for (int c = 0; c < data->ncon; ++c) {
    const mjContact& contact = data->contact[c];
    if (contact.efc_address < 0) continue;  // excluded or not active
    for (int f = 0; f < kNumFingers; ++f) {
      if (contact.geom1 != index.tip_geom[f] &&
          contact.geom2 != index.tip_geom[f])
        continue;
      mjtNum wrench[6];  // contact frame: normal force first
      mj_contactForce(model, data, c, wrench);
      force[f] += std::max(0.0, static_cast<double>(wrench[0]));
    }
  }
}

double PressureReading(double force, double noise,
                       const PressureSensorParams& sensor) {
  const double reading = sensor.gain * (force + noise) / sensor.full_scale;
  return std::clamp(reading, 0.0, 1.0);
}

}  // namespace t2m::sim
