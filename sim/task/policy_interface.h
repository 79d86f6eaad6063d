// The settings a trained policy depends on beyond its weights: what it
// observes (tactile encoder, contact threshold, taxels per finger, lid
// guides) and how its actions become joint targets (control rate, action
// scale, smoothing, clip). Evaluating a policy on another lid shape, radius
// or randomization is allowed; changing any of these is not.
#ifndef T2M_SIM_TASK_POLICY_INTERFACE_H_
#define T2M_SIM_TASK_POLICY_INTERFACE_H_

#include <string>
#include <utility>
#include <vector>

#include "sim/task/env_params.h"

namespace t2m::sim {

// (config key, value as text) for every interface setting, in key order.
std::vector<std::pair<std::string, std::string>> PolicyInterface(
    const EnvParams& env);

// "" when `trained` and `now` agree on the interface, else the first key
// that differs: "control.action_scale: 0.1 in training, 0.2 now".
std::string FirstInterfaceDifference(const EnvParams& trained,
                                     const EnvParams& now);

// Sets `env`'s interface settings to `trained`'s (a policy run on another
// task version keeps what it observes and how it acts).
void AdoptPolicyInterface(const EnvParams& trained, EnvParams& env);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_POLICY_INTERFACE_H_
