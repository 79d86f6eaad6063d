// The receding-horizon NLP MPC's settings (`--controller receding
// --planner-set key=value`), declared once as config fields (ranges, units,
// help; the docs/config.md reference comes from the same table).
#ifndef T2M_OPTIMIZATION_RECEDING_RECEDING_PARAMS_H_
#define T2M_OPTIMIZATION_RECEDING_RECEDING_PARAMS_H_

#include <string>
#include <vector>

#include "common/config_fields.h"

namespace t2m::optimization {

struct RecedingSettings {
  int replan_knots = 4;        // knots between re-solves
  double hand_weight = 0.1;    // per rad², q_0 toward the command in effect
  double terminal_weight = 1;  // per rad², q_{K−1} toward the cycle's pose
  double held_correction = 0.05;  // rad per re-solve, plan → measured pad
  // Bound each joint by the real hand's velocity limit (Shadow's URDF: 2
  // rad/s fingers, 4 rad/s thumb) as well as the NLP's 5 rad/s. Off by
  // default: the simulated hand (and every policy) is not limited so, and
  // with them the gait turns 2.5x slower (docs/results/receding_mpc.md).
  bool hand_velocity_limits = false;
  // rad/s, the NLP's joint-rate bound (its default 5; the simulated hand's
  // position servos follow faster targets, the real hand's URDF says 2-4).
  double max_joint_velocity = 5;
  int warm_iterations = 30;  // Ipopt iterations a warm re-solve may use
  double max_solve_ms = 0;   // real time: wall time per re-solve (0: the
                             // replanning interval's 0.8)
};

const common::ConfigFields<RecedingSettings>& RecedingFields();

// Defaults, then each "key=value"; throws std::invalid_argument naming the
// setting for an unknown key or a value out of range.
RecedingSettings ParseRecedingSettings(
    const std::vector<std::string>& settings);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_RECEDING_RECEDING_PARAMS_H_
