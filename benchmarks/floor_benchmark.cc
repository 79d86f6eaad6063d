// The physics floor (issue 34): how far the env is from MuJoCo alone on the
// same states. Once per lid, a trained policy (T2M_FLOOR_POLICY, a path in
// which {shape} names the lid; default the committed v1 hybrid policies,
// models/tac2motion_hybrid_{shape}.pt) runs 16 agents for 240 policy steps
// and every 8th step's full MuJoCo state (mj_copyData: qpos, qvel, act, ctrl,
// warm start, ...) and the policy's action there are recorded. The policy's
// training config sets the rate: a 10 Hz policy's step is 12 physics steps.
// Then, from each recorded state:
//   Floor    mj_step alone, as many physics steps as one policy step takes;
//   EnvNoVirtualTorquePooledEncoder  the env's own policy step (the recorded
//            action) and observation, virtual torque off, the built-in
//            pooled tactile encoder instead of the learned one;
//   EnvNoVirtualTorque  the same with the policy's learned encoder;
//   Env      the env as trained (virtual torque on);
//   Tactile  the taxel distances and contact readings alone (ComputeTactile
//            on the recorded state, once per policy step as the env does).
// Counters: simulated seconds per wall second (sim_s_per_s; with 2 threads,
// each with its own env, the sum of both). Shares of the env's step, from
// the rates: physics = Floor⁻¹ / Env⁻¹, soft finger = 1 − Env/NoVt, learned
// encoder = (NoVt⁻¹ − Pooled⁻¹) / Env⁻¹, tactile distances = Tactile⁻¹ /
// Env⁻¹, the rest (reward, observation, noise, joint loop, bookkeeping) =
// what is left. Run: build/benchmarks/floor_benchmark (benchmarks/floor.sh
// prints the table).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rl/policy_controller.h"
#include "rl/policy_file.h"
#include "rl/tactile_encoder_factory.h"
#include "sim/scene/mujoco_handles.h"
#include "sim/sensing/tactile.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m {
namespace {

constexpr int kAgents = 16, kSteps = 240, kEvery = 8;
const char* const kShapes[] = {"cylinder", "square", "hexagon"};

struct Recorded {
  std::unique_ptr<sim::EnvAssembly> env;     // as trained
  std::unique_ptr<sim::EnvAssembly> no_vt;   // virtual torque off
  std::unique_ptr<sim::EnvAssembly> pooled;  // off, and the pooled encoder
  std::vector<sim::DataPtr> states;          // full MuJoCo states
  std::vector<std::vector<double>> actions;  // the policy's, at each state
  int physics_steps = 0;                     // per policy step
  double policy_dt = 0;                      // s
};

// The policy file for a lid: T2M_FLOOR_POLICY with {shape} replaced.
std::string PolicyPath(int shape) {
  const char* pattern = std::getenv("T2M_FLOOR_POLICY");
  std::string path = pattern && *pattern
                         ? pattern
                         : std::string(T2M_SOURCE_DIR) +
                               "/models/tac2motion_hybrid_{shape}.pt";
  const std::string::size_type at = path.find("{shape}");
  if (at != std::string::npos) path.replace(at, 7, kShapes[shape]);
  return path;
}

// Recorded once per lid; the benchmark threads share it read-only.
const Recorded& Record(int shape) {
  static std::mutex mutex;
  static std::map<int, Recorded> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto found = cache.find(shape);
  if (found != cache.end()) return found->second;
  Recorded& r = cache[shape];
  const std::string policy = PolicyPath(shape);
  const rl::PolicyFileInfo info = rl::ReadPolicyFile(policy);
  rl::ProvideLearnedTactileEncoders();  // the policies' learned encoders
  sim::EnvParams params =
      sim::ParseEnvConfig(info.metadata.env_config, {}, policy);
  if (!info.metadata.encoder_bytes.empty())  // as eval runs it
    params.tactile.encoder = rl::EmbeddedEncoderName(policy);
  r.env = std::make_unique<sim::EnvAssembly>(params);
  params.virtual_torque.mode = sim::VirtualTorqueMode::kOff;
  r.no_vt = std::make_unique<sim::EnvAssembly>(params);
  params.tactile.encoder = "pooled";
  r.pooled = std::make_unique<sim::EnvAssembly>(params);
  r.policy_dt = params.PolicyDt();
  r.physics_steps =
      static_cast<int>(std::lround(r.policy_dt / params.scene.timestep));
  rl::PolicyController controller(policy);
  for (int a = 0; a < kAgents; ++a) {
    const std::unique_ptr<sim::LidEnv> env = r.env->MakeEnv();
    env->Reset(1000 + a);
    std::vector<double> obs(env->layout().obs_dim);
    std::vector<double> action(sim::kNumHandJoints);
    for (int t = 0; t < kSteps; ++t) {
      env->ObservationDouble(obs.data());
      controller.Act(env->layout(), obs.data(), action.data());
      if (t % kEvery == kEvery - 1) {
        r.states.push_back(sim::MakeData(env->model()));
        mj_copyData(r.states.back().get(), env->model(), env->data());
        r.actions.push_back(action);
      }
      const sim::StepResult step = env->Step(action.data());
      if (step.terminated || step.truncated) env->Reset(5000 + a * kSteps + t);
    }
  }
  return r;
}

void Report(benchmark::State& state, const Recorded& r, long steps) {
  state.counters["sim_s_per_s"] = benchmark::Counter(
      double(steps) * r.policy_dt, benchmark::Counter::kIsRate);
  state.SetLabel(kShapes[state.range(0)]);
}

void BM_Floor(benchmark::State& state) {
  const Recorded& r = Record(state.range(0));
  const std::unique_ptr<sim::LidEnv> env = r.env->MakeEnv();
  sim::ModelPtr model(mj_copyModel(nullptr, env->model()));
  sim::DataPtr scratch = sim::MakeData(model.get());
  long steps = 0;
  for (auto _ : state) {
    for (const sim::DataPtr& s : r.states) {
      mj_copyData(scratch.get(), model.get(), s.get());
      for (int k = 0; k < r.physics_steps; ++k)
        mj_step(model.get(), scratch.get());
      ++steps;
    }
  }
  Report(state, r, steps);
}

// The env's policy step and its observation, from each recorded state.
void EnvFromStates(benchmark::State& state, const sim::EnvAssembly& assembly) {
  const Recorded& r = Record(state.range(0));
  const std::unique_ptr<sim::LidEnv> env = assembly.MakeEnv();
  env->Reset(1);
  std::vector<double> obs(env->layout().obs_dim);
  long steps = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < r.states.size(); ++i) {
      mj_copyData(env->mutable_data(), env->model(), r.states[i].get());
      env->Step(r.actions[i].data());
      env->ObservationDouble(obs.data());
      ++steps;
    }
  }
  Report(state, r, steps);
}

