#include "optimization/gait/gait_check.h"
#include "optimization/gait/gait_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/fingertip.h"
#include "optimization/gait/gait_problem.h"
#include "sim/kinematics/grasp_pose.h"

namespace t2m::optimization {

bool GaitCheck::Satisfied(const GaitNlpParams& p, double tol) const {
  const double dt = p.period / p.knots;
  return hold_depth_error <= tol && hold_height_error <= tol && slip <= tol &&
         swing_margin >= -tol && joint_limit_excess <= tol &&
         max_joint_velocity <= p.max_joint_velocity + tol / dt &&
         max_lid_velocity <= p.max_lid_velocity + tol / dt;
}

std::string GaitCheck::Describe() const {
  char text[400];
  std::snprintf(
      text, sizeof(text),
      "hold depth error %.3f mm, height error %.3f mm, slip %.3f mm "
      "per knot, swing clearance margin %.2f mm, joint limits exceeded "
      "by %.4f rad, joint rate <= %.2f rad/s, lid rate <= %.2f "
      "rad/s, >= %d fingers holding",
      1e3 * hold_depth_error, 1e3 * hold_height_error, 1e3 * slip,
      1e3 * swing_margin, joint_limit_excess, max_joint_velocity,
      max_lid_velocity, min_holding);
  return text;
}

GaitCheck CheckGait(const sim::Scene& scene, const GaitTrajectory& gait) {
  const int K = gait.knots();
  const double dt = gait.dt();
  const sim::SceneParams& sp = scene.params();
  const double z_target =
      sp.bottle_height + gait.params.height_fraction * sp.lid.height;
  sim::DataPtr data = sim::MakeData(scene.model());
  std::vector<std::array<Vec3, sim::kNumFingers>> tips;
  for (const sim::JointValues& q : gait.q)
    tips.push_back(TipCenters(scene, data.get(), q));
  // Lid-frame position of a pad at knot k; `next_cycle` adds the rotation.
  auto lid_frame = [&](int k, int f, bool next_cycle) {
    const double a = gait.start_lid_angle + gait.lid_angle[k] +
                     (next_cycle ? gait.rotation : 0);
    const double c = std::cos(a), s = std::sin(a);
    const Vec3& p = tips[k][f];
    return Vec2{c * p[0] + s * p[1], -s * p[0] + c * p[1]};
  };
  GaitCheck check;
  for (int k = 0; k < K; ++k) {
    const int next = (k + 1) % K;
    int holding = 0;
    for (int f = 0; f < sim::kNumFingers; ++f) {
      const bool hold = gait.schedule.contact[k][f];
      holding += hold;
      const Vec2 p = lid_frame(k, f, false);
      const double depth =
          scene.profile().SignedDistance(p[0], p[1]) - common::kFingertipRadius;
      if (hold) {
        check.hold_depth_error = std::max(
            check.hold_depth_error, std::abs(depth - gait.params.squeeze));
        check.hold_height_error = std::max(check.hold_height_error,
                                           std::abs(tips[k][f][2] - z_target));
        if (gait.schedule.contact[next][f]) {
          const Vec2 a = lid_frame(k, f, false);
          const Vec2 b = lid_frame(next, f, next == 0);
          check.slip =
              std::max(check.slip, std::hypot(b[0] - a[0], b[1] - a[1]));
        }
      } else {
        check.swing_margin = std::min(
            check.swing_margin,
            depth - RequiredClearance(gait.schedule, gait.params, k, f));
      }
    }
    check.min_holding = std::min(check.min_holding, holding);
    for (int j = 0; j < sim::kNumHandJoints; ++j) {
      const auto& spec = sim::kHandJoints[j];
      check.joint_limit_excess =
          std::max({check.joint_limit_excess, spec.lower - gait.q[k][j],
                    gait.q[k][j] - spec.upper});
      check.max_joint_velocity =
          std::max(check.max_joint_velocity,
                   std::abs(gait.q[next][j] - gait.q[k][j]) / dt);
    }
    const double lid_next =
        gait.lid_angle[next] + (next == 0 ? gait.rotation : 0);
    check.max_lid_velocity = std::max(
        check.max_lid_velocity, std::abs(lid_next - gait.lid_angle[k]) / dt);
  }
  return check;
}

}  // namespace t2m::optimization
