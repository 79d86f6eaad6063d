// The lid shapes the toolkit knows, as a registry (one entry per shape, in
// lid_shape.cc; each shape's facts in sim/scene/lid_shapes/<name>_lid.cc).
// Everything shape-specific reads its entry: the rim profile (sides), the
// MJCF geometry, the success-time limit of SR, the default config, and every
// command's --lid choices and help. Adding a shape: its file, a value in
// `LidShape`, its declaration and line in lid_shape.cc, and its default
// config; the factory test (tests/sim/scene/lid_shape_registry_test.cc)
// and every test that runs over AllLidShapes() then cover it.
#ifndef T2M_SIM_SCENE_LID_SHAPE_H_
#define T2M_SIM_SCENE_LID_SHAPE_H_

#include <string>
#include <vector>

namespace t2m::sim {

enum class LidShape { kCylinder, kSquare, kHexagon };

class LidProfile;
class XmlElement;

struct LidShapeSpec {
  LidShape shape = LidShape::kCylinder;
  std::string name;  // the config and command-line name, e.g. "hexagon"
  int sides = 0;     // regular polygon sides; 0 is the circle
  // SR counts a first revolution within this limit (method.md, "Metrics").
  double success_time_limit = 2.5;  // s
  std::string default_config;       // relative to the repository root
  // Gives the lid geom its type and size; may add an asset (a mesh).
  void (*build_geometry)(const LidProfile& profile, double half_height,
                         XmlElement& geom, XmlElement& asset) = nullptr;
};

// Every shape, in the order commands list them.
const std::vector<LidShapeSpec>& LidShapeRegistry();
const LidShapeSpec& SpecOf(LidShape shape);
// Throws std::invalid_argument "unknown lid shape 'x': expected cylinder,
// square or hexagon" for a name that is not registered.
const LidShapeSpec& FindLidShape(const std::string& name);

std::string LidShapeName(LidShape shape);
LidShape ParseLidShape(const std::string& name);
std::vector<std::string> LidShapeNames();
std::vector<LidShape> AllLidShapes();  // registry order (tests run over it)
// "cylinder | square | hexagon" (help text) and "cylinder,square,hexagon".
std::string LidShapeChoices();
std::string AllLidShapesList();
// "cylinder,square" → shapes, each checked, none twice, at least one:
// what every --lid list and randomization.lid_shapes go through.
std::vector<LidShape> ParseLidShapeList(const std::string& comma_separated,
                                        const std::string& what);

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_LID_SHAPE_H_
