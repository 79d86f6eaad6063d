// What the finger-gaiting NLP produces: one optimized cycle, and the holds
// the MPC carries from one plan into the next.
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_TRAJECTORY_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_TRAJECTORY_H_

#include <array>
#include <string>
#include <vector>

#include "optimization/gait/gait_params.h"
#include "optimization/gait/gait_schedule.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::optimization {

// Holds that began before a cycle (the MPC's), by finger: the lid-frame
// polar angle (rad) of the rim point each keeps.
struct HeldContacts {
  std::array<bool, sim::kNumFingers> held{};
  std::array<double, sim::kNumFingers> psi{};
};

// One optimized cycle: knot k at time k·period/K; the cycle repeats with
// the hand pose periodic and the lid advanced by `rotation`.
struct GaitTrajectory {
  std::string lid_shape;
  double lid_radius = 0;  // m
  GaitNlpParams params;
  GaitSchedule gait;
  KnotSchedule schedule;
  std::vector<sim::JointValues> q;  // [k], rad
  std::vector<double> lid_angle;    // [k], rad (lid_angle[0] = 0)
  double start_lid_angle = 0;       // rad, the lid at knot 0 (the MPC's start)
  double rotation = 0;              // rad per cycle
  std::array<double, sim::kNumFingers> contact_angles{};  // rad, world rays

  int knots() const { return static_cast<int>(q.size()); }
  double dt() const { return params.period / knots(); }
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_TRAJECTORY_H_
