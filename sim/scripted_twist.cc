#include "sim/scripted_twist.h"

#include <algorithm>

#include "sim/grasp_pose.h"

namespace t2m::sim {

ScriptedTwistController::ScriptedTwistController(
    const Scene& scene, const std::array<double, kNumHandJoints>& pregrasp,
    const ScriptedTwistParams& params)
    : params_(params), pregrasp_(pregrasp) {
  DataPtr scratch = MakeData(scene.model());
  GraspParams grasp;
  grasp.standoff = params.squeeze;
  squeeze_start_ = SolveGraspPose(scene, scratch.get(), grasp);
  grasp.lid_angle = params.stroke;  // the same contacts, carried along the rim
  squeeze_end_ = SolveGraspPose(scene, scratch.get(), grasp);
}

ScriptedTwistController::Pose ScriptedTwistController::TargetAt(
    int step) const {
  const int cycle =
      params_.close_steps + params_.turn_steps + params_.open_steps;
  const int t = step % cycle;
  auto blend = [](const Pose& a, const Pose& b, double s) {
    Pose out;
    for (int i = 0; i < kNumHandJoints; ++i) out[i] = a[i] + s * (b[i] - a[i]);
    return out;
  };
  if (t < params_.close_steps)
    return blend(pregrasp_, squeeze_start_,
                 double(t + 1) / params_.close_steps);
  if (t < params_.close_steps + params_.turn_steps)
    return blend(squeeze_start_, squeeze_end_,
                 double(t - params_.close_steps + 1) / params_.turn_steps);
  return blend(squeeze_end_, pregrasp_,
               double(t - params_.close_steps - params_.turn_steps + 1) /
                   params_.open_steps);
}

void ScriptedTwistController::Act(const ObservationLayout& layout,
                                  const double* obs, double* action) {
  const Pose target = TargetAt(step_++);
  const double* previous = obs + layout.previous_target.offset;
  for (int i = 0; i < kNumHandJoints; ++i)
    action[i] =
        std::clamp((target[i] - previous[i]) / params_.action_scale, -1.0, 1.0);
}

}  // namespace t2m::sim
