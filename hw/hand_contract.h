// The deploy contract (issue 60): a hand announces what it is in its
// status (actuation, joint-loop rate, reality, the controller driving it);
// deploy checks that against the policy before it sends a command, and
// stops when the hand says another controller drives it.
#ifndef T2M_HW_HAND_CONTRACT_H_
#define T2M_HW_HAND_CONTRACT_H_

#include <string>

#include "hw/messages.h"
#include "sim/task/env_params.h"

namespace t2m::hw {

struct HandContractOptions {
  bool check_actuation = true;       // false: --any-actuation, or no policy
  bool allow_rate_mismatch = false;  // --allow-rate-mismatch
};

// "coupled hand at 60 Hz (hwsim reality 'coupled')", or "" for a hand of an
// older build that announces nothing.
std::string DescribeHand(const msg::HandStatus& status);

// Throws std::invalid_argument in one line when the hand's announced
// actuation or joint-loop rate is not the one `env` (the policy's training
// env) had, unless the options allow it. A hand that announces nothing
// passes (an older build).
void CheckHandContract(const msg::HandStatus& status, const sim::EnvParams& env,
                       const HandContractOptions& options);

// The writer the hand says drives it when that is not `own` ("" = none or
// us).
std::string OtherController(const msg::HandStatus& status,
                            const std::string& own);

}  // namespace t2m::hw

#endif  // T2M_HW_HAND_CONTRACT_H_
