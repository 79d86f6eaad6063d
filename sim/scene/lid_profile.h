// The lid's horizontal cross-section (a circle or a regular polygon with the
// registered shape's sides, sim/scene/lid_shape.h) in the lid frame: rim
// points, normals and distances. Used by the scene builder to place guides, by
// tests and by the optimizers to target the rim.
#ifndef T2M_SIM_SCENE_LID_PROFILE_H_
#define T2M_SIM_SCENE_LID_PROFILE_H_

#include <array>
#include <vector>

#include "sim/scene/lid_shape.h"

namespace t2m::sim {

struct RimPoint {
  std::array<double, 2> position;  // m, lid frame
  std::array<double, 2> normal;    // outward unit normal
  std::array<double, 2> tangent;  // unit, counter-clockwise (opening) direction
};

class LidProfile {
 public:
  // radius: circle radius, or the polygon's inscribed radius.
  LidProfile(LidShape shape, double radius);

  int num_sides() const { return sides_; }  // 0 for the circle
  double radius() const { return radius_; }
  double Perimeter() const;
  // Point at arc length s (wrapped to [0, perimeter)), starting on the +x axis.
  RimPoint PointAtArc(double s) const;
  // Where the ray from the centre at polar angle `angle` meets the rim.
  RimPoint PointAtAngle(double angle) const;
  // Signed distance from (x, y) to the rim: > 0 outside, < 0 inside.
  double SignedDistance(double x, double y) const;
  // Polygon corners, counter-clockwise (empty for the circle).
  std::vector<std::array<double, 2>> Corners() const;

 private:
  int sides_;
  double radius_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_LID_PROFILE_H_
