#include "hw/ros/pst_calibration.h"

#include <algorithm>

namespace t2m::hw::ros_bridge {

bool CalibratePst(const std::vector<int16_t>& raw, const PstCalibration& cal,
                  std::array<double, sim::kNumFingers>* pressure,
                  std::string* error) {
  if (raw.size() != static_cast<size_t>(sim::kNumFingers)) {
    *error = "ShadowPST has " + std::to_string(raw.size()) +
             " pressures, expected 5 (FF, MF, RF, LF, TH)";
    return false;
  }
  const double span = cal.full_scale - cal.zero;
  for (int f = 0; f < sim::kNumFingers; ++f)
    (*pressure)[f] = std::clamp((raw[f] - cal.zero) / span, 0.0, 1.0);
  return true;
}

}  // namespace t2m::hw::ros_bridge
