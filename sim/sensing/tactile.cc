#include "sim/sensing/tactile.h"

#include <algorithm>
#include <cmath>

#include "sim/scene/scene.h"

namespace t2m::sim {

void TactileReadings::Resize(int k) {
  taxels_per_finger = k;
  distance.assign(kNumFingers * k, 0.0);
  penetration.assign(kNumFingers * k, 0.0);
}

double TactileReadings::MaxDistance() const {
  return distance.empty() ? 0.0
                          : *std::max_element(distance.begin(), distance.end());
}

double PointBoxDistance(const double point[3], const double center[3],
                        const double rotation[9], const double half[3]) {
  const double rel[3] = {point[0] - center[0], point[1] - center[1],
                         point[2] - center[2]};
  double sq = 0;
  for (int a = 0; a < 3; ++a) {
    // Coordinate along the box's axis a: column a of the rotation.
    const double local = rel[0] * rotation[a] + rel[1] * rotation[3 + a] +
                         rel[2] * rotation[6 + a];
    const double excess = std::abs(local) - half[a];
    if (excess > 0) sq += excess * excess;
  }
  return std::sqrt(sq);
}

void TactileFromDistances(double epsilon, TactileReadings& out) {
  const int k = out.taxels_per_finger;
  for (int f = 0; f < kNumFingers; ++f) {
    double sum = 0;
    bool contact = false;
    for (int j = 0; j < k; ++j) {
      const double cd = Penetration(out.distance[f * k + j], epsilon);
      out.penetration[f * k + j] = cd;
      sum += cd;
      contact = contact || cd > 0;
    }
    out.grasp_quality[f] = sum / k;
    out.in_contact[f] = contact;
  }
}

double NearestCentreDistance(const double p[3], const double* points,
                             const std::vector<int>& index) {
  double best_sq = INFINITY;
  for (int i : index) {
    const double* c = points + 3 * i;
    const double sq = (p[0] - c[0]) * (p[0] - c[0]) +
                      (p[1] - c[1]) * (p[1] - c[1]) +
                      (p[2] - c[2]) * (p[2] - c[2]);
    best_sq = std::min(best_sq, sq);
  }
  return std::sqrt(best_sq);
}

void PadGuideDistances(const Scene& scene, const mjData* d,
                       std::array<double, kNumFingers>& out) {
  const SceneIndex& index = scene.index();
  for (int f = 0; f < kNumFingers; ++f)
    out[f] = NearestCentreDistance(d->site_xpos + 3 * index.pad_site[f],
                                   d->site_xpos, index.guide_site);
}

void ComputeTactile(const Scene& scene, const mjModel* m, const mjData* d,
                    double epsilon, TactileReadings& out) {
  const SceneIndex& index = scene.index();
  const int n = static_cast<int>(index.taxel_site.size());
  const int num_guides = static_cast<int>(index.guide_site.size());
  // Largest guide bounding-sphere radius (all guides share a size today).
  double bound = 0;
  for (int g : index.guide_site) {
    const double* h = m->site_size + 3 * g;
    bound = std::max(bound, std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]));
  }
  for (int t = 0; t < n; ++t) {
    const double* p = d->site_xpos + 3 * index.taxel_site[t];
    // Exact nearest box, cheaply: start from the nearest centre, then test
    // only boxes whose bounding sphere could hold something closer.
    int nearest = 0;
    double nearest_sq = INFINITY;
    for (int i = 0; i < num_guides; ++i) {
      const double* c = d->site_xpos + 3 * index.guide_site[i];
      const double sq = (p[0] - c[0]) * (p[0] - c[0]) +
                        (p[1] - c[1]) * (p[1] - c[1]) +
                        (p[2] - c[2]) * (p[2] - c[2]);
      if (sq < nearest_sq) nearest_sq = sq, nearest = i;
    }
    auto box_distance = [&](int i) {
      const int g = index.guide_site[i];
      return PointBoxDistance(p, d->site_xpos + 3 * g, d->site_xmat + 9 * g,
                              m->site_size + 3 * g);
    };
    double best = box_distance(nearest);
    for (int i = 0; i < num_guides; ++i) {
      if (i == nearest) continue;
      const int g = index.guide_site[i];
      const double* c = d->site_xpos + 3 * g;
      const double reach = best + bound;
      const double sq = (p[0] - c[0]) * (p[0] - c[0]) +
                        (p[1] - c[1]) * (p[1] - c[1]) +
                        (p[2] - c[2]) * (p[2] - c[2]);
      if (sq < reach * reach) best = std::min(best, box_distance(i));
    }
    out.distance[t] = best;
  }
  TactileFromDistances(epsilon, out);
}

}  // namespace t2m::sim
