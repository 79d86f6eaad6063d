#include "sim/task/reward.h"

#include <cmath>

namespace t2m::sim {
namespace {

using Weights = RewardWeights;

// Each term's name and its evaluation on the step's inputs.
struct TermDefinition {
  const char* name;
  double (*evaluate)(const RewardInputs& in);
};

// Baseline work: Σ|τ·q̇|·dt, which equals Σ|τ·Δq| for a constant rate.
double BaselineWork(const RewardInputs& in) {
  double work = 0;
  for (int i = 0; i < kNumHandJoints; ++i)
    work += std::abs(in.torque[i] * in.joint_velocity[i]) * in.dt;
  return -work;
}

// Indexed by RewardTerm.
constexpr TermDefinition kTerms[kNumRewardTerms] = {
    {"cpr",
     [](const RewardInputs& in) {
       return ContactPressureReward(in.grasp_quality);
     }},
    {"crr",
     [](const RewardInputs& in) {
       return ContactReleaseReward(in.was_in_contact, in.in_contact);
     }},
    {"rr",
     [](const RewardInputs& in) {
       return RotationReward(in.grasp_quality, in.lid_delta);
     }},
    {"angle",
     [](const RewardInputs& in) {
       return AngleDirectionPenalty(in.lid_axis, in.desired_axis);
     }},
    {"action",
     [](const RewardInputs& in) {
       return ActionPenalty(in.action, kNumHandJoints);
     }},
    {"work",
     [](const RewardInputs& in) {
       return WorkPenalty(in.torque, in.joint_delta, kNumHandJoints);
     }},
    {"gaiting",
     [](const RewardInputs& in) {
       return GaitingReward(in.grasp_quality, in.tip_from_center,
                            in.tip_velocity, in.lid_axis);
     }},
    {"baseline_twist",
     [](const RewardInputs& in) { return BaselineTwistReward(in.lid_delta); }},
    {"baseline_distance",
     [](const RewardInputs& in) {
       return BaselineFingertipDistanceReward(in.tip_distance);
     }},
    {"baseline_pose",
     [](const RewardInputs& in) {
       return BaselinePosePenalty(in.lid_axis, in.desired_axis);
     }},
    {"baseline_work", BaselineWork},
};

}  // namespace

const char* RewardTermName(int term) { return kTerms[term].name; }

const std::vector<RewardWeightField>& RewardWeightFields() {
  static const std::vector<RewardWeightField> kFields = {
      {"contact_pressure", &Weights::contact_pressure, "λ_cpr (cpr)"},
      {"contact_release", &Weights::contact_release, "λ_crr (crr)"},
      {"rotation", &Weights::rotation, "λ_rr (rr)"},
      {"angle", &Weights::angle, "λ_angle (angle)"},
      {"action", &Weights::action, "λ_action (action)"},
      {"work", &Weights::work, "λ_work (work)"},
      {"gaiting", &Weights::gaiting, "λ_gaiting (gaiting)"},
      {"baseline_twist", &Weights::baseline_twist, "baseline twist"},
      {"baseline_distance", &Weights::baseline_distance,
       "baseline fingertip-to-guide distance"},
      {"baseline_pose", &Weights::baseline_pose, "baseline lid-axis pose"},
      {"baseline_action", &Weights::baseline_action,
       "baseline action penalty (action)"},
      {"baseline_work", &Weights::baseline_work, "baseline work"},
  };
  return kFields;
}

const std::vector<WeightedTerm>& VariantTerms(RewardVariant variant) {
  static const std::vector<WeightedTerm> kTac2Motion = {
      {kTermContactPressure, &Weights::contact_pressure},
      {kTermContactRelease, &Weights::contact_release},
      {kTermRotation, &Weights::rotation},
      {kTermAngle, &Weights::angle},
      {kTermAction, &Weights::action},
      {kTermWork, &Weights::work},
      {kTermGaiting, &Weights::gaiting}};
  static const std::vector<WeightedTerm> kCprRr = {
      {kTermContactPressure, &Weights::contact_pressure},
      {kTermRotation, &Weights::rotation},
      {kTermAngle, &Weights::angle},
      {kTermAction, &Weights::action},
      {kTermWork, &Weights::work}};
  static const std::vector<WeightedTerm> kCrrRr = {
      {kTermContactRelease, &Weights::contact_release},
      {kTermRotation, &Weights::rotation},
      {kTermAngle, &Weights::angle},
      {kTermAction, &Weights::action},
      {kTermWork, &Weights::work}};
  static const std::vector<WeightedTerm> kBaseline = {
      {kTermBaselineTwist, &Weights::baseline_twist},
      {kTermBaselineDistance, &Weights::baseline_distance},
      {kTermBaselinePose, &Weights::baseline_pose},
      {kTermAction, &Weights::baseline_action},
      {kTermBaselineWork, &Weights::baseline_work}};
  switch (variant) {
    case RewardVariant::kCprRr:
      return kCprRr;
    case RewardVariant::kCrrRr:
      return kCrrRr;
    case RewardVariant::kBaseline:
      return kBaseline;
    case RewardVariant::kTac2Motion:
      break;
  }
  return kTac2Motion;
}

bool VariantUses(RewardVariant variant, RewardTerm term) {
  for (const WeightedTerm& t : VariantTerms(variant))
    if (t.term == term) return true;
  return false;
}

void ComputeReward(const RewardWeights& w, const RewardInputs& in,
                   RewardBreakdown& out) {
  out.terms.fill(0);
  out.weighted.fill(0);
  for (const WeightedTerm& term : VariantTerms(w.variant)) {
    out.terms[term.term] = kTerms[term.term].evaluate(in);
    out.weighted[term.term] = w.*term.weight * out.terms[term.term];
  }
  out.total = 0;  // in RewardTerm order, whatever the variant's list order
  for (double v : out.weighted) out.total += v;
}

}  // namespace t2m::sim
