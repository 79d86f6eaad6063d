// A pressure sensor per fingertip, as the real Shadow Hand's PST sensors
// give: one value per distal pad, not the taxel geometry the policy's
// rewards use. The simulated reading is the pad's total contact normal
// force (every contact of the distal collision geom: lid, bottle, another
// finger) through a calibration gain, with Gaussian noise, saturating at the
// sensor's full scale: reading = clamp(gain · (F + n) / full_scale, 0, 1).
#ifndef T2M_SIM_SENSING_FINGERTIP_PRESSURE_H_
#define T2M_SIM_SENSING_FINGERTIP_PRESSURE_H_

#include <mujoco/mujoco.h>

#include <array>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

class Scene;

struct PressureSensorParams {
  // Force at which the reading saturates (1.0). The pads press the lid
  // with 0.5-3 N while turning it; 10 N leaves headroom as a PST does.
  double full_scale = 10.0;  // N
  double gain = 1.0;         // calibration: reading per (force / full_scale)
  double noise_std = 0.05;   // N, per reading
};

// Per finger, the summed normal force (N, >= 0) of the distal pad's contacts.
// `data` must hold contacts and constraint forces of the same step: after
// mj_forward, mj_step or mj_step2, not after mj_step1 (which rebuilds the
// contacts for the next step's solve).
void FingertipNormalForces(const Scene& scene, const mjModel* model,
                           const mjData* data,
                           std::array<double, kNumFingers>& force);

// The calibrated reading in [0, 1] of a pad pressed with `force` (N), with
// `noise` (N) added before the gain and the saturation.
double PressureReading(double force, double noise,
                       const PressureSensorParams& sensor);

}  // namespace t2m::sim

#endif  // T2M_SIM_SENSING_FINGERTIP_PRESSURE_H_
