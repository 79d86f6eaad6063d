#include "sim/scene/scene_params.h"

#include "common/param_check.h"
#include "sim/scene/lid_shape.h"
#include "sim/scene/scene_fields.h"

#include <cmath>
#include <stdexcept>

namespace t2m::sim {
using common::Require;
void SceneParams::Validate() const {
  SceneFields().Validate(*this);  // every key's range
  SpecOf(lid.shape);              // a registered shape
  for (double v : hand.palm_position)
    Require(std::isfinite(v) && std::abs(v) < 0.5, "hand.palm_position", v,
            "finite, |x| < 0.5 m");
}

}  // namespace t2m::sim
