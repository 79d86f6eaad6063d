// Shadow's PST fingertip sensors to the bridge's pressure readings: raw
// sensor units (sr_robot_msgs/ShadowPST.pressure, FF, MF, RF, LF, TH) to
// the calibrated [0, 1] that `tactile.observation: pressure` trains on,
// reading = clamp((raw − zero) / (full_scale − zero), 0, 1). The sensor's
// zero and its saturation are measured per hand (unloaded, and pressed to
// the force the policy's pressure_full_scale names): ros.pst_zero and
// ros.pst_full_scale.
#ifndef T2M_HW_ROS_PST_CALIBRATION_H_
#define T2M_HW_ROS_PST_CALIBRATION_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::hw::ros_bridge {

struct PstCalibration {
  double zero = 0;           // raw units read unloaded
  double full_scale = 1000;  // raw units read at the policy's full scale
};

// Calibrated readings in the bridge's finger order (the same FF, MF, RF,
// LF, TH). False with a one-line `error` for a message of the wrong size.
bool CalibratePst(const std::vector<int16_t>& raw, const PstCalibration& cal,
                  std::array<double, sim::kNumFingers>* pressure,
                  std::string* error);

}  // namespace t2m::hw::ros_bridge

#endif  // T2M_HW_ROS_PST_CALIBRATION_H_
