// A hexagonal cap: a real prism mesh (12 vertices; MuJoCo takes the hull).
#include <vector>

#include "sim/scene/lid_profile.h"
#include "sim/scene/lid_shape.h"
#include "sim/scene/xml_element.h"

namespace t2m::sim {
namespace {

void BuildHexagon(const LidProfile& profile, double half_height,
                  XmlElement& geom, XmlElement& asset) {
  std::vector<double> vertices;
  for (double z : {-half_height, half_height})
    for (const auto& c : profile.Corners())
      vertices.insert(vertices.end(), {c[0], c[1], z});
  asset.Add("mesh").Set("name", "lid_hexagon").Set("vertex", vertices);
  geom.Set("type", "mesh").Set("mesh", "lid_hexagon");
}

}  // namespace

LidShapeSpec HexagonLid() {
  LidShapeSpec spec;
  spec.shape = LidShape::kHexagon;
  spec.name = "hexagon";
  spec.sides = 6;
  spec.success_time_limit = 3.5;  // the paper's, method.md "Metrics"
  spec.default_config = "configs/tac2motion_hexagon.yaml";
  spec.build_geometry = BuildHexagon;
  return spec;
}

}  // namespace t2m::sim
