#include "sim/task/episode_dynamics.h"

#include <stdexcept>

namespace t2m::sim {
namespace {

// Uniform in [lo, hi]; no draw when the interval is a point.
double DrawIn(const std::array<double, 2>& range, std::mt19937_64& rng) {
  if (range[0] == range[1]) return range[0];
  return std::uniform_real_distribution<double>(range[0], range[1])(rng);
}

}  // namespace

EpisodeDynamics::EpisodeDynamics(const Scene& scene,
                                 const RandomizationParams& params)
    : scene_(scene), params_(params), active_(params.DynamicsVary()) {
  bottle_geom_ = mj_name2id(scene.model(), mjOBJ_GEOM, "bottle");
  if (bottle_geom_ < 0)
    throw std::logic_error("scene has no 'bottle' geom (lid_builder.cc)");
}

void EpisodeDynamics::Draw(std::mt19937_64& rng) {
  if (!active_) return;
  const RandomizationParams& r = params_;
  scales_.actuator_kp = DrawIn(r.actuator_kp, rng);
  scales_.joint_damping = DrawIn(r.joint_damping, rng);
  scales_.joint_friction = DrawIn(r.joint_friction, rng);
  scales_.fingertip_friction = DrawIn(r.fingertip_friction, rng);
  scales_.lid_sliding_friction = DrawIn(r.lid_sliding_friction, rng);
  scales_.lid_mass = DrawIn(r.lid_mass, rng);
  for (double& offset : scales_.lid_offset)
    offset = DrawIn({-r.lid_position, r.lid_position}, rng);
}

void EpisodeDynamics::Apply(mjModel* w) const {
  if (!active_) return;
  const mjModel* m = scene_.model();
  const SceneIndex& index = scene_.index();
  const EpisodeScales& s = scales_;
  // Every actuator is the hand's position actuator (joint or J0 tendon):
  // force = kp·ctrl − kp·q, gain and bias together.
  for (int a = 0; a < m->nu; ++a) {
    w->actuator_gainprm[a * mjNGAIN] =
        m->actuator_gainprm[a * mjNGAIN] * s.actuator_kp;
    w->actuator_biasprm[a * mjNBIAS + 1] =
        m->actuator_biasprm[a * mjNBIAS + 1] * s.actuator_kp;
  }
  for (int j = 0; j < kNumHandJoints; ++j) {
    const int dof = index.joint_dof[j];
    w->dof_damping[dof] = m->dof_damping[dof] * s.joint_damping;
    w->dof_frictionloss[dof] = m->dof_frictionloss[dof] * s.joint_friction;
  }
  for (int g : index.tip_geom)
    w->geom_friction[3 * g] = m->geom_friction[3 * g] * s.fingertip_friction;
  const int lid = index.lid_geom;
  w->geom_friction[3 * lid] =
      m->geom_friction[3 * lid] * s.lid_sliding_friction;
  const int body = index.lid_body;
  w->body_mass[body] = m->body_mass[body] * s.lid_mass;
  for (int a = 0; a < 3; ++a)
    w->body_inertia[3 * body + a] = m->body_inertia[3 * body + a] * s.lid_mass;
  for (int a = 0; a < 2; ++a) {
    w->body_pos[3 * body + a] = m->body_pos[3 * body + a] + s.lid_offset[a];
    w->geom_pos[3 * bottle_geom_ + a] =
        m->geom_pos[3 * bottle_geom_ + a] + s.lid_offset[a];
  }
}

double DrawLidFrictionScale(const RandomizationParams& params,
                            std::mt19937_64& rng) {
  if (!params.lid_friction) return 1.0;
  return std::uniform_real_distribution<double>(params.lid_friction_min,
                                                params.lid_friction_max)(rng);
}

void ApplyLidFrictionScale(const Scene& scene, double scale,
                           mjModel* workspace) {
  const int dof = scene.index().lid_dof;
  workspace->dof_frictionloss[dof] =
      scene.model()->dof_frictionloss[dof] * scale;
}

}  // namespace t2m::sim
