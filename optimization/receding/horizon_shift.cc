// ShiftWarmStart (receding_solver.h): one horizon's solution moved onto the
// next horizon's variables and constraint blocks.
#include <stdexcept>

#include "optimization/gait/gait_problem.h"
#include "optimization/receding/receding_solver.h"

namespace t2m::optimization {

GaitWarmStart ShiftWarmStart(const GaitProblem& source,
                             const GaitWarmStart& from,
                             const GaitProblem& target, int shift,
                             double lid_angle, const GaitTrajectory* cycle) {
  const int knots = source.layout().knots;
  if (target.layout().knots != knots || shift < 0 || shift >= knots)
    throw std::invalid_argument("shift warm start: incompatible horizons");
  if (static_cast<int>(from.x.size()) != source.num_variables() ||
      static_cast<int>(from.lambda.size()) != source.num_constraints())
    throw std::invalid_argument("shift warm start: not a point of the source");
  GaitWarmStart out;
  out.lid_angle = lid_angle;
  const int n = target.num_variables();
  out.x.assign(n, 0.0);
  const bool dual =
      static_cast<int>(from.z_lower.size()) == source.num_variables();
  out.z_lower.assign(dual ? n : 0, 0.0);
  out.z_upper.assign(dual ? n : 0, 0.0);
  out.lambda.assign(target.num_constraints(), 0.0);
  auto copy = [&](int to, int at) {
    out.x[to] = from.x[at];
    if (!dual) return;
    out.z_lower[to] = from.z_lower[at];
    out.z_upper[to] = from.z_upper[at];
  };
  const double rotation = from.x[source.DeltaIndex()];
  const double base = from.x[source.ThetaIndex(shift)];
  // The cycle's lid angle at cycle knot i, unwrapped over cycles.
  auto cycle_theta = [&](int i) {
    const int cycles = i / knots;  // whole cycles on
    return cycle->lid_angle[i % knots] + cycles * cycle->rotation;
  };
  const int last = knots - 1;
  const int last_in_cycle = source.horizon().phase + last;  // cycle knot
  for (int k = 0; k < knots; ++k) {
    const int at = (k + shift) % knots;
    const bool wraps = k + shift >= knots;  // past the source's end
    if (wraps && source.horizon().receding && cycle) {
      // The source's last knot moved on as the cycle moves from there: a
      // horizon's first knots are no continuation of its last ones.
      const int m = k + shift - last;
      const int c0 = last_in_cycle % knots, c1 = (last_in_cycle + m) % knots;
      for (int j = 0; j < GaitLayout::kJoints; ++j) {
        copy(target.QIndex(k, j), source.QIndex(last, j));
        out.x[target.QIndex(k, j)] += cycle->q[c1][j] - cycle->q[c0][j];
      }
      copy(target.ThetaIndex(k), source.ThetaIndex(last));
      out.x[target.ThetaIndex(k)] +=
          cycle_theta(last_in_cycle + m) - cycle_theta(last_in_cycle);
    } else {
      for (int j = 0; j < GaitLayout::kJoints; ++j)
        copy(target.QIndex(k, j), source.QIndex(at, j));
      copy(target.ThetaIndex(k), source.ThetaIndex(at));
      if (wraps) out.x[target.ThetaIndex(k)] += rotation;  // one cycle on
    }
    out.x[target.ThetaIndex(k)] += lid_angle - base;
  }
  copy(target.DeltaIndex(), source.DeltaIndex());
  if (target.horizon().receding)  // Δ is the horizon's own rotation
    out.x[target.DeltaIndex()] =
        out.x[target.ThetaIndex(knots - 1)] - out.x[target.ThetaIndex(0)];

  auto copy_block = [&](int to, int at) {
    if (target.BlockRows(to) != source.BlockRows(at)) return;  // stays 0
    for (int r = 0; r < target.BlockRows(to); ++r)
      out.lambda[target.BlockFirstRow(to) + r] =
          from.lambda[source.BlockFirstRow(at) + r];
  };
  for (int k = 0; k < knots; ++k)
    for (int f = 0; f < sim::kNumFingers; ++f)
      copy_block(target.ContactBlock(k, f),
                 source.ContactBlock((k + shift) % knots, f));
  for (int p = 0; p < target.num_rate_pairs(); ++p) {
    int at = (p + shift) % knots;
    if (at >= source.num_rate_pairs()) at = source.num_rate_pairs() - 1;
    copy_block(target.JointRateBlock(p), source.JointRateBlock(at));
    copy_block(target.LidRateBlock(p), source.LidRateBlock(at));
  }
  const int last_block = target.num_blocks() - 1;
  if (target.horizon().receding && source.horizon().receding)
    copy_block(last_block, source.num_blocks() - 1);
  return out;
}

}  // namespace t2m::optimization
