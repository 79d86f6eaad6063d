#include "sim/task/observation_layout.h"

#include <algorithm>

namespace t2m::sim {

ObservationLayout ObservationLayout::Make(int tactile_dim, int k,
                                          int num_guides) {
  ObservationLayout l;
  int at = 0;
  auto take = [&at](Slice& s, int n) {
    s = {at, n};
    at += n;
  };
  take(l.joint_position, kNumHandJoints);
  take(l.joint_velocity, kNumHandJoints);
  take(l.previous_target, kNumHandJoints);
  take(l.tactile, tactile_dim);
  take(l.lid_center, 3);
  l.obs_dim = at;
  take(l.lid_angle, 1);
  take(l.lid_velocity, 1);
  take(l.friction_scale, 1);
  take(l.tip_position, 3 * kNumFingers);
  take(l.taxel_distance, kNumFingers * k);
  take(l.guide_position, 3 * num_guides);
  take(l.grasp_quality, kNumFingers);
  l.state_dim = at;
  return l;
}

std::string ObservationLayout::Describe() const {
  std::string out;
  auto add = [&out](const char* name, Slice s) {
    out += std::string(name) + "[" + std::to_string(s.offset) + ":" +
           std::to_string(s.size) + "] ";
  };
  add("q", joint_position);
  add("qdot", joint_velocity);
  add("q_target_prev", previous_target);
  add("z_tactile", tactile);
  add("lid_center", lid_center);
  out += "| state: obs ";
  add("lid_angle", lid_angle);
  add("lid_velocity", lid_velocity);
  add("friction_scale", friction_scale);
  add("tip_position", tip_position);
  add("taxel_distance", taxel_distance);
  add("guide_position", guide_position);
  add("grasp_quality", grasp_quality);
  return out;
}

void WriteActorObservation(const ObservationLayout& l, const ActorInputs& in,
                           double* out) {
  std::copy(in.joint_position, in.joint_position + kNumHandJoints,
            out + l.joint_position.offset);
  std::copy(in.joint_velocity, in.joint_velocity + kNumHandJoints,
            out + l.joint_velocity.offset);
  std::copy(in.previous_target, in.previous_target + kNumHandJoints,
            out + l.previous_target.offset);
  std::copy(in.tactile, in.tactile + l.tactile.size, out + l.tactile.offset);
  std::copy(in.lid_center, in.lid_center + 3, out + l.lid_center.offset);
}

}  // namespace t2m::sim
