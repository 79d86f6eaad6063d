// What the bridge's process tests share: the command lines of `hwsim` and
// `deploy`, a domain and a folder per test process (tests run in parallel),
// and the joint messages they read and write.
#ifndef T2M_TESTS_HW_BRIDGE_LAUNCH_H_
#define T2M_TESTS_HW_BRIDGE_LAUNCH_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "hw/dds_participant.h"
#include "hw/joint_map.h"
#include "hw/messages.h"

namespace t2m::hw {

// s: a freshly started hwsim (scene, grasp IK, discovery) on a busy machine.
constexpr double kStartup = 30;

// Each test its own domain, so that tests may run in parallel.
inline int Domain(int offset) { return 150 + 10 * (getpid() % 8) + offset; }

inline std::string Dir() {
  std::string dir =
      ::testing::TempDir() + "/t2m_bridge_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::vector<std::string> Hwsim(int domain, double duration) {
  return {T2M_BINARY,   "hwsim",
          "--domain",   std::to_string(domain),
          "--duration", std::to_string(duration)};
}

inline std::vector<std::string> Deploy(
    int domain, const std::vector<std::string>& controller, double duration) {
  std::vector<std::string> args = {T2M_BINARY,        "deploy",
                                   "--domain",        std::to_string(domain),
                                   "--duration",      std::to_string(duration),
                                   "--state-timeout", std::to_string(kStartup)};
  args.insert(args.end(), controller.begin(), controller.end());
  return args;
}

// The set points the hand's joint controllers track.
inline sim::JointValues SetPoints(const msg::JointState& s) {
  sim::JointValues q{};
  std::string error;
  EXPECT_TRUE(NamedToPolicyOrder(Names(s.name()), s.target(), true, &q, &error))
      << error;
  return q;
}

inline msg::JointCommand MakeCommand(uint64_t seq, const sim::JointValues& q) {
  msg::JointCommand c;
  c.header().stamp_ns(NowNs());
  c.header().seq(seq);
  c.mode(msg::COMMAND_POSITION);
  for (const auto& joint : sim::kHandJoints) c.name().emplace_back(joint.name);
  c.position().assign(q.begin(), q.end());
  return c;
}

inline void Sleep(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

}  // namespace t2m::hw

#endif  // T2M_TESTS_HW_BRIDGE_LAUNCH_H_
