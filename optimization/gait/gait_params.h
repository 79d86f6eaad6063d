// Parameters of the finger-gaiting NLP (the trajectory it produces is
// gait_trajectory.h).
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_PARAMS_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_PARAMS_H_

#include <string>
#include <vector>

#include "optimization/gait/gait_schedule.h"
#include "optimization/grasp/grasp_ik.h"

namespace t2m::optimization {

struct GaitNlpParams {
  int knots = 24;                 // K, knots per cycle (default 20-40)
  double period = 0.6;            // s, one gait cycle
  double squeeze = -0.004;        // m, holding pads pressed into the rim
  double height_fraction = 0.25;  // contact height on the lid's side
  // Where holds begin, relative to the scene's contact angles (rad, lid
  // turning counter-clockwise): pads land behind the nominal point and are
  // carried past it, which centres each stroke in the finger's reach.
  double finger_angle_offset = -0.15;
  double thumb_angle_offset = -0.2;
  double swing_clearance = 0.004;  // m, swinging pads stay this far outside
  // s: a pad lifting off (or landing) is only required to clear the rim in
  // proportion to the time since (until) its hold, reaching the full
  // clearance after this long; otherwise fine grids must jump off the rim
  // within one knot.
  double lift_time = 0.05;
  double max_joint_velocity = 5.0;  // rad/s between knots
  // Also bound each joint by the real hand's own velocity limit
  // (sim::HandJointSpec::max_velocity: 2 rad/s on the fingers, 4 on four
  // thumb joints, from Shadow's sr_description URDF), the smaller of the two.
  bool hand_velocity_limits = false;
  double max_lid_velocity = 6.0;  // rad/s between knots
  double max_rotation = 1.2;      // rad, bound on the rotation per cycle
  // Objective: −rotation_weight·Δ + smoothness·Σ|Δ²q|² + effort·Σ|Δq|².
  double rotation_weight = 1.0;    // per rad of lid rotation per cycle
  double smoothness_weight = 1.0;  // per rad² of second difference
  double effort_weight = 0.1;      // per rad² of first difference
  // Ipopt.
  // Ipopt's overall (scaled) tolerance; 1e-3 is ~0.1% of the objective's
  // gradient, tighter costs many L-BFGS iterations for no visible change.
  double tolerance = 1e-3;
  double constraint_tolerance = 1e-5;  // m or rad
  int max_iterations = 500;
  double max_seconds = 60;
  int print_level = 0;
  // Ipopt with the exact Hessian of the Lagrangian (Newton steps) instead
  // of L-BFGS; docs/results/mpc.md says what each costs here.
  bool exact_hessian = true;
  // Lid rotation of the initial guess (rad per cycle).
  double initial_rotation = 0.3;
};

// Throws std::invalid_argument naming the first bad field.
void ValidateGaitParams(const GaitNlpParams& params);

// Least pad clearance (m, pad surface outside the rim; the squeeze depth
// when holding) required of finger f at knot k: ramps from the squeeze at
// a hold to swing_clearance over lift_time.
// The most joint j may move between two knots (rad): the velocity bound
// (max_joint_velocity, and the hand's limit with hand_velocity_limits) · dt.
double JointStepBound(const GaitNlpParams& params, int joint);

double RequiredClearance(const KnotSchedule& schedule,
                         const GaitNlpParams& params, int knot, int finger);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_PARAMS_H_
