#include "sim/virtual_torque.h"

#include <algorithm>
#include <cmath>

#include "sim/scene.h"

namespace t2m::sim {

VirtualTorque::VirtualTorque(const Scene& scene,
                             const VirtualTorqueParams& params)
    : scene_(scene),
      params_(params),
      model_(kNumFingers, params.model),
      inputs_(kNumFingers) {}

void VirtualTorque::Reset() {
  model_.Reset();
  previous_depth_.fill(0);
}

double VirtualTorque::Compute(const mjModel* m, const mjData* d,
                              const TactileReadings& tactile, double dt) {
  const SceneIndex& index = scene_.index();
  const double* center = d->xpos + 3 * index.lid_body;
  const double lid_rate = scene_.LidVelocity(d);
  const int k = tactile.taxels_per_finger;
  // The taxels measure closeness to the guides, which a hovering pad also
  // has: only a pad whose tip MuJoCo reports touching the lid is loaded.
  std::array<bool, kNumFingers> touching{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != index.lid_geom && con.geom2 != index.lid_geom) continue;
    const int other = con.geom1 == index.lid_geom ? con.geom2 : con.geom1;
    for (int f = 0; f < kNumFingers; ++f)
      if (other == index.tip_geom[f] && con.dist < 0) touching[f] = true;
  }
  for (int f = 0; f < kNumFingers; ++f) {
    model::FingerContactInput& in = inputs_[f];
    const auto first = tactile.penetration.begin() + f * k;
    in.depth = touching[f]
                   ? params_.depth_per_cd * *std::max_element(first, first + k)
                   : 0;
    in.depth_rate = (in.depth - previous_depth_[f]) / dt;
    previous_depth_[f] = in.depth;
    const double* p = d->site_xpos + 3 * index.pad_site[f];
    const double rx = p[0] - center[0], ry = p[1] - center[1];
    const double lever = std::hypot(rx, ry);
    in.lever_arm = lever;
    if (lever < 1e-6) {
      in.slip_velocity = in.spin_velocity = in.normal_alignment = 0;
      continue;
    }
    mjtNum velocity[6];  // angular, then linear; world frame
    mj_objectVelocity(m, d, mjOBJ_SITE, index.pad_site[f], velocity, 0);
    const double tx = -ry / lever, ty = rx / lever;  // opening direction
    in.slip_velocity = velocity[3] * tx + velocity[4] * ty - lid_rate * lever;
    // Contact normal: radial and horizontal for a pad on the side, so the
    // patch's spin about it does not turn the lid (n·z = 0).
    const double nx = rx / lever, ny = ry / lever;
    in.spin_velocity = velocity[0] * nx + velocity[1] * ny;
    in.normal_alignment = 0;
  }
  const double torque = model_.Step(inputs_, dt);
  return std::clamp(torque, -params_.max_torque, params_.max_torque);
}

}  // namespace t2m::sim
