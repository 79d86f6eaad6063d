#include "sim/scene/lid_shape.h"

#include <sstream>
#include <stdexcept>

#include "common/name_lists.h"

namespace t2m::sim {

// Defined in sim/scene/lid_shapes/<name>_lid.cc, one file per shape.
LidShapeSpec CylinderLid();
LidShapeSpec SquareLid();
LidShapeSpec HexagonLid();

const std::vector<LidShapeSpec>& LidShapeRegistry() {
  // One line per shape; the order is the order of every --lid list.
  static const std::vector<LidShapeSpec> registry = {
      CylinderLid(),
      SquareLid(),
      HexagonLid(),
  };
  return registry;
}

const LidShapeSpec& SpecOf(LidShape shape) {
  for (const LidShapeSpec& spec : LidShapeRegistry())
    if (spec.shape == shape) return spec;
  throw std::logic_error("lid shape " +
                         std::to_string(static_cast<int>(shape)) +
                         " has no registry entry (sim/scene/lid_shape.cc)");
}

const LidShapeSpec& FindLidShape(const std::string& name) {
  for (const LidShapeSpec& spec : LidShapeRegistry())
    if (spec.name == name) return spec;
  throw std::invalid_argument("unknown lid shape '" + name + "': expected " +
                              common::OrList(LidShapeNames()));
}

std::string LidShapeName(LidShape shape) { return SpecOf(shape).name; }

LidShape ParseLidShape(const std::string& name) {
  return FindLidShape(name).shape;
}

std::vector<std::string> LidShapeNames() {
  std::vector<std::string> names;
  for (const LidShapeSpec& spec : LidShapeRegistry())
    names.push_back(spec.name);
  return names;
}

std::vector<LidShape> AllLidShapes() {
  std::vector<LidShape> shapes;
  for (const LidShapeSpec& spec : LidShapeRegistry())
    shapes.push_back(spec.shape);
  return shapes;
}

std::string LidShapeChoices() { return common::Joined(LidShapeNames(), " | "); }

std::string AllLidShapesList() { return common::Joined(LidShapeNames(), ","); }

std::vector<LidShape> ParseLidShapeList(const std::string& comma_separated,
                                        const std::string& what) {
  const std::string where = what + " '" + comma_separated + "'";
  std::vector<LidShape> shapes;
  std::stringstream list(comma_separated);
  for (std::string name; std::getline(list, name, ',');) {
    if (name.empty())
      throw std::invalid_argument(where + ": an empty shape name");
    const LidShape shape = ParseLidShape(name);
    for (LidShape seen : shapes)
      if (seen == shape) {
        std::string message = where;
        message.append(" names ").append(name).append(" twice");
        throw std::invalid_argument(message);
      }
    shapes.push_back(shape);
  }
  if (shapes.empty())
    throw std::invalid_argument(what + ": no shape given (expected e.g. " +
                                AllLidShapesList() + ")");
  return shapes;
}

}  // namespace t2m::sim
