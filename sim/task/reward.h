// A reward variant is data: a list of named terms (reward_terms.h), each
// with the RewardWeights field that scales it, the way a mujoco_mpc task is
// a residual with weights in its parameters. A variant evaluates and sums
// only its own terms; each one's weighted value is logged (metrics.csv r_*).
//   tac2motion: λcpr·cpr + λcrr·crr + λrr·rr + λangle·angle + λaction·action
//               + λwork·work + λgaiting·gaiting            (paper, r_final)
//   cpr_rr / crr_rr: the ablations: (cpr or crr) + rr with the auxiliary
//               angle, action and work penalties; gaiting is Tac2Motion's own.
//   baseline:   Lin et al.: twist + fingertip distance + pose + action + work.
// A new variant is a new list in reward.cc; a new term is a function in
// reward_terms.h, an entry in RewardTerm, one line in the term table and,
// for a new weight, a RewardWeights member and one RewardWeightFields line.
#ifndef T2M_SIM_TASK_REWARD_H_
#define T2M_SIM_TASK_REWARD_H_

#include <array>
#include <vector>

#include "sim/task/env_params.h"
#include "sim/task/reward_terms.h"

namespace t2m::sim {

enum RewardTerm {
  kTermContactPressure = 0,
  kTermContactRelease,
  kTermRotation,
  kTermAngle,
  kTermAction,
  kTermWork,
  kTermGaiting,
  kTermBaselineTwist,
  kTermBaselineDistance,
  kTermBaselinePose,
  kTermBaselineWork,
  kNumRewardTerms
};
// Column names for logs: "cpr", "crr", "rr", ...
const char* RewardTermName(int term);

struct RewardInputs {
  FingerValues grasp_quality{};
  std::array<bool, kNumFingers> was_in_contact{};
  std::array<bool, kNumFingers> in_contact{};
  double lid_delta = 0;  // rad, Δq_lid over the policy step
  std::array<double, 3> lid_axis{0, 0, 1};
  std::array<double, 3> desired_axis{0, 0, 1};
  const double* action = nullptr;          // [22], clipped policy action
  const double* torque = nullptr;          // [22] N·m, actuator forces
  const double* joint_delta = nullptr;     // [22] rad, q_t − q_{t−1}
  const double* joint_velocity = nullptr;  // [22] rad/s (baseline work)
  double dt = 1.0 / 60;                    // s, policy step
  FingerPoints tip_from_center{};          // m, lid centre to each pad
  FingerPoints tip_velocity{};             // m/s
  FingerValues tip_distance{};             // m, pad to nearest guide (baseline)
};

// Every weight of RewardWeights, declared once: its config key
// (reward.<key>) and what it scales. Config parsing, validation ([0, 1e6])
// and docs/config.md come from this list.
struct RewardWeightField {
  const char* key;
  double RewardWeights::*weight;
  const char* help;
};
const std::vector<RewardWeightField>& RewardWeightFields();

// One term of a variant and the weight that scales it.
struct WeightedTerm {
  RewardTerm term;
  double RewardWeights::*weight;
};
// The terms a variant sums, in RewardTerm order.
const std::vector<WeightedTerm>& VariantTerms(RewardVariant variant);
// Whether `variant` sums `term` (the env skips inputs no term needs).
bool VariantUses(RewardVariant variant, RewardTerm term);

struct RewardBreakdown {
  std::array<double, kNumRewardTerms> terms{};     // unweighted (0 if unused)
  std::array<double, kNumRewardTerms> weighted{};  // contribution to total
  double total = 0;
};

void ComputeReward(const RewardWeights& weights, const RewardInputs& in,
                   RewardBreakdown& out);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_REWARD_H_
