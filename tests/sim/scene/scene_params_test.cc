#include "sim/scene/scene_params.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace t2m::sim {
namespace {

std::string ValidationError(const SceneParams& p) {
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SceneParams, DefaultsAreValid) { EXPECT_EQ(ValidationError({}), ""); }

TEST(SceneParams, ErrorsNameTheField) {
  SceneParams p;
  p.lid.radius = 0.05;
  EXPECT_NE(ValidationError(p).find("lid.radius"), std::string::npos);
  p = {};
  p.taxels_per_finger = 0;
  EXPECT_NE(ValidationError(p).find("taxels_per_finger"), std::string::npos);
  p = {};
  p.lid.damping = -1;
  EXPECT_NE(ValidationError(p).find("lid.damping"), std::string::npos);
  p = {};
  p.max_constraint_rows = 0;
  EXPECT_NE(ValidationError(p).find("scene.max_constraint_rows"),
            std::string::npos);
}

TEST(SceneParams, ParsesLidShapes) {
  EXPECT_EQ(ParseLidShape("cylinder"), LidShape::kCylinder);
  EXPECT_EQ(ParseLidShape("square"), LidShape::kSquare);
  EXPECT_EQ(ParseLidShape("hexagon"), LidShape::kHexagon);
  EXPECT_EQ(LidShapeName(LidShape::kHexagon), "hexagon");
  try {
    ParseLidShape("cone");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cone"), std::string::npos);
  }
}

}  // namespace
}  // namespace t2m::sim
