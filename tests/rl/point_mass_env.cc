#include "point_mass_env.h"

#include <algorithm>
#include <cmath>

namespace t2m::rl {
namespace {

constexpr char kXml[] = R"(<mujoco>
  <option timestep="0.02"/>
  <worldbody>
    <body name="mass">
      <joint name="x" type="slide" axis="1 0 0" damping="0.5"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0.5"/>
      <geom type="sphere" size="0.05" mass="0.2" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor joint="x" gear="1" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="y" gear="1" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>)";
constexpr int kEpisodeSteps = 100;

}  // namespace

PointMassEnv::PointMassEnv(int n) : model_(sim::LoadModelFromXml(kXml)) {
  for (int i = 0; i < n; ++i) data_.push_back(sim::MakeData(model_.get()));
  target_.resize(n);
  steps_.assign(n, 0);
  obs_.assign(n * 6, 0);
  final_.assign(n * 6, 0);
  reward_.assign(n, 0);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  returns_.assign(n, 0);
  Reset(0);
}

void PointMassEnv::Reset(uint64_t seed) {
  rng_.seed(seed);
  finished_sum_ = 0;
  finished_ = 0;
  for (int i = 0; i < num_envs(); ++i) ResetEnv(i);
}

void PointMassEnv::ResetEnv(int i) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  mj_resetData(model_.get(), data_[i].get());
  data_[i]->qpos[0] = u(rng_);
  data_[i]->qpos[1] = u(rng_);
  target_[i] = {u(rng_), u(rng_)};
  steps_[i] = 0;
  returns_[i] = 0;
  Observe(i, &obs_[i * 6]);
}

void PointMassEnv::Observe(int i, float* out) const {
  const mjData* d = data_[i].get();
  out[0] = static_cast<float>(d->qpos[0]);
  out[1] = static_cast<float>(d->qpos[1]);
  out[2] = static_cast<float>(d->qvel[0]);
  out[3] = static_cast<float>(d->qvel[1]);
  out[4] = static_cast<float>(target_[i][0]);
  out[5] = static_cast<float>(target_[i][1]);
}

void PointMassEnv::Step(const float* actions) {
  ++batch_steps_;
  for (int i = 0; i < num_envs(); ++i) {
    mjData* d = data_[i].get();
    for (int a = 0; a < 2; ++a)
      d->ctrl[a] = std::clamp(double(actions[2 * i + a]), -1.0, 1.0);
    for (int s = 0; s < 2; ++s) mj_step(model_.get(), d);
    const double dist =
        std::hypot(d->qpos[0] - target_[i][0], d->qpos[1] - target_[i][1]);
    reward_[i] = static_cast<float>(-dist);
    returns_[i] += reward_[i];
    terminated_[i] = 0;
    truncated_[i] = ++steps_[i] >= kEpisodeSteps;
    if (truncated_[i]) {
      Observe(i, &final_[i * 6]);
      finished_sum_ += returns_[i];
      ++finished_;
      ResetEnv(i);
    } else {
      Observe(i, &obs_[i * 6]);
    }
  }
}

double PointMassEnv::mean_episode_return() const {
  return finished_ > 0 ? finished_sum_ / finished_ : 0.0;
}

}  // namespace t2m::rl
