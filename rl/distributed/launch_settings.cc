#include "rl/distributed/launch_settings.h"

#include <net/if.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace t2m::rl::distributed {
namespace {

// The first of `names` that is set, or nullptr; `used` gets its name.
const char* First(const std::function<const char*(const char*)>& get,
                  std::initializer_list<const char*> names, std::string& used) {
  for (const char* name : names)
    if (const char* value = get(name); value != nullptr && *value != '\0') {
      used = name;
      return value;
    }
  return nullptr;
}

long ParseInteger(const std::string& name, const char* text) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0')
    throw std::invalid_argument(name + "='" + text + "' is not an integer");
  return value;
}

}  // namespace

std::string LaunchSettings::Describe() const {
  return "rank " + std::to_string(rank) + "/" + std::to_string(world_size);
}

LaunchSettings ReadLaunchSettings(
    const std::function<const char*(const char*)>& get_or_null) {
  const std::function<const char*(const char*)> get =
      get_or_null ? get_or_null
                  : [](const char* name) { return std::getenv(name); };
  LaunchSettings s;
  std::string name;
  if (const char* v = First(get, {"WORLD_SIZE", "SLURM_NTASKS"}, name)) {
    const long world = ParseInteger(name, v);
    if (world < 1 || world > 65536)
      throw std::invalid_argument(name + "=" + v +
                                  " is out of range: expected 1-65536 ranks");
    s.world_size = static_cast<int>(world);
  }
  const std::string world_name = name.empty() ? "WORLD_SIZE" : name;
  if (const char* v = First(get, {"RANK", "SLURM_PROCID"}, name)) {
    const long rank = ParseInteger(name, v);
    if (rank < 0 || rank >= s.world_size)
      throw std::invalid_argument(
          name + "=" + v + " is out of range for " + world_name + "=" +
          std::to_string(s.world_size) + ": expected 0-" +
          std::to_string(s.world_size - 1));
    s.rank = static_cast<int>(rank);
  } else if (s.world_size > 1) {
    throw std::invalid_argument(world_name + "=" +
                                std::to_string(s.world_size) +
                                " but RANK is not set");
  }
  if (const char* v = First(get, {"LOCAL_RANK", "SLURM_LOCALID"}, name)) {
    const long local = ParseInteger(name, v);
    if (local < 0 || local >= s.world_size)
      throw std::invalid_argument(name + "=" + v +
                                  " is out of range: expected 0-" +
                                  std::to_string(s.world_size - 1));
    s.local_rank = static_cast<int>(local);
  } else {
    s.local_rank = s.rank;
  }
  if (const char* v = First(get, {"MASTER_ADDR"}, name)) {
    s.master_addr = v;
  } else if (s.world_size > 1) {
    throw std::invalid_argument(
        "MASTER_ADDR is not set: every rank needs the address of rank 0 "
        "(e.g. MASTER_ADDR=127.0.0.1 on one machine)");
  }
  if (const char* v = First(get, {"MASTER_PORT"}, name)) {
    const long port = ParseInteger(name, v);
    if (port < 1 || port > 65535)
      throw std::invalid_argument(std::string("MASTER_PORT=") + v +
                                  " is out of range: expected 1-65535");
    s.master_port = static_cast<int>(port);
  }
  if (const char* v = First(get, {"GLOO_SOCKET_IFNAME"}, name)) {
    // Checked here, on every rank: Gloo's own failure reaches the other
    // ranks only as a "Broken pipe".
    if (if_nametoindex(v) == 0) {
      std::string have;
      if (struct if_nameindex* list = if_nameindex()) {
        for (auto* i = list; i->if_index != 0; ++i)
          have += (have.empty() ? "" : ", ") + std::string(i->if_name);
        if_freenameindex(list);
      }
      throw std::invalid_argument(std::string("GLOO_SOCKET_IFNAME=") + v +
                                  ": no such network interface here (this "
                                  "machine has: " +
                                  have + ")");
    }
    s.socket_interface = v;
  }
  if (const char* v = First(get, {"T2M_DIST_TIMEOUT"}, name)) {
    char* end = nullptr;
    const double t = std::strtod(v, &end);
    if (end == v || *end != '\0' || !std::isfinite(t) || t <= 0)
      throw std::invalid_argument(std::string("T2M_DIST_TIMEOUT=") + v +
                                  " is not a positive number of seconds");
    s.timeout_s = t;
  }
  return s;
}

int FreeLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("cannot open a socket");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  const bool ok =
      bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  close(fd);
  if (!ok) throw std::runtime_error("cannot find a free port on 127.0.0.1");
  return ntohs(address.sin_port);
}

}  // namespace t2m::rl::distributed
