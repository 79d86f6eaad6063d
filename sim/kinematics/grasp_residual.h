// The one grasp-IK residual, shared by both solvers: the damped least
// squares of finger_ik.h (the env's pre-grasp and the scripted keyframes,
// no dependency beyond MuJoCo) and the bounded Levenberg–Marquardt of
// optimization/grasp/grasp_ik.h (the gait's keyframes, Ceres). Both aim the
// same sites of the fingertip (common/fingertip.h) at the same kind of target
// and start from the same approach points.
#ifndef T2M_SIM_KINEMATICS_GRASP_RESIDUAL_H_
#define T2M_SIM_KINEMATICS_GRASP_RESIDUAL_H_

#include <array>
#include <vector>

#include "sim/scene/scene.h"

namespace t2m::sim {

using Vec3 = std::array<double, 3>;

// A site on a finger and where it should be.
struct IkPoint {
  int site = -1;  // a site on the finger
  Vec3 target{};  // world, m
  double weight = 1.0;
};

// Where one finger's pad should be: the capsule-axis centre behind the pad,
// and the tip end below it when the pad lies flat against the rim's side.
struct FingerTarget {
  bool active = false;  // inactive fingers keep their starting pose
  Vec3 center{};        // world, m
  Vec3 end{};           // world, m
};
using GraspTargets = std::array<FingerTarget, kNumFingers>;

// The target for a pad flat against a vertical side with its capsule
// centre at `center`: the tip end kTipAxisDrop straight below.
FingerTarget FlatPadTarget(const Vec3& center);

// The centre (weight 1) and tip-end (weight `end_weight`) points of a
// target, for the residual.
std::vector<IkPoint> PadPoints(const Scene& scene, Finger finger,
                               const FingerTarget& target, double end_weight);

// Approach points tried in turn, as (m outward of the rim, m above the
// contact height): from outside and above, the finger wraps over the rim
// rather than through the lid. The first is the default seed; the residual
// has local minima (the thumb folding under the rim) that the others escape.
inline constexpr double kApproaches[][2] = {
    {0.02, 0.02}, {0.03, 0.0}, {0.01, 0.03}, {0.04, -0.01}};

// The joints of `finger` (kHandJoints indices), in Jacobian column order.
std::vector<int> FingerJoints(Finger finger);

// Residual r = w·(site − target) for every point (3 rows each) at the
// kinematics in `data` (after mj_kinematics and mj_comPos), and when
// `jacobian` is not null its [rows × joints] Jacobian over `joints`
// (row-major; mj_jacSite). `jacp` is workspace of 3·nv.
void SiteResidual(const Scene& scene, const mjData* data,
                  const std::vector<int>& joints,
                  const std::vector<IkPoint>& points, double* residual,
                  double* jacobian, mjtNum* jacp);

}  // namespace t2m::sim

#endif  // T2M_SIM_KINEMATICS_GRASP_RESIDUAL_H_
