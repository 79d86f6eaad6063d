#include "sim/scene/scene.h"

#include <cmath>
#include <stdexcept>

#include "sim/scene/scene_builder.h"

namespace t2m::sim {
namespace {

int RequireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw std::runtime_error("scene model has no " +
                             std::string(type == mjOBJ_SITE    ? "site"
                                         : type == mjOBJ_JOINT ? "joint"
                                         : type == mjOBJ_BODY  ? "body"
                                         : type == mjOBJ_GEOM  ? "geom"
                                                               : "actuator") +
                             " named '" + name + "'");
  return id;
}

}  // namespace

Scene::Scene(const SceneParams& params)
    : params_(params),
      xml_(BuildSceneXml(params)),
      model_(LoadModelFromXml(xml_)),
      profile_(params.lid.shape, params.lid.radius) {
  BuildIndex();
}

void Scene::BuildIndex() {
  const mjModel* m = model_.get();
  for (int i = 0; i < kNumHandJoints; ++i) {
    const int joint = RequireId(m, mjOBJ_JOINT, kHandJoints[i].name);
    index_.joint_qpos[i] = m->jnt_qposadr[joint];
    index_.joint_dof[i] = m->jnt_dofadr[joint];
    const bool coupled = params_.hand.actuation == HandActuation::kCoupled &&
                         IsCoupledJoint(kHandJoints[i].name);
    index_.actuator[i] =
        coupled ? -1
                : RequireId(m, mjOBJ_ACTUATOR,
                            std::string("A_") + kHandJoints[i].name);
  }
  index_.coupled.clear();
  if (params_.hand.actuation == HandActuation::kCoupled)
    for (const char* code : kCoupledFingerCodes) {
      const std::string prefix = std::string("rh_") + code;
      SceneIndex::CoupledFinger f;
      f.actuator = RequireId(m, mjOBJ_ACTUATOR, "A_" + prefix + "J0");
      for (int i = 0; i < kNumHandJoints; ++i) {
        if (kHandJoints[i].name == prefix + "J1") f.j1 = i;
        if (kHandJoints[i].name == prefix + "J2") f.j2 = i;
      }
      index_.coupled.push_back(f);
    }
  index_.lid_body = RequireId(m, mjOBJ_BODY, kLidBodyName);
  index_.lid_joint = RequireId(m, mjOBJ_JOINT, kLidJointName);
  index_.lid_qpos = m->jnt_qposadr[index_.lid_joint];
  index_.lid_dof = m->jnt_dofadr[index_.lid_joint];
  index_.lid_geom = RequireId(m, mjOBJ_GEOM, kLidGeomName);
  const int k = params_.taxels_per_finger;
  index_.taxel_site.clear();
  for (int f = 0; f < kNumFingers; ++f) {
    const auto finger = static_cast<Finger>(f);
    index_.pad_site[f] = RequireId(m, mjOBJ_SITE, PadSiteName(finger));
    const std::string prefix = std::string("rh_") + FingerCode(finger);
    index_.tip_center_site[f] = RequireId(m, mjOBJ_SITE, prefix + "_tipcenter");
    index_.tip_end_site[f] = RequireId(m, mjOBJ_SITE, prefix + "_tipend");
    index_.tip_body[f] = m->site_bodyid[index_.pad_site[f]];
    index_.tip_geom[f] = RequireId(m, mjOBJ_GEOM, prefix + "_tip");
    for (int j = 0; j < k; ++j)
      index_.taxel_site.push_back(
          RequireId(m, mjOBJ_SITE, TaxelSiteName(finger, j)));
  }
  index_.guide_site.clear();
  for (int g = 0; g < params_.lid.num_guides; ++g)
    index_.guide_site.push_back(RequireId(m, mjOBJ_SITE, GuideSiteName(g)));
  // Hand bodies: the palm's descendants (the palm itself is welded).
  const int palm = RequireId(m, mjOBJ_BODY, kPalmBodyName);
  index_.hand_bodies.clear();
  for (int b = 1; b < m->nbody; ++b) {
    int parent = m->body_parentid[b];
    while (parent != 0 && parent != palm) parent = m->body_parentid[parent];
    if (parent == palm) index_.hand_bodies.push_back(b);
  }
}

void Scene::ApplyGravityCompensation(const mjModel* m, mjData* d) const {
  for (int b : index_.hand_bodies) {
    const double mass = m->body_mass[b];
    for (int a = 0; a < 3; ++a)
      d->xfrc_applied[6 * b + a] = -mass * m->opt.gravity[a];
  }
}

void Scene::Reset(const mjModel* m, mjData* d) const {
  mj_resetData(m, d);
  ApplyGravityCompensation(m, d);
  mj_forward(m, d);
}

double Scene::LidAngle(const mjData* d) const {
  return d->qpos[index_.lid_qpos];
}

double Scene::LidVelocity(const mjData* d) const {
  return d->qvel[index_.lid_dof];
}

bool Scene::LimitLidSpeed(mjData* d) const {
  const double limit = params_.lid.max_speed;
  double& speed = d->qvel[index_.lid_dof];
  if (limit <= 0 || std::abs(speed) <= limit) return false;
  const double clamped = std::copysign(limit, speed);
  // Euler advanced the angle with the unclamped speed: take the excess back.
  d->qpos[index_.lid_qpos] -= model_->opt.timestep * (speed - clamped);
  speed = clamped;
  return true;
}

void Scene::WriteTargets(const JointValues& targets, mjData* data) const {
  for (int i = 0; i < kNumHandJoints; ++i)
    if (index_.actuator[i] >= 0) data->ctrl[index_.actuator[i]] = targets[i];
  for (const SceneIndex::CoupledFinger& f : index_.coupled)
    data->ctrl[f.actuator] = targets[f.j1] + targets[f.j2];
}

double Scene::JointTorque(const mjData* data, int j) const {
  const int a = index_.actuator[j];
  // qfrc_actuator holds the tendon's share on each of J1 and J2.
  return a >= 0 ? data->actuator_force[a]
                : data->qfrc_actuator[index_.joint_dof[j]];
}

}  // namespace t2m::sim
