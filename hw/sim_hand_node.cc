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
#include "sim/task/hand_plant.h"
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
                         kSlowestControllerRate, 1024);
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

SimHandSummary RunSimHand(const BridgeConfig& given, const sim::EnvParams& env,
                          const SimHandOptions& options,
                          const std::atomic<bool>& stop) {
  // One clock: the hand loop is the env's joint loop, tick for tick.
  const double env_rate = env.JointLoopRate();
  if (given.hand.rate > 0 && std::abs(given.hand.rate - env_rate) > 1e-6) {
    char text[256];
    std::snprintf(text, sizeof(text),
                  "hwsim: hand.rate %g Hz, but the simulated hand's joint "
                  "loop is the env's, 1/(scene.timestep x control.substeps) "
                  "= %g Hz; set hand.rate: 0 (the env's)",
                  given.hand.rate, env_rate);
    throw std::invalid_argument(text);
  }
  const BridgeConfig config =
      WithResolvedRates(given, env_rate, env.PolicyRate());
  ValidateBridgeConfig(config);
  DdsParticipant participant(config.dds, "t2m_hwsim");
  if (options.echo) return RunEcho(participant, config, options, stop);

  const double rate = config.hand.rate;
  HandEndpoint hand(participant, config, "hwsim");
  hand.SetLink(options.link, rate);
  hand.SetIdentity({sim::HandActuationName(env.scene.hand.actuation), rate,
                    options.reality});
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
  // The env's plant: its joint loop (control.joint_ema under --policy),
  // physics substeps, lid speed cap and virtual torque.
  sim::HandPlant plant(
      scene, env, m,
      options.joint_ema >= 0 ? options.joint_ema : config.hand.ema);
  mjData* data = plant.data();
  const sim::SceneIndex& index = scene.index();
  const sim::JointValues& pregrasp = assembly.pregrasp();
  auto reset_physics = [&] {
    scene.Reset(m, data);
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      data->qpos[index.joint_qpos[j]] = pregrasp[j];
    scene.WriteTargets(pregrasp, data);
    data->qpos[index.lid_qpos] = options.lid_angle;
    mj_forward(m, data);
    plant.Reset(pregrasp);
  };
  reset_physics();
  if (plant.virtual_torque())
    spdlog::info("hwsim: virtual torque on (the env's soft-finger patches)");

  sim::JointValues measured{};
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
  const double lid_start = scene.LidAngle(data);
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
    // keep the joints' current commands exactly (no force step).
    if (running)
      plant.Tick(applied, /*measure_pads=*/true);
    else
      plant.Hold(/*measure_pads=*/true);
    if (running && running_since < 0) running_since = timer.ticks();
    if (running) {
      ++running_ticks;
      summary.left_running_s = -1;
    } else if (was_running) {
      summary.left_running_s = (timer.ticks() - running_since) / rate;
    }
    if (const char* failure = plant.PhysicsFailure()) {
      ++summary.physics_resets;
      spdlog::error("hwsim: physics failed ({}); reset #{} to the pre-grasp",
                    failure, summary.physics_resets);
      reset_physics();
      measure();
      lid_before = scene.LidAngle(data);  // the reset is no rotation
      hand.safety().Fault(measured);      // a real hand would fault, too
    }
    const std::array<double, sim::kNumFingers>& pad_force = plant.pad_force();
    measure();
    const double lid_now = scene.LidAngle(data);
    if (running) summary.running_rotation += lid_now - lid_before;
    lid_before = lid_now;
    if (running_since >= 0 && summary.first_revolution_s < 0 &&
        lid_now - lid_start >= common::kTwoPi)
      summary.first_revolution_s = (timer.ticks() + 1 - running_since) / rate;
    // The plant's last step1 left the kinematics current.
    sim::ComputeTactile(scene, m, data, env.tactile.epsilon, tactile);

    HandReading& reading = now.reading;
    reading.position = measured;
    if (options.joint_noise_std > 0)
      for (double& q : reading.position)
        q += options.joint_noise_std * joint_noise(joint_rng);
    reading.target = plant.command();
    for (int j = 0; j < sim::kNumHandJoints; ++j) {
      reading.velocity[j] = data->qvel[index.joint_dof[j]];
      reading.effort[j] = scene.JointTorque(data, j);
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
    now.lid_angle = lid_now;
    now.lid_velocity = scene.LidVelocity(data);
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
  summary.lid_rotation = scene.LidAngle(data) - lid_start;
  summary.commands_dropped = hand.commands_dropped();
  summary.running_seconds = running_ticks / rate;
  return summary;
}

}  // namespace t2m::hw
