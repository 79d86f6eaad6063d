// A reality for hwsim (`hwsim --reality configs/reality/NAME.yaml`): fixed
// physics that differ from training (env keys at fixed values, e.g. the
// coupled hand, softer actuators, a heavier lid), or the training
// distribution's physics drawn per episode (`randomize: true`), the env's
// joint-measurement noise (`sensor_noise: true`), and the link between the
// controller and the hand (latency, state rate, lost commands).
// sim2sim deploys a policy into each one to measure whether it transfers.
#ifndef T2M_HW_REALITY_H_
#define T2M_HW_REALITY_H_

#include <cstdint>
#include <string>
#include <vector>

namespace t2m::hw {

// The link as the hand sees it, emulated in ticks of hand.rate.
struct LinkParams {
  double command_latency_ms = 0;  // ms, a command is applied this much later
  double state_latency_ms = 0;    // ms, states reach the controller this late
  double state_rate = 0;          // Hz, joint/tactile/lid states; 0 = hand.rate
  double command_drop = 0;        // probability that a command is lost
  uint64_t seed = 1;              // for the drops

  bool IsIdeal() const;
  // The latencies and the state period in hand ticks (rounded).
  int CommandDelayTicks(double hand_rate) const;
  int StateDelayTicks(double hand_rate) const;
  int StateEveryTicks(double hand_rate) const;
};

struct Reality {
  std::string name;         // the file's stem
  std::string description;  // one line
  // Env overrides "key=value" applied over the controller's own env.
  std::vector<std::string> env_overrides;
  // Draw the env's training randomization of the physics for this episode
  // (sim/task/training_physics.h), seeded by hwsim --seed.
  bool randomize = false;
  // The hand measures its joints as the env's observation does: Gaussian
  // noise of randomization.joint_noise_std (rad) on every published joint
  // position, drawn per reading from hwsim --seed. The hand's own safety
  // still acts on the true positions.
  bool sensor_noise = false;
  LinkParams link;
};

// Reads and checks a reality YAML (keys: description, set, randomize,
// sensor_noise, link); throws std::invalid_argument with the file and the key
// on anything wrong.
Reality LoadReality(const std::string& path);
// The same from YAML text; `path` names it in errors (and gives its name).
Reality ParseReality(const std::string& text, const std::string& path);
// Throws std::invalid_argument if a value is out of range for `hand_rate`.
void ValidateLink(const LinkParams& link, double hand_rate);

}  // namespace t2m::hw

#endif  // T2M_HW_REALITY_H_
