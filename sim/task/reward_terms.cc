#include "sim/task/reward_terms.h"

#include <algorithm>
#include <cmath>

namespace t2m::sim {
namespace {

double AxisAngle(const std::array<double, 3>& a,
                 const std::array<double, 3>& b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::acos(std::clamp(dot, -1.0, 1.0));
}

}  // namespace

double ContactPressureReward(const FingerValues& g) {
  double sum = 0;
  for (double v : g) sum += v;
  return sum;
}

double ContactReleaseReward(const std::array<bool, kNumFingers>& was,
                            const std::array<bool, kNumFingers>& is) {
  double released = 0;
  for (int i = 0; i < kNumFingers; ++i) released += (was[i] && !is[i]) ? 1 : 0;
  return released;
}

double RotationReward(const FingerValues& g, double lid_delta) {
  return ContactPressureReward(g) * lid_delta;
}

double AngleDirectionPenalty(const std::array<double, 3>& lid_axis,
                             const std::array<double, 3>& desired_axis) {
  return -AxisAngle(lid_axis, desired_axis);
}

double ActionPenalty(const double* a, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += a[i] * a[i];
  return -sum;
}

double WorkPenalty(const double* torque, const double* dq, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += std::abs(torque[i] * dq[i]);
  return -sum;
}

double GaitingReward(const FingerValues& g, const FingerPoints& p,
                     const FingerPoints& v, const std::array<double, 3>& z) {
  double sum = 0;
  for (int i = 0; i < kNumFingers; ++i) {
    const double w[3] = {p[i][1] * v[i][2] - p[i][2] * v[i][1],
                         p[i][2] * v[i][0] - p[i][0] * v[i][2],
                         p[i][0] * v[i][1] - p[i][1] * v[i][0]};
    const double wz = w[0] * z[0] + w[1] * z[1] + w[2] * z[2];
    sum += (wz > 0 ? 1.0 : (wz < 0 ? -1.0 : 0.0)) * g[i];
  }
  return sum;
}

double BaselineTwistReward(double lid_delta) {
  return 500.0 * std::clamp(lid_delta, -0.02, 0.02);
}

double BaselineFingertipDistanceReward(const FingerValues& d) {
  double sum = 0;
  for (double v : d) sum += std::clamp(0.1 / (2 * v + 0.03), 0.0, 2.0);
  return sum;
}

double BaselinePosePenalty(const std::array<double, 3>& lid_axis,
                           const std::array<double, 3>& desired_axis) {
  return -std::clamp(AxisAngle(lid_axis, desired_axis), 0.0, 1.0);
}

}  // namespace t2m::sim
