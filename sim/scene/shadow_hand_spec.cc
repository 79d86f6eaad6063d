#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

const char* FingerCode(Finger finger) {
  static constexpr const char* kCodes[kNumFingers] = {"FF", "MF", "RF", "LF",
                                                      "TH"};
  return kCodes[static_cast<int>(finger)];
}

std::string PadSiteName(Finger finger) {
  return std::string("rh_") + FingerCode(finger) + "_pad";
}

std::string TaxelSiteName(Finger finger, int taxel) {
  return std::string("rh_") + FingerCode(finger) + "_taxel_" +
         std::to_string(taxel);
}

bool IsCoupledJoint(const std::string& name) {
  for (const char* code : kCoupledFingerCodes)
    for (const char* j : {"J1", "J2"})
      if (name == std::string("rh_") + code + j) return true;
  return false;
}

}  // namespace t2m::sim
