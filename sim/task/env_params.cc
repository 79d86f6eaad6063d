#include "sim/task/env_params.h"

#include "common/param_check.h"

#include <stdexcept>

namespace t2m::sim {
using common::Require;
std::string RewardVariantName(RewardVariant v) {
  switch (v) {
    case RewardVariant::kTac2Motion:
      return "tac2motion";
    case RewardVariant::kCprRr:
      return "cpr_rr";
    case RewardVariant::kCrrRr:
      return "crr_rr";
    case RewardVariant::kBaseline:
      return "baseline";
  }
  return "unknown";
}

RewardVariant ParseRewardVariant(const std::string& name) {
  if (name == "tac2motion") return RewardVariant::kTac2Motion;
  if (name == "cpr_rr") return RewardVariant::kCprRr;
  if (name == "crr_rr") return RewardVariant::kCrrRr;
  if (name == "baseline") return RewardVariant::kBaseline;
  throw std::invalid_argument("reward.variant '" + name +
                              "' is unknown: expected tac2motion, cpr_rr, "
                              "crr_rr or baseline");
}

void EnvParams::Validate() const {
  scene.Validate();
  Require(control.substeps >= 1 && control.substeps <= 20, "control.substeps",
          control.substeps, "[1, 20]");
  Require(control.ema > 0 && control.ema <= 1, "control.ema", control.ema,
          "(0, 1]");
  Require(control.action_scale > 0 && control.action_scale <= 1,
          "control.action_scale", control.action_scale, "(0, 1] rad");
  Require(control.action_clip > 0, "control.action_clip", control.action_clip,
          "> 0");
  Require(control.max_episode_steps >= 1, "control.max_episode_steps",
          control.max_episode_steps, ">= 1");
  Require(randomization.action_noise_std >= 0, "randomization.action_noise_std",
          randomization.action_noise_std, ">= 0");
  Require(randomization.joint_noise_std >= 0, "randomization.joint_noise_std",
          randomization.joint_noise_std, ">= 0");
  Require(randomization.lid_friction_min > 0 &&
              randomization.lid_friction_min <= randomization.lid_friction_max,
          "randomization.lid_friction_min", randomization.lid_friction_min,
          "(0, lid_friction_max]");
  const auto& r = randomization;
  Require(r.lid_radius_min >= kMinLidRadius - 1e-12 &&
              r.lid_radius_min <= r.lid_radius_max,
          "randomization.lid_radius_min", r.lid_radius_min,
          "[0.030 m, lid_radius_max]");
  Require(r.lid_radius_max <= kMaxLidRadius + 1e-12,
          "randomization.lid_radius_max", r.lid_radius_max,
          "[lid_radius_min, 0.045 m]");
  Require(r.lid_radius_count >= 1 && r.lid_radius_count <= 16,
          "randomization.lid_radius_count", r.lid_radius_count, "[1, 16]");
  for (size_t i = 0; i < r.lid_shapes.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (r.lid_shapes[i] == r.lid_shapes[j])
        throw std::invalid_argument("randomization.lid_shapes names " +
                                    LidShapeName(r.lid_shapes[i]) + " twice");
  Require(init.pregrasp_standoff >= 0 && init.pregrasp_standoff < 0.03,
          "init.pregrasp_standoff", init.pregrasp_standoff, "[0, 0.03) m");
  Require(init.joint_range >= 0 && init.joint_range < 0.5, "init.joint_range",
          init.joint_range, "[0, 0.5) rad");
  Require(init.lid_angle_range >= 0, "init.lid_angle_range",
          init.lid_angle_range, ">= 0");
  Require(tactile.epsilon > 0 && tactile.epsilon < 0.05, "tactile.epsilon",
          tactile.epsilon, "(0, 0.05) m");
  const bool is_file =
      tactile.encoder.size() > 3 &&
      tactile.encoder.compare(tactile.encoder.size() - 3, 3, ".pt") == 0;
  // "<policy.pt>#tactile_encoder": the encoder a policy file embeds
  // (rl/policy_file.h).
  const std::string embedded = ".pt#tactile_encoder";
  const bool is_embedded =
      tactile.encoder.size() > embedded.size() &&
      tactile.encoder.compare(tactile.encoder.size() - embedded.size(),
                              embedded.size(), embedded) == 0;
  if (tactile.encoder != "pooled" && tactile.encoder != "identity" &&
      !is_file && !is_embedded)
    throw std::invalid_argument("tactile.encoder '" + tactile.encoder +
                                "' is unknown: expected pooled, identity or a "
                                "pretrained encoder file (*.pt)");
  Require(virtual_torque.max_torque > 0, "virtual_torque.max_torque",
          virtual_torque.max_torque, "> 0 N·m");
  Require(virtual_torque.max_torque <= 10, "virtual_torque.max_torque",
          virtual_torque.max_torque, "(0, 10] N·m");
  Require(virtual_torque.model.tangential.mu > 0, "virtual_torque.mu",
          virtual_torque.model.tangential.mu, "> 0");
  Require(virtual_torque.model.tangential.sigma0 > 0, "virtual_torque.sigma0",
          virtual_torque.model.tangential.sigma0, "> 0");
  Require(init.lid_angle_range <= 100, "init.lid_angle_range",
          init.lid_angle_range, "[0, 100] rad");
  Require(randomization.action_noise_std <= 10,
          "randomization.action_noise_std", randomization.action_noise_std,
          "[0, 10]");
  Require(randomization.joint_noise_std <= 1, "randomization.joint_noise_std",
          randomization.joint_noise_std, "[0, 1] rad");
  Require(randomization.lid_friction_max <= 100,
          "randomization.lid_friction_max", randomization.lid_friction_max,
          "[lid_friction_min, 100]");
  Require(control.action_clip <= 100, "control.action_clip",
          control.action_clip, "(0, 100]");
  const double weights[] = {reward.contact_pressure,
                            reward.contact_release,
                            reward.rotation,
                            reward.angle,
                            reward.action,
                            reward.work,
                            reward.gaiting,
                            reward.baseline_twist,
                            reward.baseline_distance,
                            reward.baseline_pose,
                            reward.baseline_action,
                            reward.baseline_work};
  for (double w : weights)
    Require(w >= 0 && w <= 1e6, "reward weight", w, "[0, 1e6]");
  Require(termination_distance <= 1, "termination_distance",
          termination_distance, "(tactile.epsilon, 1] m");
  Require(termination_distance > tactile.epsilon, "termination_distance",
          termination_distance, "> tactile.epsilon");
}

}  // namespace t2m::sim
