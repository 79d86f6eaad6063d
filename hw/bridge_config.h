// Settings of the DDS bridge, shared by the hand node (hwsim) and the
// deploy node, from YAML (configs/bridge/*.yaml) with defaults that keep
// everything on this machine.
#ifndef T2M_HW_BRIDGE_CONFIG_H_
#define T2M_HW_BRIDGE_CONFIG_H_

#include <string>

#include "hw/hand_safety.h"
#include "hw/joint_map.h"

namespace t2m::hw {

// DDS Security (PKI-DH authentication, access control, AES-GCM-GMAC
// encryption). Paths to PEM files and signed (S/MIME) XML documents, as
// scripts/make_test_pki.sh creates them.
struct SecurityParams {
  bool enabled = false;
  std::string identity_ca, identity_certificate, private_key;
  std::string permissions_ca, governance, permissions;
};

struct DdsParams {
  int domain_id = 42;
  bool loopback_only = true;  // UDPv4 on 127.0.0.1 only
  // Off: Fast DDS 2.9 blocks each write to a killed peer's shared-memory
  // port for up to 1 s (its port health check); a hand whose deploy was
  // killed then stalled 4 s before its watchdog could hold. Loopback UDP
  // drops what nobody reads and costs tens of microseconds.
  bool shared_memory = false;
  std::string topic_prefix = "t2m";
  SecurityParams security;
};

struct HandNodeParams {
  HandKind kind = HandKind::kSimulated;  // command naming the deploy sends
  // Hz, joint control loop and state/tactile publishing. 0 = hwsim's joint
  // loop is the env's, 1 / (scene.timestep × control.substeps): the one
  // clock; another value is refused by hwsim (a real hand has its own).
  double rate = 0;
  // What a hand's rate is: `rate`, or the env's joint-loop rate when 0.
  double RateOr(double env_rate) const { return rate > 0 ? rate : env_rate; }
  double ema = 0.5;  // target smoothing per tick (1 = none)
  SafetyParams safety;
};

// Where the deploy node's taxel signals come from. The simulated hand
// publishes the taxels the policy was trained on; a real hand has other
// sensors, so `kinematic` computes the same taxel-to-lid distances from the
// measured joint positions and the lid's model, held at its start angle.
enum class TactileSource { kHand, kKinematic };
TactileSource ParseTactileSource(const std::string& name);  // hand|kinematic
const char* TactileSourceName(TactileSource source);

struct DeployParams {
  // Hz; 0 = the policy's own rate (its env's control.policy_rate). Another
  // rate is refused unless the deploy is told to allow it.
  double rate = 0;
  double state_timeout = 5;  // s to wait for the first hand state
  TactileSource tactile = TactileSource::kHand;
};

// `tac2motion ros-adapter`: the DDS hand side in front of Shadow's ROS 1
// driver (sr_robot on Noetic). The driver names joints <prefix>FFJ1 ...
// and takes trajectory_msgs/JointTrajectory on /<controller>/command.
struct RosParams {
  std::string master_uri;  // "" = $ROS_MASTER_URI (roscore's default port)
  std::string node_name = "t2m_ros_adapter";
  std::string joint_states_topic = "/joint_states";
  std::string controller = "rh_trajectory_controller";
  std::string joint_prefix = "rh_";  // the driver's; the bridge's is rh_
  double time_from_start = 0.05;     // s for the driver to reach each target
  double state_timeout = 0.25;  // s without /joint_states → fault and hold
  // The fingertip PST sensors (sr_robot_msgs/ShadowPST), forwarded as the
  // bridge's tactile pressure; "" = none (Shadow's driver: /rh/tactile).
  std::string tactile_topic;
  double pst_zero = 0;           // raw PST units read unloaded
  double pst_full_scale = 1000;  // raw units at the pressure reading 1.0
};

struct BridgeConfig {
  DdsParams dds;
  HandNodeParams hand;
  DeployParams deploy;
  RosParams ros;
};

// Keys as in the struct (dds.domain_id, dds.security.governance, ...);
// unknown keys and bad values throw std::invalid_argument naming them.
// Relative security paths are resolved against the YAML file's folder.
BridgeConfig LoadBridgeConfig(const std::string& path);
BridgeConfig ParseBridgeConfig(const std::string& yaml_text,
                               const std::string& base_dir = ".");
void ValidateBridgeConfig(const BridgeConfig& config);

// The one clock on the wire: hand.rate 0 becomes `joint_loop_rate` (the
// env's 1 / (scene.timestep × control.substeps)) and deploy.rate 0 becomes
// `policy_rate` (the env's control.policy_rate). Every node resolves its
// config with this before it opens a topic (QoS deadlines need rates).
BridgeConfig WithResolvedRates(BridgeConfig config, double joint_loop_rate,
                               double policy_rate);

// Hz: a command reader's deadline assumes a controller at least this fast,
// so that a hand accepts a controller of any rate above it (its watchdog,
// not the QoS deadline, is what holds the hand when commands stop).
inline constexpr double kSlowestControllerRate = 1.0;

}  // namespace t2m::hw

#endif  // T2M_HW_BRIDGE_CONFIG_H_