void BM_Env(benchmark::State& state) {
  EnvFromStates(state, *Record(state.range(0)).env);
}
void BM_EnvNoVirtualTorque(benchmark::State& state) {
  EnvFromStates(state, *Record(state.range(0)).no_vt);
}
void BM_EnvNoVirtualTorquePooledEncoder(benchmark::State& state) {
  EnvFromStates(state, *Record(state.range(0)).pooled);
}

// The tactile readings alone: the recorded states' kinematics are current.
void BM_Tactile(benchmark::State& state) {
  const Recorded& r = Record(state.range(0));
  const std::unique_ptr<sim::LidEnv> env = r.env->MakeEnv();
  const sim::EnvParams& params = env->params();
  sim::TactileReadings readings;
  readings.Resize(env->tactile().taxels_per_finger);
  long steps = 0;
  for (auto _ : state) {
    for (const sim::DataPtr& s : r.states) {
      sim::ComputeTactile(env->scene(), env->model(), s.get(),
                          params.tactile.epsilon, readings);
      benchmark::DoNotOptimize(readings);
      ++steps;
    }
  }
  Report(state, r, steps);
}

// Each part on 1 and 2 threads (each thread its own env and scratch data),
// timed in wall seconds so that the 2-thread rate is the machine's.
void PerLidAndThreads(benchmark::internal::Benchmark* b) {
  b->DenseRange(0, 2)->Threads(1)->Threads(2)->UseRealTime();
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Floor)->Apply(PerLidAndThreads);
BENCHMARK(BM_EnvNoVirtualTorquePooledEncoder)->Apply(PerLidAndThreads);
BENCHMARK(BM_EnvNoVirtualTorque)->Apply(PerLidAndThreads);
BENCHMARK(BM_Env)->Apply(PerLidAndThreads);
BENCHMARK(BM_Tactile)->Apply(PerLidAndThreads);

}  // namespace
}  // namespace t2m
