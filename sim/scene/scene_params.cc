#include "sim/scene/scene_params.h"

#include "common/param_check.h"
#include "sim/scene/lid_shape.h"
#include "sim/scene/scene_fields.h"

#include <cmath>
#include <stdexcept>

namespace t2m::sim {
using common::Require;

const char* HandActuationName(HandActuation actuation) {
  return actuation == HandActuation::kCoupled ? "coupled" : "independent";
}

HandActuation ParseHandActuation(const std::string& name) {
  if (name == "independent") return HandActuation::kIndependent;
  if (name == "coupled") return HandActuation::kCoupled;
  throw std::invalid_argument("hand.actuation '" + name +
                              "': expected independent or coupled");
}

void SceneParams::Validate() const {
  SceneFields().Validate(*this);  // every key's range
  SpecOf(lid.shape);              // a registered shape
  for (double v : hand.palm_position)
    Require(std::isfinite(v) && std::abs(v) < 0.5, "hand.palm_position", v,
            "finite, |x| < 0.5 m");
}

}  // namespace t2m::sim
