// The ROS 1 adapter for real: roscore (Debian's ros-core), a roscpp fake of
// Shadow's driver, `tac2motion ros-adapter` and `tac2motion deploy` as
// processes; this test is a DDS participant and `rostopic echo` a ROS one.
// Skipped, with the reason, when the build or the machine has no ROS 1.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tests/hw/dds_client.h"
#include "tests/hw/process.h"

namespace t2m::hw {
namespace {

using t2m::testing::Process;

#ifndef T2M_HAVE_ROS
TEST(RosAdapter, NeedsRos1) {
  GTEST_SKIP() << "built without ROS 1: scripts/install-deps.sh installs "
                  "libroscpp-dev, libsensor-msgs-dev, libtrajectory-msgs-dev "
                  "and ros-core; then rebuild";
}
#else

constexpr double kStartup = 60;  // s: roscore, discovery, a busy machine

// The program's path on $PATH, or "".
std::string Which(const std::string& program) {
  std::stringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
  for (std::string dir; std::getline(path, dir, ':');) {
    std::string candidate = dir;
    candidate += '/';
    candidate += program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// A TCP port nobody listens on now (the kernel's pick).
int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)),
            0);
  socklen_t size = sizeof(address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  close(fd);
  return ntohs(address.sin_port);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Sleep(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// roscore on its own port, the fake driver and the adapter on their own DDS
// domain: tests may run beside the bridge tests.
class RosAdapterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    roscore_ = Which("roscore");
    rostopic_ = Which("rostopic");
    if (roscore_.empty() || rostopic_.empty())
      GTEST_SKIP() << "roscore or rostopic not found (Debian's ros-core; "
                      "scripts/install-deps.sh installs it)";
    const std::string port = std::to_string(FreePort());
    dir_ = ::testing::TempDir() + "/t2m_ros_" + std::to_string(getpid()) + "_" +
           port;
    std::filesystem::create_directories(dir_);
    env_ = {"ROS_MASTER_URI=http://127.0.0.1:" + port, "ROS_IP=127.0.0.1",
            "ROS_HOME=" + dir_, "ROS_LOG_DIR=" + dir_};
    master_ = std::make_unique<Process>(
        std::vector<std::string>{roscore_, "-p", port}, dir_ + "/roscore.log",
        env_);
  }

  // roscore starts rosmaster and rosout as its children: a SIGINT makes it
  // stop them (a SIGKILL would leave them running).
  void TearDown() override {
    adapter_.reset();
    driver_.reset();
    if (master_) {
      master_->Kill(SIGINT);
      master_->Wait(15);
    }
  }

  void StartDriver(const std::vector<std::string>& params = {}) {
    std::vector<std::string> args = {T2M_FAKE_DRIVER};
    args.insert(args.end(), params.begin(), params.end());
    driver_ = std::make_unique<Process>(args, dir_ + "/driver.log", env_);
  }
  // `test` (0, 1, ...) keeps tests that run at once on their own domains.
  // `bridge`: the text of a bridge config for the adapter ("" = defaults).
  void StartAdapter(int test, const std::string& bridge = "") {
    domain_ = 100 + 3 * (getpid() % 20) + test;
    std::vector<std::string> args = {
        T2M_BINARY,         "ros-adapter",
        "--domain",         std::to_string(domain_),
        "--driver-timeout", std::to_string(kStartup)};
    if (!bridge.empty()) {
      const std::string path = dir_ + "/bridge.yaml";
      std::ofstream(path) << bridge;
      args.insert(args.end(), {"--bridge", path});
    }
    adapter_ = std::make_unique<Process>(args, dir_ + "/adapter.log", env_);
  }
  std::unique_ptr<Process> StartDeploy(const std::string& log) {
    return std::make_unique<Process>(
        std::vector<std::string>{
            T2M_BINARY, "deploy", "--domain", std::to_string(domain_),
            "--controller", "scripted", "--hand", "real", "--tactile",
            "kinematic", "--rate", "30", "--duration", "60", "--state-timeout",
            std::to_string(kStartup)},
        dir_ + "/" + log, env_);
  }
  // One message of `topic` as `rostopic echo -n 1` prints it ("" if none).
  std::string EchoOnce(const std::string& topic) {
    const std::string log = dir_ + "/echo" + std::to_string(++echoes_) + ".log";
    Process echo({rostopic_, "echo", "-n", "1", topic}, log, env_);
    return echo.Wait(30) == 0 ? ReadFile(log) : "";
  }

  std::string roscore_, rostopic_, dir_;
  std::vector<std::string> env_;
  int domain_ = 0, echoes_ = 0;
  std::unique_ptr<Process> master_, driver_, adapter_;
};

TEST_F(RosAdapterTest, DeployDrivesTheFakeDriverAndTheSafetyHoldsIt) {
  StartDriver();
  StartAdapter(0);
  Client client(domain_);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup))
      << "no joint state over DDS, see " << dir_ << "/adapter.log";
  // The driver's state, by name: every finger joint where the driver is.
  ASSERT_EQ(state.name().size(), 24u);
  const sim::JointValues start = Positions(state);
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    EXPECT_NEAR(start[j], 0.2, 1e-9) << sim::kHandJoints[j].name;
  EXPECT_GE(client.WaitForMode(msg::HAND_IDLE, 5), 0);
  EXPECT_NE(EchoOnce("/joint_states").find("rh_FFJ1"), std::string::npos);

  {  // Deploy moves the fake hand through the adapter.
    auto deploy = StartDeploy("deploy1.log");
    ASSERT_GE(client.WaitForMode(msg::HAND_RUNNING, kStartup), 0)
        << "deploy never ran, see " << dir_ << "/deploy1.log";
    EXPECT_GT(PeakSpeed(client, 2), 0.1) << "the fake hand does not move";
    const std::string command = EchoOnce("/rh_trajectory_controller/command");
    EXPECT_NE(command.find("rh_FFJ0"), std::string::npos) << command;
    EXPECT_NE(command.find("time_from_start"), std::string::npos);
    ASSERT_TRUE(client.State(&state));
    EXPECT_GT(MaxDifference(Positions(state), start), 0.05);

    // Watchdog: a killed deploy leaves the hand holding, still.
    deploy->Kill(SIGKILL);
    const double hold = client.WaitForMode(msg::HAND_HOLDING, 3);
    EXPECT_GE(hold, 0);
    EXPECT_LT(hold, 1.0);
    Sleep(0.3);
    EXPECT_LT(PeakSpeed(client, 1), 0.02) << "the held hand still moves";
  }
  {  // E-stop: the hand freezes and refuses the running deploy.
    auto deploy = StartDeploy("deploy2.log");
    ASSERT_GE(client.WaitForMode(msg::HAND_RUNNING, kStartup), 0);
    Sleep(0.5);
    client.EStop(true);
    EXPECT_GE(client.WaitForMode(msg::HAND_ESTOPPED, 3), 0);
    Sleep(0.3);
    EXPECT_LT(PeakSpeed(client, 1), 0.02) << "the e-stopped hand moves";
    msg::HandStatus status;
    ASSERT_TRUE(client.Status(&status));
    EXPECT_GT(status.rejected_estopped(), 0u);
    client.EStop(false);
  }

  adapter_->Kill(SIGINT);
  EXPECT_EQ(adapter_->Wait(15), 0) << "see " << dir_ << "/adapter.log";
  EXPECT_NE(ReadFile(dir_ + "/adapter.log").find("trajectories sent"),
            std::string::npos);
  driver_->Kill(SIGINT);
  EXPECT_EQ(driver_->Wait(15), 0);
  const std::string report = ReadFile(dir_ + "/driver.log");
  long long received = 0, coupled = 0, malformed = -1, unknown = -1;
  const size_t at = report.find("fake driver:");
  ASSERT_NE(at, std::string::npos) << report;
  ASSERT_EQ(std::sscanf(report.c_str() + at,
                        "fake driver: %lld trajectories received (%lld with "
                        "coupled J0, %lld malformed, %lld unknown joints)",
                        &received, &coupled, &malformed, &unknown),
            4)
      << report;
  EXPECT_GT(received, 100);  // 60 Hz for seconds
  EXPECT_EQ(coupled, received);
  EXPECT_EQ(malformed, 0);
  EXPECT_EQ(unknown, 0);
}

