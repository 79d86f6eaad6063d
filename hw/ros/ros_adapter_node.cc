#include "hw/ros/ros_adapter_node.h"

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <spdlog/spdlog.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hw/dds_participant.h"
#include "hw/hand_endpoint.h"
#include "hw/ros/driver_naming.h"
#include "hw/ros/master_uri.h"
#include "hw/ros/pst_calibration.h"
#include "hw/ros/shadow_pst_msg.h"

namespace t2m::hw {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kLoggedBadStates = 20;  // then only counted

double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The driver's newest joint state. The callback runs inside ros::spinOnce on
// the adapter's own thread (no lock); it never throws into roscpp.
class DriverListener {
 public:
  DriverListener(std::string topic, std::string prefix)
      : topic_(std::move(topic)), prefix_(std::move(prefix)) {}

  void OnJointState(const sensor_msgs::JointState::ConstPtr& m) noexcept {
    try {
      ++received_;
      ros_bridge::DriverJoints joints;
      std::string error;
      bool ok =
          ros_bridge::ReadDriverJoints(m->name, m->position, m->velocity,
                                       m->effort, prefix_, &joints, &error);
      for (int j = 0; ok && j < sim::kNumHandJoints; ++j)
        if (!std::isfinite(joints.position[j])) {
          ok = false;
          error =
              std::string("non-finite position of ") + sim::kHandJoints[j].name;
        }
      if (!ok) {
        if (bad_++ < kLoggedBadStates)
          spdlog::warn("ros-adapter: unusable {} message: {}", topic_, error);
        return;
      }
      latest_ = joints;
      last_ = Clock::now();
      stamp_ = m->header.stamp.toSec();
      has_state_ = true;
    } catch (...) {
      ++bad_;  // e.g. out of memory while logging: drop this message
    }
  }

  bool has_state() const { return has_state_; }
  const ros_bridge::DriverJoints& latest() const { return latest_; }
  double age() const { return SecondsSince(last_); }
  // s since the driver measured the state in use (its stamp; same clock on
  // one machine, NTP across two), or since it arrived when unstamped.
  double measured_age() const {
    return stamp_ > 0 ? ros::Time::now().toSec() - stamp_ : age();
  }
  int64_t received() const { return received_; }
  int64_t bad() const { return bad_; }

 private:
  std::string topic_, prefix_;
  ros_bridge::DriverJoints latest_;
  Clock::time_point last_;
  double stamp_ = 0;  // s, ROS time
  bool has_state_ = false;
  int64_t received_ = 0, bad_ = 0;
};

// The driver's newest PST pressures, calibrated; same threading as above.
class PstListener {
 public:
  PstListener(std::string topic, ros_bridge::PstCalibration calibration)
      : topic_(std::move(topic)), calibration_(calibration) {}

  void OnPst(const ros_bridge::ShadowPst::ConstPtr& m) noexcept {
    try {
      ++received_;
      std::array<double, sim::kNumFingers> pressure{};
      std::string error;
      if (!ros_bridge::CalibratePst(m->pressure, calibration_, &pressure,
                                    &error)) {
        if (bad_++ < kLoggedBadStates)
          spdlog::warn("ros-adapter: unusable {} message: {}", topic_, error);
        return;
      }
      latest_ = pressure;
      fresh_ = true;
    } catch (...) {
      ++bad_;
    }
  }

  // The newest reading once (false when nothing arrived since the last).
  bool Take(std::array<double, sim::kNumFingers>* pressure) {
    if (!fresh_) return false;
    *pressure = latest_;
    fresh_ = false;
    return true;
  }
  int64_t received() const { return received_; }
  int64_t bad() const { return bad_; }

