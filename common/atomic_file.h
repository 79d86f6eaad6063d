// Atomic file output: write to "<path>.tmp.<pid>", then rename over <path>,
// so a crash never leaves a half-written file where a good one was.
#ifndef T2M_COMMON_ATOMIC_FILE_H_
#define T2M_COMMON_ATOMIC_FILE_H_

#include <string>

namespace t2m::common {

// Throws std::runtime_error naming the path if writing or renaming fails,
// or if `path` exists and is not a regular file (a device, FIFO, folder).
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace t2m::common

#endif  // T2M_COMMON_ATOMIC_FILE_H_