TEST_F(RosAdapterTest, ASilentDriverEStopsTheHand) {
  StartDriver({"_silence_after:=3"});
  StartAdapter(1);
  Client client(domain_);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup))
      << "no joint state over DDS, see " << dir_ << "/adapter.log";
  EXPECT_GE(client.WaitForMode(msg::HAND_ESTOPPED, 15), 0)
      << "see " << dir_ << "/adapter.log";
  adapter_->Kill(SIGINT);
  EXPECT_EQ(adapter_->Wait(15), 0);
  const std::string log = ReadFile(dir_ + "/adapter.log");
  EXPECT_NE(log.find("no /joint_states for"), std::string::npos) << log;
  EXPECT_NE(log.find("driver silences 1"), std::string::npos) << log;
}

// The PST sensors' raw readings reach the bridge calibrated, per finger by
// name, as `tactile.observation: pressure` reads them (and no taxels).
TEST_F(RosAdapterTest, PstPressuresArriveCalibratedOverDds) {
  StartDriver({"_pst:=true"});
  StartAdapter(2,
               "ros:\n  tactile_topic: /rh/tactile\n  pst_zero: 100\n"
               "  pst_full_scale: 600\n");
  Client client(domain_);
  msg::TactileState tactile;
  ASSERT_TRUE(client.Tactile(&tactile, kStartup))
      << "no tactile over DDS, see " << dir_ << "/adapter.log";
  ASSERT_EQ(tactile.fingers().size(), 5u);
  const double expected[] = {0.0, 0.2, 0.4, 0.6, 0.8};  // (raw-100)/500
  const char* names[] = {"FF", "MF", "RF", "LF", "TH"};
  for (int f = 0; f < 5; ++f) {
    EXPECT_EQ(tactile.fingers()[f].finger().to_string(), names[f]);
    EXPECT_NEAR(tactile.fingers()[f].pressure(), expected[f], 1e-12);
    EXPECT_TRUE(tactile.fingers()[f].distance().empty());
  }
  adapter_->Kill(SIGINT);
  EXPECT_EQ(adapter_->Wait(15), 0);
  const std::string log = ReadFile(dir_ + "/adapter.log");
  EXPECT_NE(log.find("PST pressures on /rh/tactile"), std::string::npos) << log;
  EXPECT_NE(log.find("pressure states forwarded"), std::string::npos) << log;
  EXPECT_EQ(log.find("unusable /rh/tactile"), std::string::npos) << log;
}

