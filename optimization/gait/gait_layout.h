// The finger-gaiting NLP's variable layout and what its constraint blocks
// share (the lid, the schedule, the parameters and the holds).
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_LAYOUT_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_LAYOUT_H_

#include <array>

#include "optimization/gait/gait_params.h"
#include "sim/scene/lid_profile.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::optimization {

// x = [q_0 … q_{K−1} (22 each), θ_0 … θ_{K−1}, Δ]: joint positions and lid
// angle at each knot, and the lid rotation per cycle (knot K is knot 0 of
// the next cycle: q_K = q_0, θ_K = θ_0 + Δ).
struct GaitLayout {
  static constexpr int kJoints = sim::kNumHandJoints;
  int knots = 0;
  int QIndex(int knot, int joint) const { return kJoints * knot + joint; }
  int ThetaIndex(int knot) const { return kJoints * knots + knot; }
  int DeltaIndex() const { return (kJoints + 1) * knots; }
  int num_variables() const { return (kJoints + 1) * knots + 1; }
};

// What the constraints of one problem share: the lid, the schedule, the
// parameters, and where each finger holds.
struct GaitContext {
  const sim::LidProfile* profile = nullptr;
  const KnotSchedule* schedule = nullptr;
  const GaitNlpParams* params = nullptr;
  GaitLayout layout;
  std::array<double, sim::kNumFingers> contact_angles{};  // rad, lid frame
  double contact_z = 0;  // m, height of the holds
  // The lid angle a hold at (knot, finger) was taken at: θ of the knot the
  // hold began, one cycle back (−Δ) when the hold wraps around.
  double HoldStartAngle(const double* x, int knot, int finger) const;
  // A hold that began before this cycle at a known lid-frame polar angle
  // (the MPC: where the previous plan put the pad). Periodicity would
  // otherwise assume the lid looks the same after turning by Δ, which only
  // the circle does: on a square the wrapped holds would jump along a face.
  std::array<bool, sim::kNumFingers> pinned{};
  std::array<double, sim::kNumFingers> pinned_psi{};  // rad, lid frame
  bool IsPinned(int knot, int finger) const {
    return pinned[finger] && schedule->hold_wraps[knot][finger];
  }
  // The lid-frame polar angle of the rim point a hold keeps: pinned, or
  // φ_f − HoldStartAngle.
  double HoldPsi(const double* x, int knot, int finger) const {
    return IsPinned(knot, finger)
               ? pinned_psi[finger]
               : contact_angles[finger] - HoldStartAngle(x, knot, finger);
  }
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_LAYOUT_H_
