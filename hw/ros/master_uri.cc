#include "hw/ros/master_uri.h"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace t2m::hw {

MasterAddress ResolveMasterUri(const std::string& configured) {
  MasterAddress m;
  m.uri = configured;
  std::string source = "ros.master_uri";
  if (m.uri.empty()) {
    const char* env = std::getenv("ROS_MASTER_URI");
    if (env == nullptr || *env == '\0')
      throw std::invalid_argument(
          "ros-adapter: no ROS master: set ros.master_uri, --master or "
          "ROS_MASTER_URI (e.g. http://localhost:11311)");
    m.uri = env;
    source = "ROS_MASTER_URI";
  }
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("ros-adapter: " + source + " '" + m.uri +
                                 "' " + why +
                                 " (expected http://host:port, e.g. "
                                 "http://localhost:11311)");
  };
  const std::string scheme = "http://";
  if (m.uri.rfind(scheme, 0) != 0) throw bad("does not start with http://");
  std::string rest = m.uri.substr(scheme.size());
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  if (rest.find('/') != std::string::npos) throw bad("has a path");
  std::string port_text;
  if (!rest.empty() && rest.front() == '[') {  // [IPv6]:port
    const auto close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() ||
        rest[close + 1] != ':')
      throw bad("has no port");
    m.host = rest.substr(1, close - 1);
    port_text = rest.substr(close + 2);
  } else {
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos) throw bad("has no port");
    m.host = rest.substr(0, colon);
    port_text = rest.substr(colon + 1);
  }
  if (m.host.empty() || m.host.find_first_of(" \t@?#") != std::string::npos)
    throw bad("has no valid host");
  if (port_text.empty() || port_text.size() > 5 ||
      port_text.find_first_not_of("0123456789") != std::string::npos)
    throw bad("has no valid port");
  m.port = std::atoi(port_text.c_str());
  if (m.port < 1 || m.port > 65535) throw bad("has a port outside 1-65535");
  return m;
}

namespace {

using ProbeClock = std::chrono::steady_clock;

int MillisecondsLeft(ProbeClock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - ProbeClock::now());
  return std::max<int>(0, static_cast<int>(left.count()));
}

// A connected non-blocking socket (closed by the caller), or -1.
int ConnectBefore(const MasterAddress& master,
                  ProbeClock::time_point deadline) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(master.host.c_str(), std::to_string(master.port).c_str(),
                    &hints, &found) != 0)
    return -1;
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> list(found,
                                                            &::freeaddrinfo);
  for (const addrinfo* a = list.get(); a != nullptr; a = a->ai_next) {
    const int fd =
        ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                 a->ai_protocol);
    if (fd < 0) continue;
    bool open = ::connect(fd, a->ai_addr, a->ai_addrlen) == 0;
    if (!open && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      int error = 0;
      socklen_t size = sizeof(error);
      open = ::poll(&p, 1, MillisecondsLeft(deadline)) == 1 &&
             ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size) == 0 &&
             error == 0;
    }
    if (open) return fd;
    ::close(fd);
  }
  return -1;
}

}  // namespace

bool MasterReachable(const MasterAddress& master, double timeout_s) {
  const auto deadline =
      ProbeClock::now() +
      std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000));
  const int fd = ConnectBefore(master, deadline);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

MasterProbe ProbeMaster(const MasterAddress& master, double timeout_s) {
  const auto deadline =
      ProbeClock::now() +
      std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000));
  const int fd = ConnectBefore(master, deadline);
  if (fd < 0) return MasterProbe::kUnreachable;
  // The master API's cheapest call (ROS wiki: Master API, getPid).
  const std::string body =
      "<?xml version=\"1.0\"?><methodCall><methodName>getPid</methodName>"
      "<params><param><value><string>/t2m_probe</string></value></param>"
      "</params></methodCall>";
  const std::string request = "POST / HTTP/1.1\r\nHost: " + master.host +
                              "\r\nContent-Type: text/xml\r\nContent-Length: " +
                              std::to_string(body.size()) + "\r\n\r\n" + body;
  size_t sent = 0;
  std::string reply;
  while (MillisecondsLeft(deadline) > 0 && reply.size() < 5) {
    pollfd p{fd, static_cast<short>(sent < request.size() ? POLLOUT : POLLIN),
             0};
    if (::poll(&p, 1, MillisecondsLeft(deadline)) != 1) break;
    if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) {
      if (!(p.revents & POLLIN)) break;
    }
    if (sent < request.size()) {
      const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent,
                               MSG_NOSIGNAL);
      if (n <= 0) break;
      sent += static_cast<size_t>(n);
    } else {
      char buffer[256];
      const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
      if (n <= 0) break;  // closed without a reply
      reply.append(buffer, static_cast<size_t>(n));
    }
  }
  ::close(fd);
  return reply.rfind("HTTP/", 0) == 0 ? MasterProbe::kAnswers
                                      : MasterProbe::kSilent;
}

}  // namespace t2m::hw
