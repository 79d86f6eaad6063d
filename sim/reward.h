// Composes the per-step reward of a variant from the terms in
// reward_terms.h. Every term is kept separately so logs can show them.
//   tac2motion: λcpr·cpr + λcrr·crr + λrr·rr + λangle·angle + λaction·action
//               + λwork·work + λgaiting·gaiting            (paper, r_final)
//   cpr_rr / crr_rr: the ablations: (cpr or crr) + rr with the auxiliary
//               angle, action and work penalties; gaiting is Tac2Motion's own.
//   baseline:   Lin et al.: twist + fingertip distance + pose + action + work.
#ifndef T2M_SIM_REWARD_H_
#define T2M_SIM_REWARD_H_

#include <array>

#include "sim/env_params.h"
#include "sim/reward_terms.h"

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

struct RewardBreakdown {
  std::array<double, kNumRewardTerms> terms{};     // unweighted values
  std::array<double, kNumRewardTerms> weighted{};  // contribution to total
  double total = 0;
};

void ComputeReward(const RewardWeights& weights, const RewardInputs& in,
                   RewardBreakdown& out);

}  // namespace t2m::sim

#endif  // T2M_SIM_REWARD_H_
