#include "hw/sim_hand_node.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "common/math_constants.h"
#include "hw/dds_participant.h"
#include "hw/delay_line.h"
#include "hw/hand_endpoint.h"
#include "hw/loop_timer.h"
#include "hw/messages.h"
#include "sim/sensing/fingertip_pressure.h"
#include "sim/sensing/tactile.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_assembly.h"
#include "sim/task/joint_target_loop.h"
#include "sim/task/training_physics.h"

namespace t2m::hw {
namespace {

using StateWriter = Writer<msg::JointState, msg::JointStatePubSubType>;
using CommandReader = Reader<msg::JointCommand, msg::JointCommandPubSubType>;

constexpr int kStallsLogged = 5;  // the count goes on in the summary

// The latency benchmark's responder: every command is answered at once.
SimHandSummary RunEcho(DdsParticipant& participant, const BridgeConfig& config,
                       const SimHandOptions& options,
                       const std::atomic<bool>& stop) {
  StateWriter state(participant, kJointStateTopic, TopicKind::kStream,
                    config.hand.rate);
  CommandReader commands(participant, kJointCommandTopic, TopicKind::kCommand,
                         config.deploy.rate, 1024);
  SimHandSummary summary;
  msg::JointState reply;
  const auto begin = std::chrono::steady_clock::now();
  uint64_t seq = 0;
  while (!stop) {
    if (options.duration > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
                .count() > options.duration)
      break;
    if (!commands.WaitForData(0.1)) continue;
    for (const msg::JointCommand& c : commands.Drain()) {
      FillHeader(reply.header(), ++seq);
      reply.last_command_seq(c.header().seq());
      state.Write(reply);
      ++summary.loop.ticks;
    }
  }
  return summary;
}

}  // namespace

std::string SimHandSummary::Describe() const {
  char revolution[32] = "none";
  if (first_revolution_s >= 0)
    std::snprintf(revolution, sizeof(revolution), "at %.3f s",
                  first_revolution_s);
  char left[32] = "never";
  if (left_running_s >= 0)
    std::snprintf(left, sizeof(left), "at %.3f s", left_running_s);
  char text[720];
  std::snprintf(
      text, sizeof(text),
      "%s; commands accepted %llu, rejected %llu (malformed %llu, "
      "non-finite %llu, stale %llu, out of order %llu, e-stopped %llu, "
      "out of range %llu), "
      "clamped %llu, rate limited %llu, watchdog trips %llu; final mode %s; "
      "lid rotation %.3f rad, %.3f rad in %.2f s running, first revolution "
      "%s, left running %s; physics resets %d; dropped by the link %llu",
      loop.Describe("ticks").c_str(), (unsigned long long)counters.accepted,
      (unsigned long long)counters.rejected(),
      (unsigned long long)counters.rejected_malformed,
      (unsigned long long)counters.rejected_non_finite,
      (unsigned long long)counters.rejected_stale,
      (unsigned long long)counters.rejected_out_of_order,
      (unsigned long long)counters.rejected_estopped,
      (unsigned long long)counters.rejected_out_of_range,
      (unsigned long long)counters.clamped,
      (unsigned long long)counters.rate_limited,
      (unsigned long long)counters.watchdog_trips, HandModeName(final_mode),
      lid_rotation, running_rotation, running_seconds, revolution, left,
      physics_resets, (unsigned long long)commands_dropped);
  std::string stall_text;
  if (publish_stalls > 0) {
    char stalls[96];
    std::snprintf(stalls, sizeof(stalls),
                  "; publishing stalled %d ticks (longest %.3f s)",
                  publish_stalls, longest_publish_stall_s);
    stall_text = stalls;
  }
  std::string noise;
  if (joint_noise_std > 0) {
    char n[64];
    std::snprintf(n, sizeof(n), "; joint measurement noise %.3f rad",
                  joint_noise_std);
    noise = n;
  }
  return std::string(text) + stall_text + "; physics " + physics + noise;
}

SimHandSummary RunSimHand(const BridgeConfig& config, const sim::EnvParams& env,
                          const SimHandOptions& options,
                          const std::atomic<bool>& stop) {
  ValidateBridgeConfig(config);
  DdsParticipant participant(config.dds, "t2m_hwsim");
  if (options.echo) return RunEcho(participant, config, options, stop);

  const double rate = config.hand.rate;
  HandEndpoint hand(participant, config, "hwsim");
  hand.SetLink(options.link, rate);
  Writer<msg::TactileState, msg::TactileStatePubSubType> tactile_writer(
      participant, kTactileTopic, TopicKind::kStream, rate);
  Writer<msg::LidState, msg::LidStatePubSubType> lid_writer(
      participant, kLidTopic, TopicKind::kStream, rate);

  // The scene, started in the env's pre-grasp with the lid at rest.
  // hwsim serves raw readings, so any encoder will do for the assembly.
  const sim::EnvAssembly assembly(env, sim::MakeTactileEncoder("pooled", 1));
  const sim::Scene& scene = assembly.scene();
  sim::ModelPtr trained;  // a randomized reality's copy of the model
  std::string physics = "nominal";
  if (options.randomize_physics) {
    trained = sim::CopyModel(scene.model());
    physics = sim::DrawTrainingPhysics(scene, env.randomization,
                                       options.physics_seed, trained.get())
                  .Describe();
    spdlog::info("hwsim: training physics (seed {}): {}", options.physics_seed,
                 physics);
  }
  if (!(options.joint_noise_std >= 0 && std::isfinite(options.joint_noise_std)))
    throw std::invalid_argument("hwsim: joint noise std " +
                                std::to_string(options.joint_noise_std) +
                                " rad: expected a finite value >= 0");
  if (options.joint_noise_std > 0)
    spdlog::info("hwsim: joint measurement noise {} rad (seed {})",
                 options.joint_noise_std, options.physics_seed);
  const mjModel* m = trained ? trained.get() : scene.model();
  sim::DataPtr data = sim::MakeData(m);
  const sim::SceneIndex& index = scene.index();
  const sim::JointValues& pregrasp = assembly.pregrasp();
  auto reset_physics = [&] {
    scene.Reset(m, data.get());
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      data->qpos[index.joint_qpos[j]] = pregrasp[j];
    scene.WriteTargets(pregrasp, data.get());
    data->qpos[index.lid_qpos] = options.lid_angle;
    mj_forward(m, data.get());
  };
  reset_physics();
  const int substeps = std::max(
      1, static_cast<int>(std::lround(1.0 / (rate * m->opt.timestep))));

  sim::JointValues measured{};
  // The joint loop the env runs between policy steps (control.joint_ema).
  sim::JointTargetLoop joint_loop(options.joint_ema >= 0 ? options.joint_ema
                                                         : config.hand.ema);
  joint_loop.Reset(pregrasp);
  auto measure = [&] {
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      measured[j] = data->qpos[index.joint_qpos[j]];
  };
  measure();
  hand.Reset(measured);
  sim::TactileReadings tactile;
  tactile.Resize(scene.taxels_per_finger());
  // The pressure sensors' noise (tactile.pressure_noise), reproducible.
  std::mt19937_64 sensor_rng(0x5e75);
  std::normal_distribution<double> sensor_noise(0.0, 1.0);
  // The joints' measurement noise, its own stream so that it does not shift
  // the pressure noise's; the hand's safety acts on the true positions.
  // Its own distribution object too: libstdc++'s normal_distribution caches
  // every second value, so a shared one would interleave the two streams.
  std::mt19937_64 joint_rng(options.physics_seed * 0x9e3779b97f4a7c15ull + 1);
  std::normal_distribution<double> joint_noise(0.0, 1.0);
  std::array<double, sim::kNumFingers> pad_force{};

  // What one tick measures; the link publishes it late and/or decimated.
  struct Snapshot {
    HandReading reading;
    msg::TactileState tactile;
    double lid_angle = 0, lid_velocity = 0;
  };
  DelayLine<Snapshot> state_delay(options.link.StateDelayTicks(rate));
  const int state_every = options.link.StateEveryTicks(rate);
  Snapshot now;
  now.tactile.fingers().resize(sim::kNumFingers);
  msg::LidState lid_msg;

  SimHandSummary summary;
  summary.physics = physics;
  summary.joint_noise_std = options.joint_noise_std;
  const double lid_start = scene.LidAngle(data.get());
  int64_t running_since = -1;  // tick of the first running tick
  int64_t running_ticks = 0;
  double lid_before = lid_start;
  LoopTimer timer(rate);
  const int64_t max_ticks =
      options.duration > 0 ? static_cast<int64_t>(options.duration * rate) : -1;
  while (!stop && (max_ticks < 0 || timer.ticks() < max_ticks)) {
    timer.Wait();
    const sim::JointValues& applied = hand.Update(measured);
    const bool running = hand.safety().mode() == HandMode::kRunning;
    const bool was_running = running_ticks > 0 && summary.left_running_s < 0;
    // Running smooths the controller's steps; idle, holding and e-stopped
    // keep the joints' current targets exactly (no force step).
    if (running) joint_loop.Tick(applied);
    if (running && running_since < 0) running_since = timer.ticks();
    if (running) {
      ++running_ticks;
      summary.left_running_s = -1;
    } else if (was_running) {
      summary.left_running_s = (timer.ticks() - running_since) / rate;
    }
    scene.WriteTargets(joint_loop.command(), data.get());
    for (int s = 0; s < substeps; ++s) {
      mj_step(m, data.get());
      scene.LimitLidSpeed(data.get());  // lid.max_speed, as the env's step
    }
    bool broken = false;
    for (int i = 0; i < m->nq && !broken; ++i)
      broken = !std::isfinite(data->qpos[i]);
    if (broken) {
      ++summary.physics_resets;
      spdlog::error("hwsim: physics diverged (NaN); reset #{} to the pre-grasp",
                    summary.physics_resets);
      reset_physics();
      measure();
      lid_before = scene.LidAngle(data.get());  // the reset is no rotation
      joint_loop.Reset(pregrasp);
      hand.safety().Fault(measured);  // a real hand would fault, too
    }
    // After mj_step the contacts and their forces are the same step's.
    sim::FingertipNormalForces(scene, m, data.get(), pad_force);
    measure();
    const double lid_now = scene.LidAngle(data.get());
    if (running) summary.running_rotation += lid_now - lid_before;
    lid_before = lid_now;
    if (running_since >= 0 && summary.first_revolution_s < 0 &&
        scene.LidAngle(data.get()) - lid_start >= common::kTwoPi)
      summary.first_revolution_s = (timer.ticks() + 1 - running_since) / rate;
    mj_kinematics(m, data.get());
    sim::ComputeTactile(scene, m, data.get(), env.tactile.epsilon, tactile);

    HandReading& reading = now.reading;
    reading.position = measured;
    if (options.joint_noise_std > 0)
      for (double& q : reading.position)
        q += options.joint_noise_std * joint_noise(joint_rng);
    reading.target = joint_loop.command();
    for (int j = 0; j < sim::kNumHandJoints; ++j) {
      reading.velocity[j] = data->qvel[index.joint_dof[j]];
      reading.effort[j] = scene.JointTorque(data.get(), j);
    }
    const int k = scene.taxels_per_finger();
    for (int f = 0; f < sim::kNumFingers; ++f) {
      msg::FingerTactile& ft = now.tactile.fingers()[f];
      ft.finger(sim::FingerCode(static_cast<sim::Finger>(f)));
      ft.distance().assign(tactile.distance.begin() + f * k,
                           tactile.distance.begin() + (f + 1) * k);
      ft.grasp_quality(tactile.grasp_quality[f]);
      const sim::PressureSensorParams& sensor = env.tactile.pressure;
      ft.pressure(sim::PressureReading(
          pad_force[f], sensor.noise_std * sensor_noise(sensor_rng), sensor));
    }
    now.lid_angle = scene.LidAngle(data.get());
    now.lid_velocity = scene.LidVelocity(data.get());
    const Snapshot* due = state_delay.Push(now);
    const auto publish_begin = std::chrono::steady_clock::now();
    if (due && timer.ticks() % state_every == 0) {
      hand.Publish(due->reading);
      const uint64_t seq = hand.state_seq();  // tactile and lid share it
      msg::TactileState tactile_msg = due->tactile;
      FillHeader(tactile_msg.header(), seq);
      tactile_writer.Write(tactile_msg);
      FillHeader(lid_msg.header(), seq);
      lid_msg.angle(due->lid_angle);
      lid_msg.velocity(due->lid_velocity);
      lid_writer.Write(lid_msg);
    }
    // A write that blocks stalls the loop and with it the watchdog: Fast
    // DDS 2.9 waits up to 1 s per write on a killed peer's shared memory.
    const double publish_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                      publish_begin)
            .count();
    if (publish_s > 1.0 / rate) {
      if (summary.publish_stalls++ < kStallsLogged)
        spdlog::warn(
            "hwsim: publishing stalled the hand loop {:.3f} s at tick {} (a "
            "DDS write blocked; dds.shared_memory with a killed peer?)",
            publish_s, timer.ticks());
      summary.longest_publish_stall_s =
          std::max(summary.longest_publish_stall_s, publish_s);
    }
    timer.EndCycle();
  }
  summary.loop = timer.Stats();
  summary.counters = hand.safety().counters();
  summary.final_mode = hand.safety().mode();
  summary.lid_rotation = scene.LidAngle(data.get()) - lid_start;
  summary.commands_dropped = hand.commands_dropped();
  summary.running_seconds = running_ticks / rate;
  return summary;
}

}  // namespace t2m::hw
