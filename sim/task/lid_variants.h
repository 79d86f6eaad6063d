// The lids a batch of envs draws from per episode, for one policy on every
// lid (RandomizationParams::lid_shapes and lid_radius): the shapes times an
// evenly spaced radius grid. Each variant is its own scene (a lid's shape
// and size change its geometry, guides and the hand's mount), built once.
#ifndef T2M_SIM_TASK_LID_VARIANTS_H_
#define T2M_SIM_TASK_LID_VARIANTS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "sim/task/env_params.h"

namespace t2m::sim {

struct LidVariant {
  LidShape shape = LidShape::kCylinder;
  double radius = 0.040;     // m
  std::string Name() const;  // e.g. "square 37.5 mm"
};

// Shape-major; only the configured lid when nothing varies.
std::vector<LidVariant> LidVariants(const EnvParams& params);

// `params` with its scene's lid replaced by `variant`.
EnvParams WithLid(const EnvParams& params, const LidVariant& variant);

// The variant an episode uses, from its seed: uniform over `count`,
// deterministic, and independent of the episode's other draws.
int DrawLidVariant(uint64_t episode_seed, int count);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_LID_VARIANTS_H_
