// A stand-in for Shadow's sr_robot driver in the ROS adapter's test, in
// roscpp like the real one: it takes trajectory_msgs/JointTrajectory on
// /rh_trajectory_controller/command (the coupled J0 split evenly into J1
// and J2), moves each joint to the last point's position by its
// time_from_start, and publishes /joint_states at 100 Hz, alphabetically
// named as the real driver does. Private parameters: ~silence_after (s,
// stop publishing then; 0 = never), ~start (rad, every finger joint's
// first position) and ~pst (publish sr_robot_msgs/ShadowPST on /rh/tactile
// at 100 Hz, raw pressures 100, 200, 300, 400, 500 for FF, MF, RF, LF,
// TH, as the real driver's PST sensors). Prints what it received when it
// shuts down (SIGINT).
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include "hw/ros/shadow_pst_msg.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

namespace {

constexpr double kRate = 100;  // Hz, as the real driver's /joint_states

struct Joint {
  double position = 0, velocity = 0, target = 0;
  double reach_time = 0;  // s (ros time) by which to be at the target
};

class FakeDriver {
 public:
  explicit FakeDriver(double start) {
    for (const char* finger : {"FF", "LF", "MF", "RF", "TH"}) {
      const int last = std::string(finger) == "FF" ||
                               std::string(finger) == "MF" ||
                               std::string(finger) == "RF"
                           ? 4
                           : 5;
      for (int j = 1; j <= last; ++j)
        joints_[std::string("rh_") + finger + "J" + std::to_string(j)] = {};
    }
    joints_["rh_WRJ1"] = {};
    joints_["rh_WRJ2"] = {};
    for (auto& [name, joint] : joints_)
      if (name.rfind("rh_WR", 0) != 0) joint.position = joint.target = start;
  }

  void OnTrajectory(const trajectory_msgs::JointTrajectory::ConstPtr& t) {
    ++trajectories_;
    if (t->points.empty()) return;
    const auto& point = t->points.back();
    if (point.positions.size() != t->joint_names.size()) {
      ++malformed_;
      return;
    }
    const double reach =
        ros::Time::now().toSec() + point.time_from_start.toSec();
    bool coupled = false;
    for (size_t i = 0; i < t->joint_names.size(); ++i) {
      std::string name = t->joint_names[i];
      if (name.size() > 2 && name.compare(name.size() - 2, 2, "J0") == 0) {
        const std::string base = name.substr(0, name.size() - 1);
        Set(base + "1", point.positions[i] / 2, reach);
        Set(base + "2", point.positions[i] / 2, reach);
        coupled = true;
      } else {
        Set(name, point.positions[i], reach);
      }
    }
    coupled_ += coupled;
  }

  void Step(double now, double dt) {
    for (auto& [name, j] : joints_) {
      const double remaining = std::max(j.reach_time - now, dt);
      const double move =
          (j.target - j.position) * std::min(1.0, dt / remaining);
      j.position += move;
      j.velocity = move / dt;
    }
  }

  sensor_msgs::JointState State() const {
    sensor_msgs::JointState s;
    s.header.stamp = ros::Time::now();
    for (const auto& [name, j] : joints_) {  // std::map: alphabetical
      s.name.push_back(name);
      s.position.push_back(j.position);
      s.velocity.push_back(j.velocity);
      s.effort.push_back(0);
    }
    return s;
  }

  void Report() const {
    std::printf(
        "fake driver: %lld trajectories received (%lld with coupled J0, %lld "
        "malformed, %lld unknown joints)\n",
        trajectories_, coupled_, malformed_, unknown_);
    std::fflush(stdout);
  }

 private:
  void Set(const std::string& name, double value, double reach) {
    auto it = joints_.find(name);
    if (it == joints_.end()) {
      ++unknown_;
      return;
    }
    it->second.target = value;
    it->second.reach_time = reach;
  }

  std::map<std::string, Joint> joints_;
  long long trajectories_ = 0, coupled_ = 0, malformed_ = 0, unknown_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fake_shadow_driver");
  ros::NodeHandle nh, private_nh("~");
  double silence_after = 0, start = 0.2;
  private_nh.param("silence_after", silence_after, 0.0);
  private_nh.param("start", start, 0.2);
  bool pst = false;
  private_nh.param("pst", pst, false);
  ros::Publisher pst_states;
  t2m::hw::ros_bridge::ShadowPst pst_state;
  if (pst) {
    pst_states =
        nh.advertise<t2m::hw::ros_bridge::ShadowPst>("/rh/tactile", 10);
    pst_state.pressure = {100, 200, 300, 400, 500};
    pst_state.temperature = {30, 30, 30, 30, 30};
  }
  FakeDriver driver(start);
  ros::Subscriber commands =
      nh.subscribe("/rh_trajectory_controller/command", 10,
                   &FakeDriver::OnTrajectory, &driver);
  ros::Publisher states =
      nh.advertise<sensor_msgs::JointState>("/joint_states", 10);
  ros::Rate rate(kRate);
  const double begin = ros::Time::now().toSec();
  while (ros::ok()) {
    ros::spinOnce();
    const double now = ros::Time::now().toSec();
    driver.Step(now, 1 / kRate);
    if (silence_after <= 0 || now - begin < silence_after)
      states.publish(driver.State());
    if (pst) {
      pst_state.header.stamp = ros::Time::now();
      pst_states.publish(pst_state);
    }
    rate.sleep();
  }
  driver.Report();
  return 0;
}
