#include "sim/kinematics/grasp_pose.h"

#include <algorithm>
#include <cmath>

#include "common/fingertip.h"
#include "common/math_constants.h"
#include "sim/kinematics/finger_ik.h"

namespace t2m::sim {
namespace {
// Fingers spread over at most ±kMaxSpread·r across the far side, which keeps
// them off a square lid's corners.
constexpr double kMaxSpread = 0.65;
}  // namespace

GraspParams PregraspParams(double standoff, double lid_angle) {
  GraspParams grasp;
  grasp.standoff = standoff;
  grasp.clear_corners = true;
  grasp.height_fraction = 1.0;
  grasp.lid_angle = lid_angle;
  return grasp;
}

std::array<double, kNumFingers> ContactAngles(const Scene& scene) {
  // Knuckle offsets across the palm (palm x maps to world y).
  static constexpr double kKnuckleY[4] = {0.033, 0.011, -0.011, -0.033};
  const double r = scene.params().lid.radius;
  const double mount_y = scene.params().hand.palm_position[1];
  std::array<double, kNumFingers> angles{};
  for (int f = 0; f < 4; ++f) {
    const double y =
        std::clamp(kKnuckleY[f] + mount_y, -kMaxSpread * r, kMaxSpread * r);
    angles[f] = std::asin(y / r);
  }
  angles[static_cast<int>(Finger::kThumb)] =
      scene.params().hand.thumb_contact_angle;
  return angles;
}

Vec3 GraspTarget(const Scene& scene, Finger finger, const GraspParams& params,
                 double outward) {
  const double angle = ContactAngles(scene)[static_cast<int>(finger)];
  const RimPoint rim = scene.profile().PointAtAngle(angle);
  if (params.clear_corners) {
    const auto& profile = scene.profile();
    const double circum =
        profile.num_sides() == 0
            ? profile.radius()
            : profile.radius() / std::cos(common::kPi / profile.num_sides());
    outward += circum - std::hypot(rim.position[0], rim.position[1]);
  }
  const double x = rim.position[0] + outward * rim.normal[0];
  const double y = rim.position[1] + outward * rim.normal[1];
  const double c = std::cos(params.lid_angle), s = std::sin(params.lid_angle);
  const SceneParams& p = scene.params();
  return {c * x - s * y, s * x + c * y,
          p.bottle_height + params.height_fraction * p.lid.height};
}

JointValues SolveGraspPose(const Scene& scene, mjData* scratch,
                           const GraspParams& params, double* worst_error) {
  const mjModel* m = scene.model();
  mju_copy(scratch->qpos, m->qpos0, m->nq);
  double worst = 0;
  for (int f = 0; f < kNumFingers; ++f) {
    const auto finger = static_cast<Finger>(f);
    // Seed from an approach point outside and above the rim so that the
    // solution wraps the finger over the rim instead of through the lid.
    const double out = common::kFingertipRadius + params.standoff;
    Vec3 seed = GraspTarget(scene, finger, params, out + kApproaches[0][0]);
    seed[2] += kApproaches[0][1];
    SolveFingerIk(scene, scratch, finger, seed);
    // Then the capsule axis behind the pad at `out` from the rim, and the
    // tip end straight below it: the pad lies flat against the side.
    const FingerTarget target =
        FlatPadTarget(GraspTarget(scene, finger, params, out));
    worst = std::max(worst, SolveFingerIk(scene, scratch, finger,
                                          PadPoints(scene, finger, target, 0.5))
                                .error);
  }
  if (worst_error) *worst_error = worst;
  JointValues q{};
  for (int i = 0; i < kNumHandJoints; ++i)
    q[i] = scratch->qpos[scene.index().joint_qpos[i]];
  return q;
}

JointValues RestPose(const Scene& scene) {
  JointValues q{};
  for (int i = 0; i < kNumHandJoints; ++i)
    q[i] = scene.model()->qpos0[scene.index().joint_qpos[i]];
  return q;
}

std::array<Vec3, kNumFingers> TipCenters(const Scene& scene, mjData* scratch,
                                         const JointValues& q) {
  const SceneIndex& index = scene.index();
  for (int i = 0; i < kNumHandJoints; ++i)
    scratch->qpos[index.joint_qpos[i]] = q[i];
  mj_kinematics(scene.model(), scratch);
  std::array<Vec3, kNumFingers> out{};
  for (int f = 0; f < kNumFingers; ++f)
    for (int a = 0; a < 3; ++a)
      out[f][a] = scratch->site_xpos[3 * index.tip_center_site[f] + a];
  return out;
}

}  // namespace t2m::sim
