// Rim geometry the optimizers differentiate: where a fingertip's capsule
// axis sits when its pad touches the rim at a lid-frame polar angle, with
// the derivative along the rim, and a smooth-enough clearance measure for
// swing fingers. Built on sim::LidProfile.
#ifndef T2M_OPTIMIZATION_GAIT_RIM_GEOMETRY_H_
#define T2M_OPTIMIZATION_GAIT_RIM_GEOMETRY_H_

#include <array>

#include "sim/scene/lid_profile.h"

namespace t2m::optimization {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

struct RimContact {
  Vec2 point;    // m, lid frame: rim point moved `offset` along its normal
  Vec2 dpoint;   // d point / d polar angle (m/rad)
  Vec2 ddpoint;  // second derivative (m/rad²)
};

// The rim point at lid-frame polar angle `psi`, moved out along the rim's
// outward normal by `offset` (m; negative presses in).
RimContact RimContactAt(const sim::LidProfile& profile, double psi,
                        double offset);

// Rotation of a lid-frame 2D vector by the lid angle, and its derivative.
Vec2 Rotate(double angle, const Vec2& v);
Vec2 RotateDerivative(double angle, const Vec2& v);  // d/dangle Rotate

// Clearance of a lid-frame point from the lid (m): |p| − r for the circle,
// max over sides of (n_i·p − r) for a polygon (the distance to the nearest
// side's line: the polygon's sharp-cornered offset). `gradient` (d/dp) is
// written when not null.
double SupportDistance(const sim::LidProfile& profile, const Vec2& p,
                       Vec2* gradient = nullptr);
// Its Hessian (row-major 2×2): (I − ûûᵀ)/|p| for the circle, 0 for a
// polygon (linear on each side).
std::array<double, 4> SupportDistanceHessian(const sim::LidProfile& profile,
                                             const Vec2& p);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_RIM_GEOMETRY_H_
