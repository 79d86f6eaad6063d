// A square cap: MuJoCo's box primitive, half-width = the inscribed radius.
#include "sim/scene/lid_profile.h"
#include "sim/scene/lid_shape.h"
#include "sim/scene/xml_element.h"

namespace t2m::sim {
namespace {

void BuildSquare(const LidProfile& profile, double half_height,
                 XmlElement& geom, XmlElement&) {
  geom.Set("type", "box")
      .Set("size", {profile.radius(), profile.radius(), half_height});
}

}  // namespace

LidShapeSpec SquareLid() {
  LidShapeSpec spec;
  spec.shape = LidShape::kSquare;
  spec.name = "square";
  spec.sides = 4;
  spec.success_time_limit = 5.0;  // the paper's, method.md "Metrics"
  spec.default_config = "configs/tac2motion_square.yaml";
  spec.build_geometry = BuildSquare;
  return spec;
}

}  // namespace t2m::sim
