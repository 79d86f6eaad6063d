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
  bool loopback_only = true;  // UDPv4 on 127.0.0.1 only (plus shared memory)
  bool shared_memory = true;
  std::string topic_prefix = "t2m";
  SecurityParams security;
};

struct HandNodeParams {
  HandKind kind = HandKind::kSimulated;  // command naming the deploy sends
  double rate = 60;  // Hz, joint control loop and state/tactile publishing
  double ema = 0.5;  // target smoothing per tick (1 = none)
  SafetyParams safety;
};

struct DeployParams {
  double rate = 10;          // Hz, the paper's real-robot control rate
  double state_timeout = 5;  // s to wait for the first hand state
};

struct BridgeConfig {
  DdsParams dds;
  HandNodeParams hand;
  DeployParams deploy;
};

// Keys as in the struct (dds.domain_id, dds.security.governance, ...);
// unknown keys and bad values throw std::invalid_argument naming them.
// Relative security paths are resolved against the YAML file's folder.
BridgeConfig LoadBridgeConfig(const std::string& path);
BridgeConfig ParseBridgeConfig(const std::string& yaml_text,
                               const std::string& base_dir = ".");
void ValidateBridgeConfig(const BridgeConfig& config);

}  // namespace t2m::hw

#endif  // T2M_HW_BRIDGE_CONFIG_H_
