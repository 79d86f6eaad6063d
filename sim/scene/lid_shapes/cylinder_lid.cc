// A round cap: MuJoCo's cylinder primitive.
#include "sim/scene/lid_profile.h"
#include "sim/scene/lid_shape.h"
#include "sim/scene/xml_element.h"

namespace t2m::sim {
namespace {

void BuildCylinder(const LidProfile& profile, double half_height,
                   XmlElement& geom, XmlElement&) {
  geom.Set("type", "cylinder").Set("size", {profile.radius(), half_height});
}

}  // namespace

LidShapeSpec CylinderLid() {
  LidShapeSpec spec;
  spec.shape = LidShape::kCylinder;
  spec.name = "cylinder";
  spec.sides = 0;
  spec.success_time_limit = 2.5;  // the paper's, method.md "Metrics"
  spec.default_config = "configs/tac2motion_cylinder.yaml";
  spec.build_geometry = BuildCylinder;
  return spec;
}

}  // namespace t2m::sim
