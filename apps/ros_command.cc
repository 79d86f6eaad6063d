// `tac2motion ros-adapter`: the real Shadow Hand's ROS 1 driver behind the
// DDS bridge. Without roscpp at build time the command still exists and
// says how to get it.
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "apps/bridge_options.h"
#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/output_paths.h"
#include "apps/stop_signal.h"
#include "common/atomic_file.h"
#include "sim/task/env_params.h"
#ifdef T2M_HAVE_ROS
#include "hw/ros/ros_adapter_node.h"
#endif

namespace t2m::apps {
namespace {

struct RosAdapterCmdOptions {
  BridgeOptions bridge;
  std::string master_uri;  // overrides ros.master_uri
  double duration = 0;
  double driver_timeout = 5;
  std::string summary;
};

void RunRosAdapterCmd(const RosAdapterCmdOptions& o) {
#ifdef T2M_HAVE_ROS
  CheckOutputs({{"--summary", o.summary}}, {{"--bridge", o.bridge.bridge}});
  // The adapter's loop: hand.rate, or the nominal env's 60 Hz joint loop.
  const sim::EnvParams nominal;
  hw::BridgeConfig bridge = hw::WithResolvedRates(
      o.bridge.Bridge(), nominal.JointLoopRate(), nominal.PolicyRate());
  if (!o.master_uri.empty()) bridge.ros.master_uri = o.master_uri;
  hw::RosAdapterOptions options;
  options.duration = o.duration;
  options.driver_timeout = o.driver_timeout;
  const hw::RosAdapterSummary s =
      hw::RunRosAdapter(bridge, options, StopOnSignal());
  std::printf("ros-adapter: %s\n", s.Describe().c_str());
  if (!o.summary.empty())
    common::WriteFileAtomically(o.summary, s.Describe() + "\n");
#else
  (void)o;
  throw std::runtime_error(
      "ros-adapter: this build has no ROS 1 (install libroscpp-dev "
      "libsensor-msgs-dev libtrajectory-msgs-dev with scripts/install-deps.sh "
      "and rebuild)");
#endif
}

}  // namespace

void RegisterRosCommands(CLI::App& app) {
  auto o = std::make_shared<RosAdapterCmdOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ros-adapter",
      "the DDS hand in front of Shadow's ROS 1 driver (real hand)");
  AddBridgeOptions(*cmd, o->bridge, false);
  cmd->add_option("--master", o->master_uri,
                  "ROS master URI (default ros.master_uri, then "
                  "$ROS_MASTER_URI)");
  cmd->add_option("--duration", o->duration, "s (0 = until Ctrl-C)")
      ->check(FiniteIn(0, 1e7));
  cmd->add_option("--driver-timeout", o->driver_timeout,
                  "s to wait for the master and the driver's first state")
      ->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--summary", o->summary, "write the final summary here");
  cmd->callback([o] { RunRosAdapterCmd(*o); });
}

}  // namespace t2m::apps
