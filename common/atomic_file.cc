#include "common/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace t2m::common {
namespace {

// The reason of the last failed call, in words ("No space left on device",
// "File too large" under a file-size limit).
std::string Reason() { return errno != 0 ? std::strerror(errno) : "I/O error"; }

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  // stdio rather than a stream: each failure keeps its errno. The
  // temporary is removed on every error path; `path` is untouched.
  auto fail = [&](FILE* f) {
    const std::string reason = Reason();
    if (f != nullptr) std::fclose(f);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + reason +
                             " (nothing replaced)");
  };
  // The rename would replace a device node, FIFO or socket with a file:
  // only a regular file or a new name is an output (apps/output_paths.h).
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw std::runtime_error("cannot write '" + path +
                             "': not a regular file (nothing replaced)");
  errno = 0;
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) fail(nullptr);
  if (!contents.empty() &&
      std::fwrite(contents.data(), 1, contents.size(), f) != contents.size())
    fail(f);
  if (std::fflush(f) != 0 || ::fsync(::fileno(f)) != 0) fail(f);
  if (std::fclose(f) != 0) fail(nullptr);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(nullptr);
}

}  // namespace t2m::common
