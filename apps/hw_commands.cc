// The DDS bridge's commands: `hwsim` (the simulated hand), `deploy` (a
// controller against a hand), `hwping` (round-trip latency) and `estop`.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include "apps/bridge_options.h"
#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_choice.h"
#include "apps/output_paths.h"
#include "apps/stop_signal.h"
#include "common/atomic_file.h"
#include "hw/dds_participant.h"
#include "hw/deploy_node.h"
#include "hw/joint_map.h"
#include "hw/loop_timer.h"
#include "hw/messages.h"
#include "hw/reality.h"
#include "hw/sim_hand_node.h"
#include "sim/scene/scene_params.h"
#include "sim/task/env_config.h"

namespace t2m::apps {
namespace {

struct HwsimOptions {
  BridgeOptions bridge;
  hw::SimHandOptions sim;
  std::string summary;
  std::string reality;  // configs/reality/*.yaml
  std::string policy;   // simulate the env this policy trained on
};

void RunHwsim(const HwsimOptions& o) {
  CheckOutputs({{"--summary", o.summary}}, {{"--bridge", o.bridge.bridge},
                                            {"--config", o.bridge.config},
                                            {"--reality", o.reality},
                                            {"--policy", o.policy}});
  const hw::BridgeConfig bridge = o.bridge.Bridge();
  hw::SimHandOptions sim = o.sim;
  std::vector<std::string> overrides = o.bridge.overrides;
  hw::Reality reality;
  if (!o.reality.empty()) {
    reality = hw::LoadReality(o.reality);
    // The reality's values win over --set: they define it.
    overrides.insert(overrides.end(), reality.env_overrides.begin(),
                     reality.env_overrides.end());
    sim.link = reality.link;
    sim.randomize_physics = reality.randomize;
    sim.reality = reality.name;
    spdlog::info("hwsim: reality '{}': {}", reality.name, reality.description);
  }
  ControllerChoice env_of;
  env_of.policy = o.policy;
  env_of.any_task = true;  // the hand is what it is; deploy checks the task
  // The hand's actuation is the reality's, whatever the policy trained on:
  // it is set after the policy's env (where it is an interface key).
  std::vector<std::string> hand_overrides;
  if (!o.policy.empty()) {
    for (auto it = overrides.begin(); it != overrides.end();) {
      if (it->rfind("hand.actuation=", 0) == 0) {
        hand_overrides.push_back(*it);
        it = overrides.erase(it);
      } else {
        ++it;
      }
    }
  }
  sim::EnvParams env =
      o.policy.empty()
          ? sim::LoadEnvConfigForLid(o.bridge.config, overrides, o.bridge.lid)
          : EnvParamsFor(env_of, o.bridge.config, overrides, o.bridge.lid);
  for (const std::string& h : hand_overrides)
    env.scene.hand.actuation = sim::ParseHandActuation(h.substr(15));
  if (!o.reality.empty())
    hw::ValidateLink(reality.link, bridge.hand.RateOr(env.JointLoopRate()));
  if (!o.policy.empty()) sim.joint_ema = env.control.joint_ema;
  if (reality.sensor_noise && env.randomization.joint_noise)
    sim.joint_noise_std = env.randomization.joint_noise_std;
  spdlog::info("hwsim: simulated hand on DDS domain {} ({}{})",
               bridge.dds.domain_id,
               bridge.dds.loopback_only ? "loopback" : "all interfaces",
               bridge.dds.security.enabled ? ", secure" : "");
  const hw::SimHandSummary s = hw::RunSimHand(bridge, env, sim, StopOnSignal());
  std::printf("hwsim: %s\n", s.Describe().c_str());
  if (!o.summary.empty())
    common::WriteFileAtomically(o.summary, s.Describe() + "\n");
}

// A policy commands the joints it trained on: one trained on independent J1
// and J2 loses their split on the real hand's J0 tendon, one trained coupled
// never learned to set them apart. Refused unless `any_actuation`.
void CheckPolicyActuation(const ControllerChoice& choice,
                          const sim::EnvParams& env, hw::HandKind hand,
                          bool any_actuation) {
  if (choice.policy.empty()) return;  // the model-based ones command all 22
  const sim::HandActuation trained = env.scene.hand.actuation;
  const sim::HandActuation target = hand == hw::HandKind::kReal
                                        ? sim::HandActuation::kCoupled
                                        : sim::HandActuation::kIndependent;
  if (trained == target) return;
  const std::string what =
      "policy '" + choice.policy + "' was trained on a" +
      (trained == sim::HandActuation::kCoupled ? " coupled" : "n independent") +
      " hand (hand.actuation) and --hand " +
      (hand == hw::HandKind::kReal ? "real is coupled (J0 = J1 + J2)"
                                   : "sim is independent");
  if (!any_actuation)
    throw std::invalid_argument(
        what + ": give --any-actuation to deploy it there anyway");
  spdlog::warn("deploy: {} (--any-actuation)", what);
}

struct DeployCmdOptions {
  BridgeOptions bridge;
  ControllerChoice choice;
  bool any_actuation = false;
  hw::DeployOptions deploy;
  double rate = 0;           // overrides deploy.rate when > 0
  double state_timeout = 0;  // overrides deploy.state_timeout when > 0
  std::string hand;          // overrides hand.kind
  std::string tactile;       // overrides deploy.tactile
};

void RunDeployCmd(const DeployCmdOptions& o) {
  CheckOutputs({{"--log", o.deploy.log_path}},
               {{"--bridge", o.bridge.bridge},
                {"--config", o.bridge.config},
                {"--policy", o.choice.policy},
                {"--trajectory", o.choice.trajectory}});
  hw::BridgeConfig bridge = o.bridge.Bridge();
  if (o.rate > 0) bridge.deploy.rate = o.rate;
  if (o.state_timeout > 0) bridge.deploy.state_timeout = o.state_timeout;
  if (!o.hand.empty()) bridge.hand.kind = hw::ParseHandKind(o.hand);
  if (!o.tactile.empty())
    bridge.deploy.tactile = hw::ParseTactileSource(o.tactile);
  // A self-describing policy brings its own env config (scene, tactile,
  // control); --config is then only checked against it.
  const sim::EnvAssembly env(EnvParamsFor(o.choice, o.bridge.config,
                                          o.bridge.overrides, o.bridge.lid));
  CheckPolicyActuation(o.choice, env.params(), bridge.hand.kind,
                       o.any_actuation);
  // A policy acts at the rate it trained at; a model-based controller is
  // built for whatever rate it is given.
  hw::DeployOptions deploy = o.deploy;
  deploy.allow_rate_mismatch |= o.choice.policy.empty();
  deploy.check_actuation = !o.choice.policy.empty() && !o.any_actuation;
  bridge =
      hw::ResolveDeployRates(bridge, env.params(), deploy.allow_rate_mismatch);
  ControllerChoice choice = o.choice;
  choice.real_time = true;  // the MPC must not wait for Ipopt here
  const auto controller =
      MakeControllerFactory(choice, env, bridge.deploy.rate, kUseDeploy)();
  const hw::DeploySummary s =
      hw::RunDeploy(bridge, env, *controller, deploy, StopOnSignal());
  std::printf("deploy (%s at %.0f Hz): %s\n", ControllerLabel(o.choice).c_str(),
              bridge.deploy.rate, s.Describe().c_str());
  if (const std::string said = controller->Summary(); !said.empty())
    std::printf("%s\n", said.c_str());
  if (!o.deploy.log_path.empty())
    std::printf("wrote %s\n", o.deploy.log_path.c_str());
}

struct PingOptions {
  BridgeOptions bridge;
  int samples = 10000;
  double rate = 1000;  // Hz
  std::string csv;
};

// Round trips against `hwsim --echo`: command out, echoed state back.
void RunPing(const PingOptions& o) {
  CheckOutputs({{"--csv", o.csv}}, {{"--bridge", o.bridge.bridge}});
  // The default env's clock, as `hwsim --echo` without a config has it.
  const sim::EnvParams nominal;
  const hw::BridgeConfig bridge = hw::WithResolvedRates(
      o.bridge.Bridge(), nominal.JointLoopRate(), nominal.PolicyRate());
  hw::DdsParticipant participant(bridge.dds, "t2m_hwping");
  hw::Writer<t2m::msg::JointCommand, t2m::msg::JointCommandPubSubType> commands(
      participant, hw::kJointCommandTopic, hw::TopicKind::kCommand, o.rate);
  hw::Reader<t2m::msg::JointState, t2m::msg::JointStatePubSubType> states(
      participant, hw::kJointStateTopic, hw::TopicKind::kStream,
      bridge.hand.rate, 1024);  // the hand's deadline, or QoS won't match
  for (int i = 0; i < 100 && commands.Matched() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (commands.Matched() == 0)
    throw std::runtime_error("hwping: no `hwsim --echo` on domain " +
                             std::to_string(bridge.dds.domain_id));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // settle
  t2m::msg::JointCommand command;
  command.mode(t2m::msg::COMMAND_HOLD);
  std::vector<double> rtt;
  int lost = 0;
  hw::LoopTimer timer(o.rate);
  for (int i = 1; i <= o.samples; ++i) {
    timer.Wait();
    const auto sent = std::chrono::steady_clock::now();
    command.header().stamp_ns(hw::NowNs());
    command.header().seq(i);
    commands.Write(command);
    bool answered = false;
    while (!answered && states.WaitForData(0.1))
      for (const auto& s : states.Drain())
        if (s.last_command_seq() == static_cast<uint64_t>(i)) answered = true;
    if (!answered) {
      ++lost;
      continue;
    }
    rtt.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent)
            .count());
  }
  std::printf(
      "hwping: %zu round trips (%d lost): p50 %.3f ms, p99 %.3f ms, max %.3f "
      "ms\n",
      rtt.size(), lost, 1e3 * hw::Percentile(rtt, 50),
      1e3 * hw::Percentile(rtt, 99), 1e3 * hw::Percentile(rtt, 100));
  if (!o.csv.empty()) {
    std::ostringstream out;
    out << "rtt_ms\n";
    for (double r : rtt) out << 1e3 * r << "\n";
    common::WriteFileAtomically(o.csv, out.str());
    std::printf("wrote %s\n", o.csv.c_str());
  }
}

struct EStopOptions {
  BridgeOptions bridge;
  bool reset = false;
  std::string reason = "operator";
};

void RunEStop(const EStopOptions& o) {
  const hw::BridgeConfig bridge = o.bridge.Bridge();
  hw::DdsParticipant participant(bridge.dds, "t2m_estop");
  hw::Writer<t2m::msg::EStop, t2m::msg::EStopPubSubType> writer(
      participant, hw::kEStopTopic, hw::TopicKind::kLatched, 10);
  t2m::msg::EStop e;
  e.header().stamp_ns(hw::NowNs());
  e.header().seq(1);
  e.engaged(!o.reset);
  e.reason(o.reason);
  writer.Write(e);
  // Transient local: the sample waits for the hand; give it time to match.
  for (int i = 0; i < 40 && writer.Matched() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // The sample stays available to a hand that joins later (transient
  // local), but nobody has it now: an operator must know.
  if (writer.Matched() == 0)
    throw std::runtime_error(
        "estop: no hand on DDS domain " + std::to_string(bridge.dds.domain_id) +
        " received it (is the hand running, same domain and security?)");
  std::printf("estop: %s sent (%d hand%s matched)\n",
              o.reset ? "reset" : "engage", writer.Matched(),
              writer.Matched() == 1 ? "" : "s");
}

}  // namespace

void RegisterHwCommands(CLI::App& app) {
  auto hs = std::make_shared<HwsimOptions>();
  CLI::App* hwsim = app.add_subcommand(
      "hwsim", "simulated Shadow Hand speaking the DDS protocol");
  AddBridgeOptions(*hwsim, hs->bridge);
  hwsim->add_option("--duration", hs->sim.duration, "s (0 = until Ctrl-C)")
      ->check(FiniteIn(0, 1e7));
  hwsim->add_option("--lid-angle", hs->sim.lid_angle,
                    "initial lid angle (rad)");
  hwsim->add_flag("--echo", hs->sim.echo,
                  "latency benchmark: echo every command (no physics)");
  hwsim->add_option("--summary", hs->summary, "write the final summary here");
  hwsim->add_option("--seed", hs->sim.physics_seed,
                    "a randomized reality's physics draw (one per episode)");
  hwsim
      ->add_option("--reality", hs->reality,
                   "physics and link unlike training (configs/reality/)")
      ->check(CLI::ExistingFile);
  hwsim
      ->add_option("--policy", hs->policy,
                   "simulate the env this policy trained on (its config), "
                   "then --set and the reality over it")
      ->check(CLI::ExistingFile);
  hwsim->callback([hs] { RunHwsim(*hs); });

  auto d = std::make_shared<DeployCmdOptions>();
  CLI::App* deploy =
      app.add_subcommand("deploy", "run a controller against a hand over DDS");
  AddBridgeOptions(*deploy, d->bridge);
  AddControllerOptions(*deploy, d->choice, kUseDeploy);
  deploy->add_option("--duration", d->deploy.duration, "s (0 = until Ctrl-C)")
      ->check(FiniteIn(0, 1e7));
  deploy->add_option("--log", d->deploy.log_path, "per-cycle CSV log");
  deploy
      ->add_option("--rate", d->rate,
                   "control rate, Hz (default deploy.rate; 0 there = the "
                   "policy's own rate)")
      ->check(CLI::Range(1.0, 1000.0));
  deploy->add_flag("--allow-rate-mismatch", d->deploy.allow_rate_mismatch,
                   "run at a --rate other than the policy's (a rate study)");
  deploy->add_flag(
      "--training-noise", d->deploy.training_noise,
      "apply the env's action noise, latencies and drops as in training "
      "(sim2sim into hwsim's trained reality; never on a real hand)");
  deploy
      ->add_option("--noise-seed", d->deploy.noise_seed,
                   "seed of --training-noise's draws")
      ->check(Seed());
  deploy
      ->add_option("--state-timeout", d->state_timeout,
                   "s to wait for the hand's first state (default 5)")
      ->check(CLI::Range(0.1, 3600.0));
  deploy->add_option("--hand", d->hand, "sim | real (command joint naming)")
      ->check(CLI::IsMember({"sim", "real"}));
  deploy->add_flag("--any-actuation", d->any_actuation,
                   "deploy a policy onto a hand whose J1/J2 actuation "
                   "(hand.actuation) is not the one it trained on");
  deploy
      ->add_option("--tactile", d->tactile,
                   "hand (its taxel topic) | kinematic (from joint positions "
                   "and the lid's model; default deploy.tactile)")
      ->check(CLI::IsMember({"hand", "kinematic"}));
  deploy->callback([d] { RunDeployCmd(*d); });

  auto p = std::make_shared<PingOptions>();
  CLI::App* ping = app.add_subcommand(
      "hwping", "command-to-state round-trip latency against hwsim --echo");
  AddBridgeOptions(*ping, p->bridge, false);
  ping->add_option("--samples", p->samples, "round trips")
      ->check(CLI::Range(1, 10000000));
  ping->add_option("--rate", p->rate, "Hz")->check(CLI::Range(1.0, 100000.0));
  ping->add_option("--csv", p->csv, "write every round trip (ms)");
  ping->callback([p] { RunPing(*p); });

  auto e = std::make_shared<EStopOptions>();
  CLI::App* estop = app.add_subcommand("estop", "engage or reset the e-stop");
  AddBridgeOptions(*estop, e->bridge, false);
  estop->add_flag("--reset", e->reset, "reset instead of engage");
  estop->add_option("--reason", e->reason, "logged by the hand");
  estop->callback([e] { RunEStop(*e); });
}

}  // namespace t2m::apps