TEST(RosAdapter, NoMasterIsOneLine) {
  const std::string log =
      ::testing::TempDir() + "/t2m_ros_nomaster_" + std::to_string(getpid());
  Process adapter({T2M_BINARY, "ros-adapter", "--master", "http://127.0.0.1:1",
                   "--driver-timeout", "1"},
                  log, {"ROS_HOME=" + ::testing::TempDir()});
  EXPECT_EQ(adapter.Wait(30), 1);
  const std::string text = ReadFile(log);
  EXPECT_NE(text.find("no ROS master at http://127.0.0.1:1"), std::string::npos)
      << text;
}

// Was: roscpp's FATAL and SIGTRAP for a URI it cannot parse, and minutes
// of blocking past --driver-timeout for an unroutable master.
TEST(RosAdapter, ABadOrUnroutableMasterIsOneLineWithinTheTimeout) {
  const std::string log =
      ::testing::TempDir() + "/t2m_ros_baduri_" + std::to_string(getpid());
  for (const std::vector<std::string>& how :
       {std::vector<std::string>{"--master", "localhost:11311"},
        std::vector<std::string>{}}) {
    std::vector<std::string> args = {T2M_BINARY, "ros-adapter"};
    args.insert(args.end(), how.begin(), how.end());
    Process adapter(
        args, log,
        {"ROS_HOME=" + ::testing::TempDir(), "ROS_MASTER_URI=http//no-colon"});
    EXPECT_EQ(adapter.Wait(30), 1);
    const std::string text = ReadFile(log);
    EXPECT_NE(text.find("expected http://host:port"), std::string::npos)
        << text;
    EXPECT_EQ(text.find("FATAL"), std::string::npos) << text;
  }
  const auto begin = std::chrono::steady_clock::now();
  Process adapter({T2M_BINARY, "ros-adapter", "--master",
                   "http://192.0.2.1:11311", "--driver-timeout", "1"},
                  log, {"ROS_HOME=" + ::testing::TempDir()});
  EXPECT_EQ(adapter.Wait(30), 1);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
          .count();
  EXPECT_LT(seconds, 5.0);
  EXPECT_NE(ReadFile(log).find("no ROS master at http://192.0.2.1:11311 "
                               "within 1 s"),
            std::string::npos)
      << ReadFile(log);
}

// Was (issue 60): a host that accepts and never answers hung roscpp's
// master call with no deadline.
TEST(RosAdapter, AListenerThatNeverAnswersIsOneLineWithinTheTimeout) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof(a);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  ASSERT_EQ(::listen(fd, 8), 0);  // the backlog accepts; nobody answers
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size);
  const std::string uri =
      "http://127.0.0.1:" + std::to_string(ntohs(a.sin_port));
  const std::string log =
      ::testing::TempDir() + "/t2m_ros_silent_" + std::to_string(getpid());
  const auto begin = std::chrono::steady_clock::now();
  Process adapter(
      {T2M_BINARY, "ros-adapter", "--master", uri, "--driver-timeout", "1"},
      log, {"ROS_HOME=" + ::testing::TempDir()});
  EXPECT_EQ(adapter.Wait(30), 1);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
          .count();
  ::close(fd);
  EXPECT_LT(seconds, 5.0);
  EXPECT_NE(ReadFile(log).find("the ROS master at " + uri +
                               " accepts connections but answers no XML-RPC "
                               "call within 1 s"),
            std::string::npos)
      << ReadFile(log);
}

#endif  // T2M_HAVE_ROS

}  // namespace
}  // namespace t2m::hw
