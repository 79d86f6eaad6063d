#include "sim/control/scripted_twist.h"

#include <algorithm>

#include "sim/kinematics/grasp_pose.h"

namespace t2m::sim {

ScriptedTwistController::ScriptedTwistController(
    const Scene& scene, const JointValues& pregrasp,
    const ScriptedTwistParams& params)
    : params_(params) {
  DataPtr scratch = MakeData(scene.model());
  GraspParams grasp;
  grasp.standoff = params.squeeze;
  const JointValues closed = SolveGraspPose(scene, scratch.get(), grasp);
  grasp.lid_angle = params.stroke;  // the same contacts, carried along the rim
  const JointValues turned = SolveGraspPose(scene, scratch.get(), grasp);
  const JointValues lifted =
      SolveGraspPose(scene, scratch.get(),
                     PregraspParams(params.hover_standoff, params.stroke));
  keyframes_ = {pregrasp, closed, turned, lifted};
  durations_ = {params.close_steps, params.turn_steps, params.lift_steps,
                params.return_steps};
}

JointValues ScriptedTwistController::TargetAt(int step) const {
  int cycle = 0;
  for (int d : durations_) cycle += d;
  int t = step % cycle;
  for (size_t k = 0; k < keyframes_.size(); ++k) {
    if (t < durations_[k]) {
      const JointValues& a = keyframes_[k];
      const JointValues& b = keyframes_[(k + 1) % keyframes_.size()];
      const double s = double(t + 1) / durations_[k];
      JointValues out;
      for (int i = 0; i < kNumHandJoints; ++i)
        out[i] = a[i] + s * (b[i] - a[i]);
      return out;
    }
    t -= durations_[k];
  }
  return keyframes_[0];
}

void ScriptedTwistController::Act(const ObservationLayout& layout,
                                  const double* obs, double* action) {
  const JointValues target = TargetAt(step_++);
  const double* previous = obs + layout.previous_target.offset;
  for (int i = 0; i < kNumHandJoints; ++i)
    action[i] =
        std::clamp((target[i] - previous[i]) / action_scale_, -1.0, 1.0);
}

}  // namespace t2m::sim
