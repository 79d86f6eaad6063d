#include "sim/kinematics/grasp_pose.h"

#include <algorithm>
#include <cmath>

#include "sim/kinematics/finger_ik.h"
#include "common/fingertip.h"
#include "common/math_constants.h"

namespace t2m::sim {
namespace {
constexpr double kApproachOut = 0.02;  // m, outward from the rim
constexpr double kApproachUp = 0.02;   // m, above the contact height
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

std::array<double, 3> GraspTarget(const Scene& scene, Finger finger,
                                  const GraspParams& params, double outward) {
  const double angle = ContactAngles(scene)[static_cast<int>(finger)];
  const RimPoint rim = scene.profile().PointAtAngle(angle);
  if (params.clear_corners) {
    const auto& profile = scene.profile();
    const double circum =
        profile.num_sides() == 0
            ? profile.radius()
            : profile.radius() /
                  std::cos(common::kPi / profile.num_sides());
    outward += circum - std::hypot(rim.position[0], rim.position[1]);
  }
  const double x = rim.position[0] + outward * rim.normal[0];
  const double y = rim.position[1] + outward * rim.normal[1];
  const double c = std::cos(params.lid_angle), s = std::sin(params.lid_angle);
  const SceneParams& p = scene.params();
  return {c * x - s * y, s * x + c * y,
          p.bottle_height + params.height_fraction * p.lid.height};
}

std::array<double, kNumHandJoints> SolveGraspPose(const Scene& scene,
                                                  mjData* scratch,
                                                  const GraspParams& params,
                                                  double* worst_error) {
  const mjModel* m = scene.model();
  mju_copy(scratch->qpos, m->qpos0, m->nq);
  double worst = 0;
  for (int f = 0; f < kNumFingers; ++f) {
    const auto finger = static_cast<Finger>(f);
    const SceneIndex& index = scene.index();
    // Seed from an approach point outside and above the rim so that the
    // solution wraps the finger over the rim instead of through the lid.
    const double out = common::kFingertipRadius + params.standoff;
    std::array<double, 3> seed =
        GraspTarget(scene, finger, params, out + kApproachOut);
    seed[2] += kApproachUp;
    SolveFingerIk(scene, scratch, finger, seed);
    // Then the capsule axis behind the pad at `out` from the rim, and the
    // tip end straight below it: the pad lies flat against the side.
    const std::array<double, 3> center =
        GraspTarget(scene, finger, params, out);
    std::array<double, 3> below = center;
    below[2] -= common::kTipAxisDrop;
    const std::vector<IkPoint> points = {
        {index.tip_center_site[f], center, 1.0},
        {index.tip_end_site[f], below, 0.5}};
    worst =
        std::max(worst, SolveFingerIk(scene, scratch, finger, points).error);
  }
  if (worst_error) *worst_error = worst;
  std::array<double, kNumHandJoints> q{};
  for (int i = 0; i < kNumHandJoints; ++i)
    q[i] = scratch->qpos[scene.index().joint_qpos[i]];
  return q;
}

}  // namespace t2m::sim
