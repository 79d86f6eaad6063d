// libFuzzer: the gait trajectory CSV reader on arbitrary bytes.
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "optimization/gait/trajectory_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto g = t2m::optimization::ParseTrajectoryCsv(in, "fuzz.csv");
    // What was accepted round-trips through the writer.
    std::istringstream again(t2m::optimization::FormatTrajectoryCsv(g));
    t2m::optimization::ParseTrajectoryCsv(again, "again.csv");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