 private:
  std::string topic_;
  ros_bridge::PstCalibration calibration_;
  std::array<double, sim::kNumFingers> latest_{};
  bool fresh_ = false;
  int64_t received_ = 0, bad_ = 0;
};

// The pressures as the bridge's TactileState: no taxel distances (the real
// hand has none; a pressure policy needs none).
void FillPressureState(const std::array<double, sim::kNumFingers>& pressure,
                       uint64_t seq, msg::TactileState* out) {
  out->header().stamp_ns(NowNs());
  out->header().seq(seq);
  out->fingers().resize(sim::kNumFingers);
  for (int f = 0; f < sim::kNumFingers; ++f) {
    msg::FingerTactile& ft = out->fingers()[f];
    ft.finger(sim::FingerCode(static_cast<sim::Finger>(f)));
    ft.distance().clear();
    ft.grasp_quality(0);
    ft.pressure(pressure[f]);
  }
}

// ros::init once per process; ros::shutdown unregisters the node from the
// master on every way out.
struct RosNode {
  // `master`: validated by ResolveMasterUri (roscpp aborts on a bad one).
  RosNode(const RosParams& p, const MasterAddress& master) {
    ros::M_string remappings;
    remappings["__master"] = master.uri;
    ros::init(remappings, p.node_name, ros::init_options::NoSigintHandler);
  }
  ~RosNode() { ros::shutdown(); }
  RosNode(const RosNode&) = delete;
  RosNode& operator=(const RosNode&) = delete;
};

void WaitFor(const std::function<bool()>& ready, double timeout,
             const std::atomic<bool>& stop, const std::string& what) {
  const auto begin = Clock::now();
  while (!ready()) {
    if (stop) throw std::runtime_error("ros-adapter: interrupted");
    if (SecondsSince(begin) > timeout)
      throw std::runtime_error("ros-adapter: " + what);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

std::string RosAdapterSummary::Describe() const {
  char text[640];
  std::snprintf(
      text, sizeof(text),
      "%s; driver states %lld (%lld unusable), trajectories sent "
      "%lld, driver silences %d, driver state age p50 %.1f ms p99 %.1f ms; "
      "pressure states forwarded %lld (%lld unusable); "
      "commands accepted %llu, rejected "
      "%llu, watchdog trips %llu; final mode %s",
      loop.Describe("ticks").c_str(), static_cast<long long>(driver_states),
      static_cast<long long>(bad_driver_states),
      static_cast<long long>(trajectories_sent), driver_silences,
      1e3 * driver_age_p50, 1e3 * driver_age_p99,
      static_cast<long long>(pressure_states),
      static_cast<long long>(bad_pressure_states),
      (unsigned long long)counters.accepted,
      (unsigned long long)counters.rejected(),
      (unsigned long long)counters.watchdog_trips, HandModeName(final_mode));
  return text;
}

RosAdapterSummary RunRosAdapter(const BridgeConfig& config,
                                const RosAdapterOptions& options,
                                const std::atomic<bool>& stop) {
  ValidateBridgeConfig(config);
  const RosParams& rp = config.ros;
  const MasterAddress master = ResolveMasterUri(rp.master_uri);
  char timeout[32];
  std::snprintf(timeout, sizeof(timeout), "%g s", options.driver_timeout);
  const std::string no_master =
      "no ROS master at " + master.uri + " within " + timeout +
      " (is roscore or the driver's launch running? set ros.master_uri or "
      "ROS_MASTER_URI)";
  // Our own XML-RPC call first, against the deadline: roscpp's connect
  // blocks for minutes on an unroutable host, and its call forever on a
  // listener that never answers.
  const std::string silent =
      "the ROS master at " + master.uri +
      " accepts connections but answers no XML-RPC call within " + timeout +
      " (is it a ROS master?)";
  const auto begin = Clock::now();
  for (MasterProbe probe = MasterProbe::kUnreachable;
       probe != MasterProbe::kAnswers;) {
    if (stop) throw std::runtime_error("ros-adapter: interrupted");
    const double left = options.driver_timeout - SecondsSince(begin);
    if (left <= 0)
      throw std::runtime_error("ros-adapter: " + (probe == MasterProbe::kSilent
                                                      ? silent
                                                      : no_master));
    probe = ProbeMaster(master, std::min(left, 1.0));
    if (probe != MasterProbe::kAnswers)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  RosNode node(rp, master);
  WaitFor([] { return ros::master::check(); }, options.driver_timeout, stop,
          no_master);

  ros::NodeHandle nh;
  DriverListener listener(rp.joint_states_topic, rp.joint_prefix);
  ros::Subscriber states =
      nh.subscribe(rp.joint_states_topic, 10, &DriverListener::OnJointState,
                   &listener, ros::TransportHints().tcpNoDelay());
  PstListener pst(rp.tactile_topic, {rp.pst_zero, rp.pst_full_scale});
  ros::Subscriber pst_subscriber;
  if (!rp.tactile_topic.empty())
    pst_subscriber = nh.subscribe(rp.tactile_topic, 10, &PstListener::OnPst,
                                  &pst, ros::TransportHints().tcpNoDelay());
  const std::string command_topic = "/" + rp.controller + "/command";
  ros::Publisher commands =
      nh.advertise<trajectory_msgs::JointTrajectory>(command_topic, 10);
  spdlog::info("ros-adapter: master {}, driver states on {}, commands on {}",
               ros::master::getURI(), rp.joint_states_topic, command_topic);
  WaitFor(
      [&] {
        ros::spinOnce();
        return listener.has_state();
      },
      options.driver_timeout, stop,
      "no usable " + rp.joint_states_topic + " from the driver within " +
          timeout + " (is Shadow's driver running? joint prefix '" +
          rp.joint_prefix + "', see ros.joint_states_topic)");

  DdsParticipant participant(config.dds, "t2m_ros_adapter");
  HandEndpoint hand(participant, config, "ros-adapter");
  // Shadow's hand: J0 tendons couple J1 and J2 of the four fingers.
  hand.SetIdentity({"coupled", config.hand.rate, "real"});
  hand.Reset(listener.latest().position);
  Writer<msg::TactileState, msg::TactileStatePubSubType> tactile_writer(
      participant, kTactileTopic, TopicKind::kStream, config.hand.rate);
  msg::TactileState tactile_msg;
  std::array<double, sim::kNumFingers> pressure{};
  if (!rp.tactile_topic.empty())
    spdlog::info("ros-adapter: PST pressures on {} (zero {}, full scale {})",
                 rp.tactile_topic, rp.pst_zero, rp.pst_full_scale);

  // The real hand's command naming: 14 joints and the coupled J0 targets.
  trajectory_msgs::JointTrajectory trajectory;
  for (const std::string& n : CommandJointNames(HandKind::kReal))
    trajectory.joint_names.push_back(
        ros_bridge::ToDriverName(n, rp.joint_prefix));
  trajectory.points.resize(1);
  trajectory.points[0].time_from_start = ros::Duration(rp.time_from_start);

  RosAdapterSummary summary;
  HandReading reading;
  std::vector<double> driver_ages;
  LoopTimer timer(config.hand.rate);
  const double rate = config.hand.rate;
  const int64_t max_ticks =
      options.duration > 0 ? static_cast<int64_t>(options.duration * rate) : -1;
  while (!stop && (max_ticks < 0 || timer.ticks() < max_ticks)) {
    timer.Wait();
    ros::spinOnce();
    if (!ros::ok())
      throw std::runtime_error(
          "ros-adapter: ROS shut the node down (another "
          "node named " +
          rp.node_name + "?)");
    const ros_bridge::DriverJoints& driver = listener.latest();
    driver_ages.push_back(listener.measured_age());
    if (listener.age() > rp.state_timeout &&
        hand.safety().mode() != HandMode::kEStopped) {
      ++summary.driver_silences;
      spdlog::error(
          "ros-adapter: no {} for {:.2f} s: e-stopped, holding the last "
          "measured position (reset with `tac2motion estop --reset`)",
          rp.joint_states_topic, listener.age());
      hand.safety().Fault(driver.position);
    }
    const sim::JointValues& applied = hand.Update(driver.position);
    // Every tick, also when holding: the driver's controller then keeps the
    // held target instead of finishing the last running one.
    trajectory.header.stamp = ros::Time(0);  // start now
    trajectory.points[0].positions = TargetsToCommand(HandKind::kReal, applied);
    commands.publish(trajectory);
    ++summary.trajectories_sent;

    reading.position = driver.position;
    reading.velocity = driver.velocity;
    reading.effort = driver.effort;
    reading.target = applied;
    reading.wrist_position = driver.wrist_position;
    hand.Publish(reading);
    if (pst.Take(&pressure)) {
      FillPressureState(pressure, hand.state_seq(), &tactile_msg);
      tactile_writer.Write(tactile_msg);
      ++summary.pressure_states;
    }
    timer.EndCycle();
  }
  summary.loop = timer.Stats();
  summary.counters = hand.safety().counters();
  summary.final_mode = hand.safety().mode();
  summary.driver_age_p50 = Percentile(driver_ages, 50);
  summary.driver_age_p99 = Percentile(driver_ages, 99);
  summary.driver_states = listener.received();
  summary.bad_driver_states = listener.bad();
  summary.bad_pressure_states = pst.bad();
  return summary;
}

}  // namespace t2m::hw
