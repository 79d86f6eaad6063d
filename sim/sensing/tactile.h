// Simulated tactile sensing (method.md, "Tactile sensing"): for taxel j of
// finger i, d = distance to the nearest contact guide, measured to the guide
// box surface (exact point-to-oriented-box distance; 0 inside the box);
// cd = clamp((ε − d)/ε, 0, 1); G_i = mean_j cd; finger i is in contact when
// any cd > 0.
#ifndef T2M_SIM_SENSING_TACTILE_H_
#define T2M_SIM_SENSING_TACTILE_H_

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

class Scene;

struct TactileReadings {
  int taxels_per_finger = 0;
  std::vector<double> distance;     // [5·k] m, to the nearest guide box
  std::vector<double> penetration;  // [5·k] cd in [0, 1]
  std::array<double, kNumFingers> grasp_quality{};  // G_i in [0, 1]
  std::array<bool, kNumFingers> in_contact{};
  // Per fingertip, the pressure sensor's calibrated reading in [0, 1]
  // (sim/sensing/fingertip_pressure.h); filled for tactile.observation:
  // pressure and by hwsim, 0 otherwise.
  std::array<double, kNumFingers> pressure{};

  void Resize(int k);
  double MaxDistance() const;  // max over all taxels (termination test)
};

// Distance (m) from a point to an oriented box (centre, 3×3 row-major
// rotation, half sizes); 0 when the point is inside.
double PointBoxDistance(const double point[3], const double center[3],
                        const double rotation[9], const double half[3]);

// cd from a distance and the contact threshold ε (m).
inline double Penetration(double distance, double epsilon) {
  const double v = (epsilon - distance) / epsilon;
  return v < 0 ? 0 : (v > 1 ? 1 : v);
}

// Fills `out` from distances alone (used by ComputeTactile and by tests on
// constructed states).
void TactileFromDistances(double epsilon, TactileReadings& out);

// Distance (m) from `point` to the nearest of `count` points stored as xyz
// triples at `points[3 * index[i]]` (e.g. guide centres in site_xpos).
double NearestCentreDistance(const double point[3], const double* points,
                             const std::vector<int>& index);

// Per finger, the distance (m) from its pad site to the nearest guide
// centre: the baseline's fingertip-to-keypoint distance (Lin et al.), which,
// unlike the taxel-to-box distance, keeps falling as a pad closes in.
void PadGuideDistances(const Scene& scene, const mjData* data,
                       std::array<double, kNumFingers>& out);

// Reads taxel and guide sites from `data` (site_xpos/xmat must be current).
void ComputeTactile(const Scene& scene, const mjModel* model,
                    const mjData* data, double epsilon, TactileReadings& out);

}  // namespace t2m::sim

#endif  // T2M_SIM_SENSING_TACTILE_H_
