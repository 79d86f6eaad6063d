#include "sim/reward.h"

#include <cmath>

namespace t2m::sim {

const char* RewardTermName(int term) {
  static constexpr const char* kNames[kNumRewardTerms] = {"cpr",
                                                          "crr",
                                                          "rr",
                                                          "angle",
                                                          "action",
                                                          "work",
                                                          "gaiting",
                                                          "baseline_twist",
                                                          "baseline_distance",
                                                          "baseline_pose"};
  return kNames[term];
}

void ComputeReward(const RewardWeights& w, const RewardInputs& in,
                   RewardBreakdown& out) {
  auto& t = out.terms;
  t.fill(0);
  out.weighted.fill(0);
  const int n = kNumHandJoints;
  t[kTermAngle] = AngleDirectionPenalty(in.lid_axis, in.desired_axis);
  t[kTermAction] = ActionPenalty(in.action, n);
  if (w.variant == RewardVariant::kBaseline) {
    t[kTermBaselineTwist] = BaselineTwistReward(in.lid_delta);
    t[kTermBaselineDistance] = BaselineFingertipDistanceReward(in.tip_distance);
    t[kTermBaselinePose] = BaselinePosePenalty(in.lid_axis, in.desired_axis);
    // Baseline work: Σ|τ·q̇|·dt, which equals Σ|τ·Δq| for a constant rate.
    double work = 0;
    for (int i = 0; i < n; ++i)
      work += std::abs(in.torque[i] * in.joint_velocity[i]) * in.dt;
    t[kTermWork] = -work;
    out.weighted[kTermBaselineTwist] = w.baseline_twist * t[kTermBaselineTwist];
    out.weighted[kTermBaselineDistance] =
        w.baseline_distance * t[kTermBaselineDistance];
    out.weighted[kTermBaselinePose] = w.baseline_pose * t[kTermBaselinePose];
    out.weighted[kTermAction] = w.baseline_action * t[kTermAction];
    out.weighted[kTermWork] = w.baseline_work * t[kTermWork];
  } else {
    t[kTermContactPressure] = ContactPressureReward(in.grasp_quality);
    t[kTermContactRelease] =
        ContactReleaseReward(in.was_in_contact, in.in_contact);
    t[kTermRotation] = RotationReward(in.grasp_quality, in.lid_delta);
    t[kTermWork] = WorkPenalty(in.torque, in.joint_delta, n);
    t[kTermGaiting] = GaitingReward(in.grasp_quality, in.tip_from_center,
                                    in.tip_velocity, in.lid_axis);
    const bool full = w.variant == RewardVariant::kTac2Motion;
    const bool cpr = full || w.variant == RewardVariant::kCprRr;
    const bool crr = full || w.variant == RewardVariant::kCrrRr;
    out.weighted[kTermContactPressure] =
        cpr ? w.contact_pressure * t[kTermContactPressure] : 0;
    out.weighted[kTermContactRelease] =
        crr ? w.contact_release * t[kTermContactRelease] : 0;
    out.weighted[kTermRotation] = w.rotation * t[kTermRotation];
    out.weighted[kTermAngle] = w.angle * t[kTermAngle];
    out.weighted[kTermAction] = w.action * t[kTermAction];
    out.weighted[kTermWork] = w.work * t[kTermWork];
    out.weighted[kTermGaiting] = full ? w.gaiting * t[kTermGaiting] : 0;
  }
  out.total = 0;
  for (double v : out.weighted) out.total += v;
}

}  // namespace t2m::sim
