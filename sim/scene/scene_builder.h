// Generates the MJCF of the lid-twisting scene from SceneParams: a right
// Shadow Hand (primitive geoms, 22 position actuators, wrist fixed) mounted
// palm-down above a fixed bottle whose lid turns on a hinge about the
// bottle's upward axis (+z, the opening direction is positive rotation).
#ifndef T2M_SIM_SCENE_SCENE_BUILDER_H_
#define T2M_SIM_SCENE_SCENE_BUILDER_H_

#include <string>

#include "sim/scene/scene_params.h"
#include "sim/scene/xml_element.h"

namespace t2m::sim {

// Names the rest of sim/ relies on.
inline constexpr const char* kLidBodyName = "lid";
inline constexpr const char* kLidJointName = "lid_hinge";
inline constexpr const char* kLidGeomName = "lid_geom";
inline constexpr const char* kPalmBodyName = "rh_palm";
std::string GuideSiteName(int guide);  // "lid_guide_03"

// Validates the parameters and returns the MJCF document.
std::string BuildSceneXml(const SceneParams& params);

// Adds the hand's default class to `defaults`, the palm and fingers under
// `worldbody` and its position actuators under `actuator` (22, or for the
// coupled hand 14 plus four on J0 tendons, added to `mujoco`'s <tendon>).
// Defined in hand_builder.cc.
void AddShadowHand(const SceneParams& params, XmlElement& mujoco,
                   XmlElement& defaults, XmlElement& worldbody,
                   XmlElement& actuator);

// Adds the bottle, the lid with its hinge and guides, and the hexagon mesh
// asset when needed. Defined in lid_builder.cc.
void AddBottleAndLid(const SceneParams& params, XmlElement& worldbody,
                     XmlElement& asset);

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_SCENE_BUILDER_H_
