#include "hw/hand_contract.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/scene/scene_params.h"

namespace t2m::hw {

std::string DescribeHand(const msg::HandStatus& status) {
  if (status.actuation().c_str()[0] == '\0') return "";
  char text[160];
  std::snprintf(text, sizeof text, "%s hand at %g Hz (reality '%s')",
                status.actuation().c_str(), status.joint_loop_rate(),
                status.reality().c_str());
  return text;
}

void CheckHandContract(const msg::HandStatus& status, const sim::EnvParams& env,
                       const HandContractOptions& options) {
  if (status.actuation().c_str()[0] == '\0') return;  // an older hand
  const std::string trained = sim::HandActuationName(env.scene.hand.actuation);
  if (options.check_actuation && status.actuation().to_string() != trained)
    throw std::invalid_argument(
        "deploy: the hand announces a " + DescribeHand(status) +
        ", the policy was trained on an " + trained +
        " hand (hand.actuation): give --any-actuation to drive it anyway");
  const double rate = env.JointLoopRate();
  if (!options.allow_rate_mismatch && status.joint_loop_rate() > 0 &&
      std::abs(status.joint_loop_rate() - rate) > 1e-6 * rate) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "deploy: the hand announces a %s; the policy was trained "
                  "with a %g Hz joint loop: give --allow-rate-mismatch to "
                  "drive it anyway",
                  DescribeHand(status).c_str(), rate);
    throw std::invalid_argument(text);
  }
}

std::string OtherController(const msg::HandStatus& status,
                            const std::string& own) {
  const std::string driver = status.controller().to_string();
  return driver.empty() || driver == own ? std::string() : driver;
}

}  // namespace t2m::hw
