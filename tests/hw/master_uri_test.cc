// The ROS master URI is checked before roscpp sees it (roscpp aborts on a
// bad one) and probed with a deadline (roscpp blocks for minutes on an
// unroutable host).
#include "hw/ros/master_uri.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace t2m::hw {
namespace {

// A loopback port nobody listens on (bound, then closed).
int ClosedPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof(a);
  const bool bound =
      ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size) == 0;
  ::close(fd);
  return bound ? ntohs(a.sin_port) : 1;  // port 1: nothing listens there
}

std::string ErrorOf(const std::string& uri) {
  try {
    ResolveMasterUri(uri);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MasterUri, ParsesHostAndPort) {
  MasterAddress m = ResolveMasterUri("http://localhost:11311/");
  EXPECT_EQ(m.host, "localhost");
  EXPECT_EQ(m.port, 11311);
  m = ResolveMasterUri("http://[::1]:11311");
  EXPECT_EQ(m.host, "::1");
  EXPECT_EQ(m.port, 11311);
}

TEST(MasterUri, RefusesWhatRoscppWouldAbortOn) {
  EXPECT_NE(ErrorOf("localhost:11311").find("does not start with http://"),
            std::string::npos);
  EXPECT_NE(ErrorOf("http://localhost").find("has no port"), std::string::npos);
  EXPECT_NE(ErrorOf("http://localhost:99999").find("outside 1-65535"),
            std::string::npos);
  EXPECT_NE(ErrorOf("http://localhost:11311/x").find("has a path"),
            std::string::npos);
  EXPECT_NE(ErrorOf("http://:11311").find("has no valid host"),
            std::string::npos);
  EXPECT_NE(ErrorOf("http://h:1x").find("has no valid port"),
            std::string::npos);
  ::unsetenv("ROS_MASTER_URI");
  EXPECT_NE(ErrorOf("").find("no ROS master: set ros.master_uri"),
            std::string::npos);
  ::setenv("ROS_MASTER_URI", "http//oops", 1);
  EXPECT_NE(ErrorOf("").find("ROS_MASTER_URI 'http//oops'"), std::string::npos);
  ::unsetenv("ROS_MASTER_URI");
}

// A loopback listener: accepts (the kernel's backlog does it) and, when
// `reply` is not empty, answers every connection with it.
class Listener {
 public:
  explicit Listener(std::string reply) : reply_(std::move(reply)) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof(a);
    const bool ok =
        ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0 &&
        ::listen(fd_, 4) == 0 &&
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &size) == 0;
    EXPECT_TRUE(ok) << "no loopback listener";
    port_ = ntohs(a.sin_port);
    if (!reply_.empty())
      thread_ = std::thread([this] {
        const int c = ::accept(fd_, nullptr, nullptr);
        if (c < 0) return;
        char buffer[512];
        (void)::recv(c, buffer, sizeof buffer, 0);
        (void)::send(c, reply_.data(), reply_.size(), MSG_NOSIGNAL);
        ::close(c);
      });
  }
  ~Listener() {
    ::shutdown(fd_, SHUT_RDWR);
    ::close(fd_);
    if (thread_.joinable()) thread_.join();
  }
  std::string uri() const {
    return "http://127.0.0.1:" + std::to_string(port_);
  }

 private:
  std::string reply_;
  int fd_ = -1, port_ = 0;
  std::thread thread_;
};

// Was (issue 60): a host that accepts and never answers hung roscpp's
// master call; the probe now makes the call itself, against the deadline.
TEST(MasterUri, TheXmlRpcProbeTellsASilentListenerFromAMaster) {
  const MasterAddress closed =
      ResolveMasterUri("http://127.0.0.1:" + std::to_string(ClosedPort()));
  EXPECT_EQ(ProbeMaster(closed, 0.5), MasterProbe::kUnreachable);
  const Listener silent("");
  const auto begin = std::chrono::steady_clock::now();
  EXPECT_EQ(ProbeMaster(ResolveMasterUri(silent.uri()), 0.3),
            MasterProbe::kSilent);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
          .count();
  EXPECT_GE(seconds, 0.25);
  EXPECT_LT(seconds, 1.0);
  const Listener master(
      "HTTP/1.1 200 OK\r\nContent-Type: text/xml\r\n\r\n<methodResponse/>");
  EXPECT_EQ(ProbeMaster(ResolveMasterUri(master.uri()), 2.0),
            MasterProbe::kAnswers);
}

TEST(MasterUri, TheProbeKeepsItsDeadline) {
  const int port = ClosedPort();
  const MasterAddress closed =
      ResolveMasterUri("http://127.0.0.1:" + std::to_string(port));
  EXPECT_FALSE(MasterReachable(closed, 1.0));
  // TEST-NET-1 (RFC 5737) is never routed: the connect would hang.
  const MasterAddress unroutable = ResolveMasterUri("http://192.0.2.1:11311");
  const auto begin = std::chrono::steady_clock::now();
  EXPECT_FALSE(MasterReachable(unroutable, 0.3));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
          .count();
  EXPECT_LT(seconds, 1.5);
}

}  // namespace
}  // namespace t2m::hw
