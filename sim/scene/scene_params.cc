#include "sim/scene/scene_params.h"

#include "common/param_check.h"

#include <cmath>
#include <stdexcept>

namespace t2m::sim {
using common::Require;
std::string LidShapeName(LidShape shape) {
  switch (shape) {
    case LidShape::kCylinder:
      return "cylinder";
    case LidShape::kSquare:
      return "square";
    case LidShape::kHexagon:
      return "hexagon";
  }
  return "unknown";
}

LidShape ParseLidShape(const std::string& name) {
  if (name == "cylinder") return LidShape::kCylinder;
  if (name == "square") return LidShape::kSquare;
  if (name == "hexagon") return LidShape::kHexagon;
  throw std::invalid_argument("unknown lid shape '" + name +
                              "': expected cylinder, square or hexagon");
}

void SceneParams::Validate() const {
  Require(lid.radius >= kMinLidRadius - 1e-12 &&
              lid.radius <= kMaxLidRadius + 1e-12,
          "lid.radius", lid.radius, "[0.030, 0.045] m");
  Require(lid.height >= 0.005 && lid.height <= 0.05, "lid.height", lid.height,
          "[0.005, 0.05] m");
  Require(lid.mass > 0, "lid.mass", lid.mass, "> 0 kg");
  Require(lid.friction > 0 && lid.friction <= 10, "lid.friction", lid.friction,
          "(0, 10]");
  Require(fingertip_friction > 0 && fingertip_friction <= 10,
          "scene.fingertip_friction", fingertip_friction, "(0, 10]");
  Require(lid.stiffness >= 0, "lid.stiffness", lid.stiffness, ">= 0");
  Require(lid.damping >= 0 && lid.damping <= 100, "lid.damping", lid.damping,
          "[0, 100] N·m·s/rad");
  Require(lid.friction_loss >= 0, "lid.friction_loss", lid.friction_loss,
          ">= 0");
  Require(lid.armature > 0, "lid.armature", lid.armature, "> 0");
  Require(lid.num_guides >= 1 && lid.num_guides <= 256, "lid.num_guides",
          lid.num_guides, "[1, 256]");
  Require(lid.guide_half_size > 0 && lid.guide_half_size < 0.01,
          "lid.guide_half_size", lid.guide_half_size, "(0, 0.01) m");
  Require(taxels_per_finger >= 1 && taxels_per_finger <= 64,
          "taxels_per_finger", taxels_per_finger, "[1, 64]");
  Require(max_contacts >= 1 && max_contacts <= 10000, "scene.max_contacts",
          max_contacts, "[1, 10000]");
  Require(max_constraint_rows >= 1 && max_constraint_rows <= 10000,
          "scene.max_constraint_rows", max_constraint_rows, "[1, 10000]");
  Require(timestep > 0 && timestep <= 0.02, "timestep", timestep,
          "(0, 0.02] s");
  Require(bottle_height > 0.02, "bottle_height", bottle_height, "> 0.02 m");
  Require(hand.joint_damping >= 0, "hand.joint_damping", hand.joint_damping,
          ">= 0");
  Require(hand.joint_armature > 0, "hand.joint_armature", hand.joint_armature,
          "> 0");
  for (double v : hand.palm_position)
    Require(std::isfinite(v) && std::abs(v) < 0.5, "hand.palm_position", v,
            "finite, |x| < 0.5 m");
}

}  // namespace t2m::sim
