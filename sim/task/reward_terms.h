// Reward terms of Tac2Motion (paper eq. 1-4 and penalties) and of the
// baseline (Lin et al.), as small pure functions over plain inputs, so that
// each can be tested on a constructed case. See ../shared/specs/method.md.
#ifndef T2M_SIM_TASK_REWARD_TERMS_H_
#define T2M_SIM_TASK_REWARD_TERMS_H_

#include <array>
#include <string>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

using FingerValues = std::array<double, kNumFingers>;
using FingerPoints = std::array<std::array<double, 3>, kNumFingers>;

// r_cpr = Σ_i G_i
double ContactPressureReward(const FingerValues& grasp_quality);
// r_crr = Σ_i c_i, c_i = 1 if finger i touched at t−1 and not at t.
double ContactReleaseReward(const std::array<bool, kNumFingers>& was_in_contact,
                            const std::array<bool, kNumFingers>& in_contact);
// r_rr = Σ_i G_i · Δq_lid
double RotationReward(const FingerValues& grasp_quality, double lid_delta);
// r_angle = −arccos(<z_lid, z_desired>) (both unit vectors).
double AngleDirectionPenalty(const std::array<double, 3>& lid_axis,
                             const std::array<double, 3>& desired_axis);
// r_action = −||a||²
double ActionPenalty(const double* action, int n);
// r_work = −Σ_j |τ_j · Δq_j| (per joint, as the baseline code sums it).
double WorkPenalty(const double* torque, const double* joint_delta, int n);
// r_gaiting = Σ_i sign(w_i · z) G_i with w_i = p_i × v_i, p_i the vector from
// the lid centre to tip i and v_i its velocity. The paper writes v × p,
// which gives the opposite sign for an opening about +z; this order makes a
// tip moving in the opening direction score +G_i (method.md, sign fix).
double GaitingReward(const FingerValues& grasp_quality,
                     const FingerPoints& tip_from_center,
                     const FingerPoints& tip_velocity,
                     const std::array<double, 3>& axis);

// Baseline (Lin et al.): twist 500·clamp(Δq, ±0.02).
double BaselineTwistReward(double lid_delta);
// Baseline: Σ_tips clamp(0.1/(2d + 0.03), 0, 2), d tip-to-nearest-guide (m).
double BaselineFingertipDistanceReward(const FingerValues& tip_distance);
// Baseline: −clamp(angle between lid axis and desired axis, 0, 1).
double BaselinePosePenalty(const std::array<double, 3>& lid_axis,
                           const std::array<double, 3>& desired_axis);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_REWARD_TERMS_H_
