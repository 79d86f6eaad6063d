#include "hw/bridge_fields.h"

#include <string>

namespace t2m::hw {
namespace {

using common::Range;
using Fields = common::ConfigFields<BridgeConfig>;
using C = BridgeConfig;

void AddDds(Fields& f) {
  f.Number(
      "dds.domain_id", [](C& c) -> int& { return c.dds.domain_id; },
      Range::Closed(0, 232), "", "DDS domain of every bridge process");
  f.Flag(
      "dds.loopback_only", [](C& c) -> bool& { return c.dds.loopback_only; },
      "UDPv4 on 127.0.0.1 only");
  f.Flag(
      "dds.shared_memory", [](C& c) -> bool& { return c.dds.shared_memory; },
      "Fast DDS shared memory (a killed peer blocks each write up to 1 s)");
  f.Text(
      "dds.topic_prefix",
      [](C& c) -> std::string& { return c.dds.topic_prefix; },
      "prefix of every topic name");
  f.Flag(
      "dds.security.enabled",
      [](C& c) -> bool& { return c.dds.security.enabled; },
      "DDS Security: PKI-DH, access control, AES-GCM");
  f.Text(
      "dds.security.identity_ca",
      [](C& c) -> std::string& { return c.dds.security.identity_ca; },
      "PEM, relative to the config's folder");
  f.Text(
      "dds.security.identity_certificate",
      [](C& c) -> std::string& { return c.dds.security.identity_certificate; },
      "PEM");
  f.Text(
      "dds.security.private_key",
      [](C& c) -> std::string& { return c.dds.security.private_key; }, "PEM");
  f.Text(
      "dds.security.permissions_ca",
      [](C& c) -> std::string& { return c.dds.security.permissions_ca; },
      "PEM");
  f.Text(
      "dds.security.governance",
      [](C& c) -> std::string& { return c.dds.security.governance; },
      "signed XML (S/MIME)");
  f.Text(
      "dds.security.permissions",
      [](C& c) -> std::string& { return c.dds.security.permissions; },
      "signed XML (S/MIME)");
}

void AddHandAndDeploy(Fields& f) {
  f.Custom(
      "hand.kind", "name",
      [](C& c, const YAML::Node& n) {
        c.hand.kind = ParseHandKind(n.as<std::string>());
      },
      [](const C& c) {
        return std::string(c.hand.kind == HandKind::kReal ? "real" : "sim");
      },
      "sim | real", "the joint naming deploy commands (real: J0 coupled)");
  f.Number(
      "hand.rate", [](C& c) -> double& { return c.hand.rate; },
      Range::Closed(0, 1000), "Hz",
      "joint control loop and state/tactile publishing (0 = the env's "
      "joint-loop rate, 1/(scene.timestep x control.substeps))");
  f.Number(
      "hand.ema", [](C& c) -> double& { return c.hand.ema; },
      Range::OpenClosed(0, 1), "", "target smoothing per tick (1 = none)");
  f.Number(
      "hand.watchdog_timeout",
      [](C& c) -> double& { return c.hand.safety.watchdog_timeout; },
      Range::Above(0), "s", "without an accepted command: hold");
  f.Number(
      "hand.stale_after",
      [](C& c) -> double& { return c.hand.safety.stale_after; },
      Range::Above(0), "s", "commands older (or newer) are stale");
  f.Number(
      "hand.max_step", [](C& c) -> double& { return c.hand.safety.max_step; },
      Range::Above(0), "rad", "largest target change per control tick");
  f.Number(
      "hand.limit_margin",
      [](C& c) -> double& { return c.hand.safety.limit_margin; },
      Range::Closed(0, 0.5), "rad",
      "targets this far beyond a joint limit are clamped, farther rejected");
  f.Number(
      "deploy.rate", [](C& c) -> double& { return c.deploy.rate; },
      Range::Closed(0, 1000), "Hz",
      "the controller's rate on DDS (0 = the policy's own rate)");
  f.Number(
      "deploy.state_timeout",
      [](C& c) -> double& { return c.deploy.state_timeout; }, Range::Above(0),
      "s", "wait for the first hand state");
  f.Custom(
      "deploy.tactile", "name",
      [](C& c, const YAML::Node& n) {
        c.deploy.tactile = ParseTactileSource(n.as<std::string>());
      },
      [](const C& c) {
        return std::string(TactileSourceName(c.deploy.tactile));
      },
      "hand | kinematic", "where deploy's taxel signals come from");
}

void AddRos(Fields& f) {
  f.Text(
      "ros.master_uri", [](C& c) -> std::string& { return c.ros.master_uri; },
      "\"\" = $ROS_MASTER_URI");
  f.Text(
      "ros.node_name", [](C& c) -> std::string& { return c.ros.node_name; },
      "the adapter's ROS node (not empty)");
  f.Text(
      "ros.joint_states_topic",
      [](C& c) -> std::string& { return c.ros.joint_states_topic; },
      "the driver's sensor_msgs/JointState (not empty)");
  f.Text(
      "ros.controller", [](C& c) -> std::string& { return c.ros.controller; },
      "trajectory controller: /<controller>/command (not empty)");
  f.Text(
      "ros.joint_prefix",
      [](C& c) -> std::string& { return c.ros.joint_prefix; },
      "the driver's joint-name prefix");
  f.Number(
      "ros.time_from_start",
      [](C& c) -> double& { return c.ros.time_from_start; },
      Range::OpenClosed(0, 1), "s", "for the driver to reach each target");
  f.Number(
      "ros.state_timeout", [](C& c) -> double& { return c.ros.state_timeout; },
      Range::Above(0), "s", "without /joint_states: fault and hold");
  f.Text(
      "ros.tactile_topic",
      [](C& c) -> std::string& { return c.ros.tactile_topic; },
      "the driver's sr_robot_msgs/ShadowPST (\"\" = none; Shadow's: "
      "/rh/tactile), forwarded as tactile pressure");
  f.Number(
      "ros.pst_zero", [](C& c) -> double& { return c.ros.pst_zero; },
      Range::Closed(-32768, 32767), "raw", "PST reading unloaded");
  f.Number(
      "ros.pst_full_scale",
      [](C& c) -> double& { return c.ros.pst_full_scale; },
      Range::Closed(-32768, 32767), "raw",
      "PST reading at the pressure reading 1.0 (> ros.pst_zero)");
}

Fields MakeBridgeFields() {
  Fields f;
  AddDds(f);
  AddHandAndDeploy(f);
  AddRos(f);
  return f;
}

}  // namespace

const common::ConfigFields<BridgeConfig>& BridgeFields() {
  static const Fields fields = MakeBridgeFields();
  return fields;
}

}  // namespace t2m::hw
