#include "sim/task/lid_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/math_constants.h"
#include "sim/kinematics/grasp_pose.h"
#include "sim/scene/scene_fields.h"
#include "sim/task/actor_tactile.h"

namespace t2m::sim {
namespace {
using common::kTwoPi;
constexpr int kMaxObsDim = 512;  // stack buffer in WriteObservationAndState
}  // namespace

JointValues LidEnv::PregraspPose(const Scene& scene, const EnvParams& p) {
  DataPtr scratch = MakeData(scene.model());
  return SolveGraspPose(scene, scratch.get(),
                        PregraspParams(p.init.pregrasp_standoff));
}

LidEnv::LidEnv(const Scene& scene, const EnvParams& params,
               std::shared_ptr<const TactileEncoder> encoder)
    : LidEnv(scene, params, std::move(encoder), PregraspPose(scene, params)) {}

LidEnv::LidEnv(const Scene& scene, const EnvParams& params,
               std::shared_ptr<const TactileEncoder> encoder,
               const JointValues& pregrasp, std::shared_ptr<mjModel> workspace)
    : scene_(scene),
      params_(params),
      encoder_(std::move(encoder)),
      model_(workspace ? std::move(workspace) : CopyModel(scene.model())),
      plant_(scene, params, model_.get(), params.control.joint_ema),
      pregrasp_(pregrasp),
      actions_(params.control, params.randomization),
      dynamics_(scene, params.randomization) {
  params_.Validate();
  max_episode_steps_ = params_.MaxEpisodeSteps();
  // The scene is given twice (compiled, and as params.scene): they must agree.
  if (const std::string d = FirstSceneDifference(scene.params(), params_.scene);
      !d.empty())
    throw std::invalid_argument(
        "LidEnv: the scene was compiled from other parameters than "
        "params.scene (" +
        d + "); build both with sim::EnvAssembly");
  needs_guide_distances_ =
      VariantUses(params_.reward.variant, kTermBaselineDistance);
  tactile_.Resize(scene.taxels_per_finger());
  actor_tactile_.Resize(scene.taxels_per_finger());
  tactile_embedding_.assign(encoder_->dim(), 0.0);
  layout_ = ObservationLayout::Make(
      encoder_->dim(), scene.taxels_per_finger(),
      static_cast<int>(scene.index().guide_site.size()));
  fresh_obs_.assign(layout_.obs_dim, 0.0);
  shown_obs_.assign(layout_.obs_dim, 0.0);
  if (layout_.obs_dim > kMaxObsDim)
    throw std::invalid_argument(
        "observation of " + std::to_string(layout_.obs_dim) +
        " values exceeds the supported " + std::to_string(kMaxObsDim) +
        " (fewer taxels?)");
  Reset(0);
}

void LidEnv::Reset(uint64_t seed) {
  rng_.seed(seed);
  normal_.reset();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const RandomizationParams& dr = params_.randomization;
  const SceneIndex& index = scene_.index();
  friction_scale_ = DrawLidFrictionScale(dr, rng_);
  // The spring (if any) rests at the episode's start angle: no preload.
  lid_start_angle_ = params_.init.lid_angle_range * unit(rng_);
  dynamics_.Draw(rng_);  // draws nothing unless the dynamics vary
  have_frame_ = false;
  ApplyLidParams();
  mjData* d = plant_.data();
  scene_.Reset(model_.get(), d);  // also clears qfrc_applied
  JointValues start;
  for (int i = 0; i < kNumHandJoints; ++i) {
    const auto& spec = kHandJoints[i];
    const double q =
        std::clamp(pregrasp_[i] + params_.init.joint_range * unit(rng_),
                   spec.lower, spec.upper);
    d->qpos[index.joint_qpos[i]] = q;
    start[i] = q;
  }
  scene_.WriteTargets(start, d);
  actions_.Reset(start);
  plant_.Reset(start);
  d->qpos[index.lid_qpos] = lid_start_angle_;
  mj_forward(model_.get(), d);
  joint_delta_.fill(0);
  joint_vel_.fill(0);
  torque_.fill(0);
  metrics_ = {};
  MeasurePadForces();  // contacts and forces of mj_forward agree
  Sense();
  tip_previous_ = tip_position_;
  tip_velocity_ = {};
  was_in_contact_ = tactile_.in_contact;
}

void LidEnv::ApplyLidParams() {
  const SceneIndex& index = scene_.index();
  ApplyLidFrictionScale(scene_, friction_scale_, model_.get());
  model_->qpos_spring[index.lid_qpos] = lid_start_angle_;
  dynamics_.Apply(model_.get());
}

void LidEnv::MeasurePadForces() {
  if (params_.tactile.observation == TactileObservation::kPressure)
    FingertipNormalForces(scene_, model_.get(), plant_.data(), pad_force_);
}

void LidEnv::Sense() {
  const mjModel* m = model_.get();
  const mjData* d = plant_.data();
  ComputeTactile(scene_, m, d, params_.tactile.epsilon, tactile_);
  if (params_.tactile.observation == TactileObservation::kDistance) {
    encoder_->Encode(tactile_, tactile_embedding_.data());
  } else {
    // The actor's copy (rewards and critic keep tactile_).
    actor_tactile_ = tactile_;
    if (params_.tactile.observation == TactileObservation::kPressure) {
      // One noisy, saturating reading per pad, as a PST sensor delivers.
      const PressureSensorParams& sensor = params_.tactile.pressure;
      for (int f = 0; f < kNumFingers; ++f) {
        const double noise =
            sensor.noise_std > 0 ? sensor.noise_std * Gaussian() : 0;
        actor_tactile_.pressure[f] =
            PressureReading(pad_force_[f], noise, sensor);
      }
    }
    ApplyActorTactileView(params_.tactile, actor_tactile_);
    encoder_->Encode(actor_tactile_, tactile_embedding_.data());
  }
  const double* center = d->xpos + 3 * scene_.index().lid_body;
  for (int f = 0; f < kNumFingers; ++f) {
    const double* p = d->site_xpos + 3 * scene_.index().pad_site[f];
    for (int a = 0; a < 3; ++a) tip_position_[f][a] = p[a] - center[a];
  }
  const bool noise = params_.randomization.joint_noise;
  for (int i = 0; i < kNumHandJoints; ++i)
    measured_q_[i] =
        d->qpos[scene_.index().joint_qpos[i]] +
        (noise ? params_.randomization.joint_noise_std * Gaussian() : 0);
  const RandomizationParams& dr = params_.randomization;
  if (!dr.ObservationDelayedOrNoisy()) return;
  // What the sensors deliver this tick; the actor may see the last one.
  ComposeObservation(fresh_obs_.data());
  if (dr.observation_noise_std > 0)
    for (double& v : fresh_obs_) v += dr.observation_noise_std * Gaussian();
  const bool late = dr.frame_latency > 0 && Uniform() < dr.frame_latency;
  if (!late || !have_frame_) shown_obs_ = fresh_obs_;
  have_frame_ = true;
}

StepResult LidEnv::Step(const double* action) {
  mjData* d = plant_.data();
  const SceneIndex& index = scene_.index();
  StepResult result;

  // The policy side (noise, latency, drops, filter), as deploy runs it.
  const JointValues& target = actions_.Apply(action, rng_, normal_);
  for (int i = 0; i < kNumHandJoints; ++i)
    joint_before_[i] = d->qpos[index.joint_qpos[i]];
  const double lid_before = scene_.LidAngle(d);
  ApplyLidParams();
  // The joint loop's ticks between two policy steps, the target held.
  const int ticks = params_.TicksPerPolicyStep();
  const bool pressure =
      params_.tactile.observation == TactileObservation::kPressure;
  plant_.ClearTorqueSum();
  for (int t = 0; t < ticks; ++t)
    plant_.Tick(target, pressure && t == ticks - 1);
  result.virtual_torque = plant_.mean_virtual_torque();
  if (pressure) pad_force_ = plant_.pad_force();

  if (const char* failure = plant_.PhysicsFailure()) {
    // Counted, logged by the caller, and the episode restarts cleanly.
    last_physics_failure_ = failure;
    Reset(rng_());
    result.physics_reset = true;
    result.terminated = true;
    return result;
  }
  const double dt = ticks * plant_.tick_seconds();
  for (int i = 0; i < kNumHandJoints; ++i) {
    joint_delta_[i] = d->qpos[index.joint_qpos[i]] - joint_before_[i];
    joint_vel_[i] = d->qvel[index.joint_dof[i]];
    torque_[i] = scene_.JointTorque(d, i);
  }
  tip_previous_ = tip_position_;
  Sense();
  for (int f = 0; f < kNumFingers; ++f)
    for (int a = 0; a < 3; ++a)
      tip_velocity_[f][a] = (tip_position_[f][a] - tip_previous_[f][a]) / dt;

  result.lid_delta = scene_.LidAngle(d) - lid_before;
  RewardInputs in;
  in.grasp_quality = tactile_.grasp_quality;
  in.was_in_contact = was_in_contact_;
  in.in_contact = tactile_.in_contact;
  in.lid_delta = result.lid_delta;
  const double* lid_z = d->xmat + 9 * index.lid_body;  // third column = axis
  in.lid_axis = {lid_z[2], lid_z[5], lid_z[8]};
  in.action = actions_.filter().clipped().data();
  in.torque = torque_.data();
  in.joint_delta = joint_delta_.data();
  in.joint_velocity = joint_vel_.data();
  in.dt = dt;
  in.tip_from_center = tip_position_;
  in.tip_velocity = tip_velocity_;
  if (needs_guide_distances_) PadGuideDistances(scene_, d, in.tip_distance);
  ComputeReward(params_.reward, in, result.reward);
  was_in_contact_ = tactile_.in_contact;

  metrics_.steps += 1;
  metrics_.lid_rotation += result.lid_delta;
  metrics_.return_sum += result.reward.total;
  if (metrics_.first_revolution_time < 0 && metrics_.lid_rotation >= kTwoPi)
    metrics_.first_revolution_time = metrics_.steps * dt;
  result.terminated = tactile_.MaxDistance() >= params_.termination_distance;
  result.truncated = !result.terminated && metrics_.steps >= max_episode_steps_;
  return result;
}

void LidEnv::ObservationDouble(double* out) const {
  if (params_.randomization.ObservationDelayedOrNoisy()) {
    std::copy(shown_obs_.begin(), shown_obs_.end(), out);
    return;
  }
  ComposeObservation(out);
}

void LidEnv::ComposeObservation(double* out) const {
  const mjData* d = plant_.data();
  const SceneIndex& index = scene_.index();
  JointValues velocity;
  for (int i = 0; i < kNumHandJoints; ++i)
    velocity[i] = d->qvel[index.joint_dof[i]];
  ActorInputs in;
  in.joint_position = measured_q_.data();
  in.joint_velocity = velocity.data();
  in.previous_target = actions_.filter().targets().data();
  in.tactile = tactile_embedding_.data();
  in.lid_center = d->xpos + 3 * index.lid_body;
  WriteActorObservation(layout_, in, out);
}

void LidEnv::WriteObservationAndState(float* obs, float* state) const {
  double buffer[kMaxObsDim];
  ObservationDouble(buffer);
  for (int i = 0; i < layout_.obs_dim; ++i)
    obs[i] = state[i] = static_cast<float>(buffer[i]);
  WritePrivileged(state);
}

void LidEnv::WritePrivileged(float* out) const {
  const mjData* d = plant_.data();
  const SceneIndex& index = scene_.index();
  const ObservationLayout& l = layout_;
  // The critic sees joint positions without measurement noise.
  for (int i = 0; i < kNumHandJoints; ++i)
    out[l.joint_position.offset + i] =
        static_cast<float>(d->qpos[index.joint_qpos[i]]);
  out[l.lid_angle.offset] = static_cast<float>(scene_.LidAngle(d));
  out[l.lid_velocity.offset] = static_cast<float>(scene_.LidVelocity(d));
  out[l.friction_scale.offset] = static_cast<float>(friction_scale_);
  for (int f = 0; f < kNumFingers; ++f)
    for (int a = 0; a < 3; ++a)
      out[l.tip_position.offset + 3 * f + a] =
          static_cast<float>(tip_position_[f][a]);
  for (int t = 0; t < l.taxel_distance.size; ++t)
    out[l.taxel_distance.offset + t] = static_cast<float>(tactile_.distance[t]);
  const auto& guides = index.guide_site;
  for (size_t g = 0; g < guides.size(); ++g)
    for (int a = 0; a < 3; ++a)
      out[l.guide_position.offset + 3 * g + a] =
          static_cast<float>(d->site_xpos[3 * guides[g] + a]);
  for (int f = 0; f < kNumFingers; ++f)
    out[l.grasp_quality.offset + f] =
        static_cast<float>(tactile_.grasp_quality[f]);
}

}  // namespace t2m::sim
