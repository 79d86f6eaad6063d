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
