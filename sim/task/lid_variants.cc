#include "sim/task/lid_variants.h"

#include <cstdio>

#include "common/seed_mix.h"

namespace t2m::sim {

std::string LidVariant::Name() const {
  char size[32];
  std::snprintf(size, sizeof size, " %.1f mm", radius * 1e3);
  return LidShapeName(shape) + size;
}

std::vector<LidVariant> LidVariants(const EnvParams& params) {
  const RandomizationParams& r = params.randomization;
  std::vector<LidShape> shapes = r.lid_shapes;
  if (shapes.empty()) shapes.push_back(params.scene.lid.shape);
  std::vector<double> radii{params.scene.lid.radius};
  if (r.lid_radius) {
    radii.clear();
    const int n = r.lid_radius_count;
    for (int i = 0; i < n; ++i)
      radii.push_back(n == 1 ? 0.5 * (r.lid_radius_min + r.lid_radius_max)
                             : r.lid_radius_min +
                                   (r.lid_radius_max - r.lid_radius_min) * i /
                                       (n - 1));
  }
  std::vector<LidVariant> variants;
  for (LidShape shape : shapes)
    for (double radius : radii) variants.push_back({shape, radius});
  return variants;
}

EnvParams WithLid(const EnvParams& params, const LidVariant& variant) {
  EnvParams p = params;
  p.scene.lid.shape = variant.shape;
  p.scene.lid.radius = variant.radius;
  return p;
}

int DrawLidVariant(uint64_t episode_seed, int count) {
  // A SplitMix64 finalizer of a salted seed: the env's own generator starts
  // from the unsalted seed, so this draw does not shift its stream.
  const uint64_t z = common::MixSeed(episode_seed ^ 0xD1B54A32D192ED03ull);
  return static_cast<int>(z % static_cast<uint64_t>(count));
}

}  // namespace t2m::sim
