// The bottle (fixed) and the lid (hinge about +z, guides on the rim).
#include <cmath>
#include <string>

#include "sim/scene/lid_profile.h"
#include "sim/scene/scene_builder.h"

namespace t2m::sim {
namespace {

constexpr int kLidContype = 0;
// The bottle neck is narrower than the lid, so fingertips can reach under
// the rim's mid-height without touching the bottle.
constexpr double kBottleRadiusFraction = 0.75;
constexpr int kLidConaffinity = 1;  // collides with the hand (contype 1)

void AddLidGeom(const SceneParams& p, const LidProfile& profile,
                XmlElement& lid, XmlElement& asset) {
  XmlElement& geom = lid.Add("geom");
  geom.Set("name", kLidGeomName)
      .Set("mass", p.lid.mass)
      .Set("friction", {p.lid.friction, 0.005, 0.0001})
      .Set("contype", kLidContype)
      .Set("conaffinity", kLidConaffinity)
      .Set("condim", 3)
      .Set("rgba", {0.85, 0.3, 0.2, 1});
  // The shape's own geometry (sim/scene/lid_shapes/<name>_lid.cc).
  SpecOf(p.lid.shape).build_geometry(profile, p.lid.height / 2, geom, asset);
}

void AddGuides(const SceneParams& p, const LidProfile& profile,
               XmlElement& lid) {
  // Guides sit on the rim at mid-height of the lid's side, evenly spaced by
  // arc length, each box aligned with the local rim tangent. Sites: they
  // move with the lid but never collide.
  const double spacing = profile.Perimeter() / p.lid.num_guides;
  const double g = p.lid.guide_half_size;
  for (int i = 0; i < p.lid.num_guides; ++i) {
    const RimPoint rim = profile.PointAtArc(i * spacing);
    const double yaw = std::atan2(rim.normal[1], rim.normal[0]);
    lid.Add("site")
        .Set("name", GuideSiteName(i))
        .Set("type", "box")
        .Set("size", {g, g, g})
        .Set("pos", {rim.position[0], rim.position[1], 0.0})
        .Set("quat", {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)})
        .Set("group", 3)
        .Set("rgba", {0.1, 0.8, 0.2, 0.8});
  }
}

}  // namespace

void AddBottleAndLid(const SceneParams& p, XmlElement& worldbody,
                     XmlElement& asset) {
  const double bottle_half = p.bottle_height / 2;
  worldbody.Add("geom")
      .Set("name", "bottle")
      .Set("type", "cylinder")
      .Set("size", {kBottleRadiusFraction * p.lid.radius, bottle_half})
      .Set("pos", {0, 0, bottle_half})
      .Set("contype", kLidContype)
      .Set("conaffinity", kLidConaffinity)
      .Set("rgba", {0.3, 0.5, 0.9, 0.6});

  XmlElement& lid = worldbody.Add("body");
  lid.Set("name", kLidBodyName)
      .Set("pos", {0, 0, p.bottle_height + p.lid.height / 2});
  lid.Add("joint")
      .Set("name", kLidJointName)
      .Set("type", "hinge")
      .Set("axis", {0, 0, 1})
      .Set("limited", "false")
      .Set("stiffness", p.lid.stiffness)
      .Set("damping", p.lid.damping)
      .Set("frictionloss", p.lid.friction_loss + p.lid.brake_torque)
      // MuJoCo's dry friction is a soft constraint that lets a loaded joint
      // creep; a high impedance keeps the creep under ~1e-3 rad/s.
      .Set("solimpfriction", {0.99, 0.9999, 0.001})
      .Set("armature", p.lid.armature);
  const LidProfile profile(p.lid.shape, p.lid.radius);
  AddLidGeom(p, profile, lid, asset);
  AddGuides(p, profile, lid);
  lid.Add("site").Set("name", "lid_top").Set("pos", {0, 0, p.lid.height / 2});
}

}  // namespace t2m::sim
