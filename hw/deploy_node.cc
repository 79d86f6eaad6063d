#include "hw/deploy_node.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "hw/dds_participant.h"
#include "hw/hand_contract.h"
#include "hw/joint_state_reading.h"
#include "hw/loop_timer.h"
#include "hw/messages.h"
#include "sim/scene/scene.h"
#include "sim/sensing/kinematic_tactile.h"
#include "sim/sensing/tactile.h"
#include "sim/task/action_pipeline.h"
#include "sim/task/actor_tactile.h"
#include "sim/task/observation_layout.h"

namespace t2m::hw {
namespace {

// A pressure policy reads only the pads' pressure: a hand may then send no
// taxel distances (the real hand's PST through ros-adapter).
void ReadTactile(const msg::TactileState& t, const sim::TactileParams& tactile,
                 sim::TactileReadings* readings) {
  const bool pressure_only =
      tactile.observation == sim::TactileObservation::kPressure;
  const int k = readings->taxels_per_finger;
  if (t.fingers().size() != sim::kNumFingers)
    throw std::runtime_error("deploy: tactile state has " +
                             std::to_string(t.fingers().size()) +
                             " fingers, expected 5");
  for (const msg::FingerTactile& ft : t.fingers()) {
    int f = -1;
    for (int i = 0; i < sim::kNumFingers; ++i)
      if (ft.finger() ==
          std::string(sim::FingerCode(static_cast<sim::Finger>(i))))
        f = i;
    const bool no_taxels = pressure_only && ft.distance().empty();
    if (f < 0 || (!no_taxels && static_cast<int>(ft.distance().size()) != k))
      throw std::runtime_error(
          "deploy: tactile for finger '" + ft.finger().to_string() + "' has " +
          std::to_string(ft.distance().size()) +
          " taxels; the policy was trained with " + std::to_string(k));
    std::copy(ft.distance().begin(), ft.distance().end(),
              readings->distance.begin() + f * k);
    if (!std::isfinite(ft.pressure()))
      throw std::runtime_error("deploy: tactile for finger '" +
                               ft.finger().to_string() +
                               "' has a non-finite pressure");
    readings->pressure[f] = std::clamp(ft.pressure(), 0.0, 1.0);
  }
  sim::TactileFromDistances(tactile.epsilon, *readings);  // as the env's
}

}  // namespace

std::string DeploySummary::Describe() const {
  char text[400];
  std::snprintf(
      text, sizeof(text),
      "%s; %lld commands sent; %lld cycles without fresh "
      "state, oldest state used %.1f ms; hand %s, %llu commands rejected by "
      "the hand%s",
      loop.Describe("cycles").c_str(), static_cast<long long>(commands_sent),
      static_cast<long long>(stale_state_cycles), 1e3 * max_state_age,
      HandModeName(last_hand_mode), (unsigned long long)hand_rejected,
      lid_seen ? (std::string("; lid rotation ") +
                  std::to_string(lid_rotation) + " rad")
                     .c_str()
               : "");
  return hand.empty() ? std::string(text) : std::string(text) + "; " + hand;
}

BridgeConfig ResolveDeployRates(const BridgeConfig& config,
                                const sim::EnvParams& env,
                                bool allow_rate_mismatch) {
  const double policy_rate = env.PolicyRate();
  const double asked = config.deploy.rate;
  if (asked > 0 && std::abs(asked - policy_rate) > 1e-6 &&
      !allow_rate_mismatch) {
    char text[320];
    std::snprintf(text, sizeof(text),
                  "deploy: deploy.rate %g Hz, but the policy acts at %g Hz "
                  "(the rate it trained at); leave deploy.rate at 0 (the "
                  "policy's) or pass --allow-rate-mismatch",
                  asked, policy_rate);
    throw std::invalid_argument(text);
  }
  return WithResolvedRates(config, env.JointLoopRate(), policy_rate);
}

DeploySummary RunDeploy(const BridgeConfig& given,
                        const sim::EnvAssembly& assembly,
                        sim::Controller& controller,
                        const DeployOptions& options,
                        const std::atomic<bool>& stop) {
  const sim::EnvParams& env = assembly.params();
  const BridgeConfig config =
      ResolveDeployRates(given, env, options.allow_rate_mismatch);
  const std::shared_ptr<const sim::TactileEncoder>& encoder =
      assembly.encoder();
  ValidateBridgeConfig(config);
  const double rate = config.deploy.rate;
  DdsParticipant participant(config.dds, "t2m_deploy");
  Reader<msg::JointState, msg::JointStatePubSubType> states(
      participant, kJointStateTopic, TopicKind::kStream, config.hand.rate);
  Reader<msg::TactileState, msg::TactileStatePubSubType> tactiles(
      participant, kTactileTopic, TopicKind::kStream, config.hand.rate);
  Reader<msg::LidState, msg::LidStatePubSubType> lids(
      participant, kLidTopic, TopicKind::kStream, config.hand.rate);
  Reader<msg::HandStatus, msg::HandStatusPubSubType> statuses(
      participant, kStatusTopic, TopicKind::kLatched, 10);
  Writer<msg::JointCommand, msg::JointCommandPubSubType> commands(
      participant, kJointCommandTopic, TopicKind::kCommand, rate);

  // What the env would know: the layout, the encoder, the lid's centre.
  const sim::Scene& scene = assembly.scene();
  const sim::ObservationLayout& layout = assembly.layout();
  const int k = scene.taxels_per_finger();
  double lid_center[3];
  {
    sim::DataPtr scratch = sim::MakeData(scene.model());
    scene.Reset(scene.model(), scratch.get());
    mju_copy3(lid_center, scratch->xpos + 3 * scene.index().lid_body);
  }

  spdlog::info("deploy: waiting for the hand on domain {} ...",
               config.dds.domain_id);
  msg::JointState state;
  msg::TactileState tactile_msg;
  const bool hand_tactile = config.deploy.tactile == TactileSource::kHand;
  if (!hand_tactile &&
      env.tactile.observation == sim::TactileObservation::kPressure)
    throw std::runtime_error(
        "deploy: the policy reads fingertip pressure, which --tactile "
        "kinematic cannot estimate (no forces in a kinematic model); use "
        "--tactile hand with a hand that sends pressure");
  const std::string timeout = std::to_string(config.deploy.state_timeout);
  if (!states.WaitForData(config.deploy.state_timeout))
    throw std::runtime_error(
        "deploy: no joint state from a hand on domain " +
        std::to_string(config.dds.domain_id) + " within " + timeout +
        " s (is `tac2motion hwsim` or `ros-adapter` running with the same "
        "bridge config?)");
  if (hand_tactile && !tactiles.WaitForData(config.deploy.state_timeout))
    throw std::runtime_error(
        "deploy: the hand sends joint states but no tactile within " + timeout +
        " s; a hand without the simulated taxels (the real Shadow Hand "
        "through ros-adapter) needs --tactile kinematic");
  states.TakeLatest(&state);
  if (hand_tactile) tactiles.TakeLatest(&tactile_msg);
  // The hand's status is latched: it says what the hand is before we drive.
  msg::HandStatus announced;
  if (statuses.WaitForData(std::min(1.0, config.deploy.state_timeout)) &&
      statuses.TakeLatest(&announced)) {
    CheckHandContract(announced, env,
                      {options.check_actuation, options.allow_rate_mismatch});
    if (const std::string hand = DescribeHand(announced); !hand.empty())
      spdlog::info("deploy: the hand is a {}", hand);
  }

  sim::JointValues q{}, qd{};
  ReadJointState(state, &q, &qd);
  // The env's policy side; its randomization only with --training-noise.
  sim::RandomizationParams policy_side = env.randomization;
  if (!options.training_noise) {
    policy_side.action_noise = false;
    policy_side.action_latency = policy_side.action_drop = 0;
    policy_side.frame_latency = policy_side.observation_noise_std = 0;
  } else {
    spdlog::info(
        "deploy: the env's policy-side randomization (action noise {}, "
        "action latency {}, frame latency {}, drops {}; seed {})",
        policy_side.action_noise ? policy_side.action_noise_std : 0.0,
        policy_side.action_latency, policy_side.frame_latency,
        policy_side.action_drop, options.noise_seed);
  }
  sim::ActionPipeline actions(env.control, policy_side);
  std::mt19937_64 noise_rng(options.noise_seed);
  std::normal_distribution<double> noise_normal(0.0, 1.0);
  // The targets start at the hand's set points, as the env's start at the
  // pre-grasp: a noisy encoder reading must not become a step command.
  actions.Reset(StartTargets(state, q));
  controller.Reset(sim::ControlContextFor(env, config.deploy.rate));
  sim::TactileReadings readings;
  readings.Resize(k);
  // Without the hand's taxels: the model's, lid held at its start angle.
  sim::KinematicTactile kinematic(scene, env.tactile.epsilon);
  if (!hand_tactile)
    spdlog::info(
        "deploy: taxel signals from the joint positions and the lid's model "
        "(lid assumed at its start angle)");
  std::vector<double> embedding(encoder->dim()), obs(layout.obs_dim);
  std::vector<double> shown(layout.obs_dim);  // what the actor sees
  bool have_frame = false;
  sim::JointValues action{};
  const std::vector<std::string> names = CommandJointNames(config.hand.kind);
  msg::JointCommand command;
  command.mode(msg::COMMAND_POSITION);
  for (const std::string& n : names) command.name().emplace_back(n);

  std::ostringstream log;
  const bool logging = !options.log_path.empty();
  log.precision(6);
  log << "time,cycle,state_seq,state_age_ms,hand_mode,lid_angle";
  for (const auto& joint : sim::kHandJoints) log << "," << joint.name;
  log << "\n";

  DeploySummary summary;
  double lid_first = 0, lid_last = 0;
  uint64_t last_state_seq = 0;
  msg::LidState lid;
  msg::HandStatus status;
  const std::string own_id = WriterIdText(commands.id());
  LoopTimer timer(rate);
  const int64_t max_cycles =
      options.duration > 0 ? static_cast<int64_t>(options.duration * rate) : -1;
  while (!stop && (max_cycles < 0 || timer.ticks() < max_cycles)) {
    timer.Wait();
    if (states.TakeLatest(&state)) ReadJointState(state, &q, &qd);
    if (!hand_tactile)
      kinematic.Estimate(q, 0.0, readings);
    else if (tactiles.TakeLatest(&tactile_msg))
      ReadTactile(tactile_msg, env.tactile, &readings);
    if (state.header().seq() == last_state_seq) ++summary.stale_state_cycles;
    last_state_seq = state.header().seq();
    const double age = (static_cast<double>(NowNs()) -
                        static_cast<double>(state.header().stamp_ns())) *
                       1e-9;
    summary.max_state_age = std::max(summary.max_state_age, age);
    if (lids.TakeLatest(&lid)) {
      if (!summary.lid_seen) lid_first = lid.angle();
      summary.lid_seen = true;
      lid_last = lid.angle();
    }
    if (statuses.TakeLatest(&status)) {
      summary.hand = DescribeHand(status);
      // Our commands reach the hand from the first cycle: once the hand
      // has had the watchdog's time to hand itself over, a status naming
      // someone else means it refuses us.
      if (const std::string other = OtherController(status, own_id);
          !other.empty() &&
          timer.ticks() >
              static_cast<int64_t>(
                  rate * (2 * config.hand.safety.watchdog_timeout + 0.2)))
        throw std::runtime_error(
            "deploy: the hand refuses our commands: controller " + other +
            " drives it (one controller per hand); stop it first");
      summary.last_hand_mode = FromMessage(status.mode());
      summary.hand_rejected =
          status.rejected_malformed() + status.rejected_non_finite() +
          status.rejected_stale() + status.rejected_out_of_order() +
          status.rejected_estopped() + status.rejected_out_of_range() +
          status.rejected_other_controller();
    }

    sim::ApplyActorTactileView(env.tactile, readings);  // as the env's actor
    encoder->Encode(readings, embedding.data());
    sim::ActorInputs in;
    in.joint_position = q.data();
    in.joint_velocity = qd.data();
    in.previous_target = actions.targets().data();
    in.tactile = embedding.data();
    in.lid_center = lid_center;
    sim::WriteActorObservation(layout, in, obs.data());
    // Frame latency and observation noise, as the env's Sense() has them.
    if (policy_side.observation_noise_std > 0)
      for (double& v : obs)
        v += policy_side.observation_noise_std * noise_normal(noise_rng);
    const bool late = policy_side.frame_latency > 0 &&
                      std::uniform_real_distribution<double>(0, 1)(noise_rng) <
                          policy_side.frame_latency;
    if (!late || !have_frame) shown = obs;
    have_frame = true;
    controller.Act(layout, shown.data(), action.data());
    const sim::JointValues& targets =
        actions.Apply(action.data(), noise_rng, noise_normal);

    command.header().stamp_ns(NowNs());
    command.header().seq(static_cast<uint64_t>(timer.ticks()));
    command.position() = TargetsToCommand(config.hand.kind, targets);
    commands.Write(command);
    ++summary.commands_sent;

    // Kept only when asked for: 60 Hz for 30 min is ~30 MB (the soak's
    // resident-memory growth, benchmarks/soak.py, until it was).
    if (logging) {
      log << timer.ticks() / rate << "," << timer.ticks() << ","
          << state.header().seq() << "," << 1e3 * age << ","
          << HandModeName(summary.last_hand_mode) << "," << lid_last;
      for (double t : targets) log << "," << t;
      log << "\n";
    }
    timer.EndCycle();
  }
  summary.loop = timer.Stats();
  summary.lid_rotation = lid_last - lid_first;
  if (logging) common::WriteFileAtomically(options.log_path, log.str());
  return summary;
}

}  // namespace t2m::hw
