// The scene's config keys (lid.*, scene.*, hand.*), each declared once with
// its unit, range and help: SceneParams::Validate() checks these ranges,
// and the env's table (sim/task/env_fields.h) includes them.
#ifndef T2M_SIM_SCENE_SCENE_FIELDS_H_
#define T2M_SIM_SCENE_SCENE_FIELDS_H_

#include <string>

#include "common/config_fields.h"
#include "sim/scene/scene_params.h"

namespace t2m::sim {

const common::ConfigFields<SceneParams>& SceneFields();

// "" when `a` and `b` describe the same scene (every key and the mount's
// unkeyed geometry), else the first key that differs: "lid.radius: 0.04
// vs 0.035".
std::string FirstSceneDifference(const SceneParams& a, const SceneParams& b);

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_SCENE_FIELDS_H_
