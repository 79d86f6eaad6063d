// The ROS adapter's ROS-free part: the driver's joint naming (its config
// keys are tested with the others in joint_map_test.cc).
#include <gtest/gtest.h>

#include <algorithm>

#include "hw/joint_map.h"
#include "hw/ros/driver_naming.h"
#include "hw/ros/pst_calibration.h"

namespace t2m::hw::ros_bridge {
namespace {

// The 24 joints as Shadow's driver lists them: alphabetically, with the
// configured prefix.
void DriverState(const std::string& prefix, std::vector<std::string>* names,
                 std::vector<double>* q) {
  std::vector<std::string> bridge = StateJointNames();
  std::sort(bridge.begin(), bridge.end());
  for (const std::string& n : bridge) {
    names->push_back(ToDriverName(n, prefix));
    q->push_back(0.01 * static_cast<double>(names->size()));
  }
}

TEST(DriverNaming, PrefixesRoundTrip) {
  EXPECT_EQ(ToDriverName("rh_FFJ1", "lh_"), "lh_FFJ1");
  EXPECT_EQ(FromDriverName("lh_FFJ1", "lh_"), "rh_FFJ1");
  EXPECT_EQ(FromDriverName("rh_FFJ1", "lh_"), "");
  EXPECT_EQ(ToDriverName("rh_FFJ0", "rh_"), "rh_FFJ0");
}

TEST(DriverNaming, ReadsTheDriverStateByNameWithWristAndExtraJ0) {
  std::vector<std::string> names;
  std::vector<double> q;
  DriverState("lh_", &names, &q);
  names.push_back("lh_FFJ0");  // some driver setups publish the sum too
  q.push_back(99);
  DriverJoints out;
  std::string error;
  ASSERT_TRUE(ReadDriverJoints(names, q, {}, {}, "lh_", &out, &error)) << error;
  for (size_t i = 0; i + 1 < names.size(); ++i) {
    const std::string bridge = FromDriverName(names[i], "lh_");
    const int j = FingerJointIndex(bridge);
    if (j >= 0) {
      EXPECT_DOUBLE_EQ(out.position[j], q[i]) << bridge;
    } else if (bridge == "rh_WRJ1") {
      EXPECT_DOUBLE_EQ(out.wrist_position[0], q[i]);
    } else {
      EXPECT_EQ(bridge, "rh_WRJ2");
      EXPECT_DOUBLE_EQ(out.wrist_position[1], q[i]);
    }
  }
  EXPECT_DOUBLE_EQ(out.velocity[0], 0);  // empty velocity → zeros
}

TEST(DriverNaming, MissingJointsAndSizeMismatchesAreNamed) {
  std::vector<std::string> names;
  std::vector<double> q;
  DriverState("rh_", &names, &q);
  DriverJoints out;
  std::string error;
  EXPECT_FALSE(ReadDriverJoints(names, q, {1.0}, {}, "rh_", &out, &error));
  EXPECT_NE(error.find("1 velocities"), std::string::npos) << error;
  const auto it = std::find(names.begin(), names.end(), "rh_MFJ3");
  q.erase(q.begin() + (it - names.begin()));
  names.erase(it);
  EXPECT_FALSE(ReadDriverJoints(names, q, {}, {}, "rh_", &out, &error));
  EXPECT_NE(error.find("missing joint rh_MFJ3"), std::string::npos) << error;
  EXPECT_FALSE(ReadDriverJoints(names, q, {}, {}, "lh_", &out, &error))
      << "a wrong prefix must not read as a hand";
}

// Shadow's PST raw units to the [0, 1] the pressure policy trains on.
TEST(PstCalibration, RawToCalibratedClampedAndSizeChecked) {
  std::array<double, sim::kNumFingers> p{};
  std::string error;
  ASSERT_TRUE(CalibratePst({100, 350, 600, 50, 900}, {100, 600}, &p, &error));
  EXPECT_DOUBLE_EQ(p[0], 0.0);
  EXPECT_DOUBLE_EQ(p[1], 0.5);
  EXPECT_DOUBLE_EQ(p[2], 1.0);
  EXPECT_DOUBLE_EQ(p[3], 0.0);  // below the zero: no negative pressure
  EXPECT_DOUBLE_EQ(p[4], 1.0);  // saturated
  EXPECT_FALSE(CalibratePst({1, 2, 3}, {}, &p, &error));
  EXPECT_EQ(error,
            "ShadowPST has 3 pressures, expected 5 (FF, MF, RF, LF, TH)");
}

}  // namespace
}  // namespace t2m::hw::ros_bridge
