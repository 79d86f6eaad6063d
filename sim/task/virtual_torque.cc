#include "sim/task/virtual_torque.h"

#include <algorithm>
#include <cmath>

#include "sim/scene/scene.h"

namespace t2m::sim {

VirtualTorque::VirtualTorque(const Scene& scene,
                             const VirtualTorqueParams& params)
    : scene_(scene),
      params_(params),
      model_(kNumFingers, params.model),
      inputs_(kNumFingers),
      hertz_stiffness_(model::HertzStiffness(params.model.hertz)) {}

void VirtualTorque::Reset() {
  model_.Reset();
  normal_force_.fill(0);
  patch_torque_ = 0;
}

void VirtualTorque::MeasureNormalForces(const mjModel* m, const mjData* d) {
  const SceneIndex& index = scene_.index();
  normal_force_.fill(0);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != index.lid_geom && con.geom2 != index.lid_geom) continue;
    if (con.efc_address < 0) continue;  // excluded or not active
    const int other = con.geom1 == index.lid_geom ? con.geom2 : con.geom1;
    for (int f = 0; f < kNumFingers; ++f) {
      if (other != index.tip_geom[f]) continue;
      mjtNum wrench[6];  // contact frame: normal force first
      mj_contactForce(m, d, c, wrench);
      normal_force_[f] += std::max(0.0, static_cast<double>(wrench[0]));
    }
  }
}

double VirtualTorque::Compute(const mjModel* m, const mjData* d, double dt) {
  const SceneIndex& index = scene_.index();
  const double* center = d->xpos + 3 * index.lid_body;
  const double lid_rate = scene_.LidVelocity(d);
  for (int f = 0; f < kNumFingers; ++f) {
    model::FingerContactInput& in = inputs_[f];
    // The Hertz depth that carries MuJoCo's normal force. Its rate is left
    // at 0: MuJoCo's force already includes the contact's damping.
    in.depth = normal_force_[f] > 0
                   ? std::pow(normal_force_[f] / hertz_stiffness_, 2.0 / 3.0)
                   : 0;
    in.depth_rate = 0;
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
  patch_torque_ = model_.Step(inputs_, dt);
  // The torque is applied explicitly over the next step, and a firm grasp's
  // patch friction is stiff against the lid's small inertia (b·dt/I ≈ 10 at
  // 30 N): unbounded, it overshoots and chatters. Friction can at most bring
  // the lid to the loaded pads' speed within the step, never past it.
  double load = 0, pad_rate = 0;
  for (int f = 0; f < kNumFingers; ++f) {
    if (normal_force_[f] <= 0 || inputs_[f].lever_arm < 1e-6) continue;
    load += normal_force_[f];
    pad_rate += normal_force_[f] *
                (inputs_[f].slip_velocity / inputs_[f].lever_arm + lid_rate);
  }
  if (load <= 0) return 0;
  pad_rate /= load;
  const double inertia = d->qM[m->dof_Madr[index.lid_dof]];
  const double no_overshoot = inertia * std::abs(pad_rate - lid_rate) / dt;
  const double limit = std::min(params_.max_torque, no_overshoot);
  return std::clamp(patch_torque_, -limit, limit);
}

}  // namespace t2m::sim
