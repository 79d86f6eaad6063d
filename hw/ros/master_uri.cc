#include "hw/ros/master_uri.h"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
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

bool MasterReachable(const MasterAddress& master, double timeout_s) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(master.host.c_str(), std::to_string(master.port).c_str(),
                    &hints, &found) != 0)
    return false;
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> list(found,
                                                            &::freeaddrinfo);
  const int timeout_ms = static_cast<int>(timeout_s * 1000);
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
      open = ::poll(&p, 1, timeout_ms) == 1 &&
             ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size) == 0 &&
             error == 0;
    }
    ::close(fd);
    if (open) return true;
  }
  return false;
}

}  // namespace t2m::hw
