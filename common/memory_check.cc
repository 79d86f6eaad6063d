#include "common/memory_check.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace t2m::common {

double AvailableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("MemAvailable:", 0) == 0)
      return std::stod(line.substr(13)) * 1024;  // "MemAvailable:  N kB"
  return 0;
}

void RequireMemory(double bytes, const std::string& what) {
  const double free = AvailableMemoryBytes();
  if (free <= 0 || bytes <= 0.8 * free) return;
  char text[160];
  std::snprintf(text, sizeof(text),
                " needs about %.1f GB, more than this machine has free "
                "(%.1f GB)",
                bytes / 1e9, free / 1e9);
  throw std::invalid_argument(what + text);
}

}  // namespace t2m::common
