#include "sim/scene/scene_builder.h"

#include <cstdio>

namespace t2m::sim {

std::string GuideSiteName(int guide) {
  char name[32];
  std::snprintf(name, sizeof(name), "lid_guide_%02d", guide);
  return name;
}

std::string BuildSceneXml(const SceneParams& params) {
  params.Validate();
  XmlElement root("mujoco");
  root.Set("model", "tac2motion_lid_" + LidShapeName(params.lid.shape));
  root.Add("compiler").Set("angle", "radian").Set("inertiafromgeom", "auto");
  // Euler integrates joint damping implicitly, which keeps the stiff finger
  // servos stable at the 1/120 s step.
  root.Add("option")
      .Set("timestep", params.timestep)
      .Set("integrator", "Euler")
      .Set("cone", "pyramidal")
      .Set("iterations", 30)
      // Capsule-vs-cylinder/mesh contacts go through MPR; 1e-5 m is ample
      // for millimetre contacts and cuts collision time by a third.
      .Set("mpr_tolerance", 1e-5)
      .Set("gravity", {0, 0, -9.81});
  root.Add("size")
      .Set("nconmax", params.max_contacts)
      .Set("njmax", params.max_constraint_rows);

  XmlElement& visual = root.Add("visual");
  visual.Add("global").Set("offwidth", 1280).Set("offheight", 720);

  XmlElement& defaults = root.Add("default");
  XmlElement& asset = root.Add("asset");
  XmlElement& worldbody = root.Add("worldbody");
  worldbody.Add("light")
      .Set("name", "top_light")
      .Set("pos", {0, 0, 1.0})
      .Set("dir", {0, 0, -1})
      .Set("directional", "true");
  XmlElement& actuator = root.Add("actuator");

  AddBottleAndLid(params, worldbody, asset);
  AddShadowHand(params, root, defaults, worldbody, actuator);
  return root.ToString();
}

}  // namespace t2m::sim
