#include "hw/sim_hand_node.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

#include "hw/dds_participant.h"
#include "hw/hand_endpoint.h"
#include "hw/loop_timer.h"
#include "hw/messages.h"
#include "sim/sensing/tactile.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_assembly.h"
#include "sim/task/joint_target_loop.h"

namespace t2m::hw {
namespace {

using StateWriter = Writer<msg::JointState, msg::JointStatePubSubType>;
using CommandReader = Reader<msg::JointCommand, msg::JointCommandPubSubType>;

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
  char text[512];
  std::snprintf(
      text, sizeof(text),
      "%s; commands accepted %llu, rejected %llu (malformed %llu, "
      "non-finite %llu, stale %llu, out of order %llu, e-stopped %llu, "
      "out of range %llu), "
      "clamped %llu, rate limited %llu, watchdog trips %llu; final mode %s; "
      "lid rotation %.3f rad; physics resets %d",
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
      lid_rotation, physics_resets);
  return text;
}

SimHandSummary RunSimHand(const BridgeConfig& config, const sim::EnvParams& env,
                          const SimHandOptions& options,
                          const std::atomic<bool>& stop) {
  ValidateBridgeConfig(config);
  DdsParticipant participant(config.dds, "t2m_hwsim");
  if (options.echo) return RunEcho(participant, config, options, stop);

  const double rate = config.hand.rate;
  HandEndpoint hand(participant, config, "hwsim");
  Writer<msg::TactileState, msg::TactileStatePubSubType> tactile_writer(
      participant, kTactileTopic, TopicKind::kStream, rate);
  Writer<msg::LidState, msg::LidStatePubSubType> lid_writer(
      participant, kLidTopic, TopicKind::kStream, rate);

  // The scene, started in the env's pre-grasp with the lid at rest.
  // hwsim serves raw readings, so any encoder will do for the assembly.
  const sim::EnvAssembly assembly(env, sim::MakeTactileEncoder("pooled", 1));
  const sim::Scene& scene = assembly.scene();
  const mjModel* m = scene.model();
  sim::DataPtr data = sim::MakeData(m);
  const sim::SceneIndex& index = scene.index();
  const sim::JointValues& pregrasp = assembly.pregrasp();
  auto reset_physics = [&] {
    scene.Reset(m, data.get());
    for (int j = 0; j < sim::kNumHandJoints; ++j) {
      data->qpos[index.joint_qpos[j]] = pregrasp[j];
      data->ctrl[index.actuator[j]] = pregrasp[j];
    }
    data->qpos[index.lid_qpos] = options.lid_angle;
    mj_forward(m, data.get());
  };
  reset_physics();
  const int substeps = std::max(
      1, static_cast<int>(std::lround(1.0 / (rate * m->opt.timestep))));

  sim::JointValues measured{};
  // The joint loop the env runs between policy steps (control.joint_ema).
  sim::JointTargetLoop joint_loop(config.hand.ema);
  joint_loop.Reset(pregrasp);
  auto measure = [&] {
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      measured[j] = data->qpos[index.joint_qpos[j]];
  };
  measure();
  hand.Reset(measured);
  sim::TactileReadings tactile;
  tactile.Resize(scene.taxels_per_finger());

  HandReading reading;
  msg::TactileState tactile_msg;
  tactile_msg.fingers().resize(sim::kNumFingers);
  msg::LidState lid_msg;

  SimHandSummary summary;
  const double lid_start = scene.LidAngle(data.get());
  LoopTimer timer(rate);
  const int64_t max_ticks =
      options.duration > 0 ? static_cast<int64_t>(options.duration * rate) : -1;
  while (!stop && (max_ticks < 0 || timer.ticks() < max_ticks)) {
    timer.Wait();
    const sim::JointValues& applied = hand.Update(measured);
    const bool running = hand.safety().mode() == HandMode::kRunning;
    // Running smooths the controller's steps; idle, holding and e-stopped
    // keep the joints' current targets exactly (no force step).
    if (running) joint_loop.Tick(applied);
    const sim::JointValues& smoothed = joint_loop.command();
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      data->ctrl[index.actuator[j]] = smoothed[j];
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
      joint_loop.Reset(pregrasp);
      hand.safety().Fault(measured);  // a real hand would fault, too
    }
    measure();
    mj_kinematics(m, data.get());
    sim::ComputeTactile(scene, m, data.get(), env.tactile.epsilon, tactile);

    reading.position = measured;
    reading.target = joint_loop.command();
    for (int j = 0; j < sim::kNumHandJoints; ++j) {
      reading.velocity[j] = data->qvel[index.joint_dof[j]];
      reading.effort[j] = data->actuator_force[index.actuator[j]];
    }
    hand.Publish(reading);
    const uint64_t seq = hand.state_seq();  // tactile and lid share it
    FillHeader(tactile_msg.header(), seq);
    const int k = scene.taxels_per_finger();
    for (int f = 0; f < sim::kNumFingers; ++f) {
      msg::FingerTactile& ft = tactile_msg.fingers()[f];
      ft.finger(sim::FingerCode(static_cast<sim::Finger>(f)));
      ft.distance().assign(tactile.distance.begin() + f * k,
                           tactile.distance.begin() + (f + 1) * k);
      ft.grasp_quality(tactile.grasp_quality[f]);
    }
    tactile_writer.Write(tactile_msg);
    FillHeader(lid_msg.header(), seq);
    lid_msg.angle(scene.LidAngle(data.get()));
    lid_msg.velocity(scene.LidVelocity(data.get()));
    lid_writer.Write(lid_msg);
    timer.EndCycle();
  }
  summary.loop = timer.Stats();
  summary.counters = hand.safety().counters();
  summary.final_mode = hand.safety().mode();
  summary.lid_rotation = scene.LidAngle(data.get()) - lid_start;
  return summary;
}

}  // namespace t2m::hw
