#include "common/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace t2m::common {
namespace {

// What a path is when it is not a regular file, in a user's words.
std::string KindOf(const struct stat& s) {
  if (S_ISDIR(s.st_mode)) return "a folder";
  if (S_ISFIFO(s.st_mode)) return "a FIFO";
  if (S_ISSOCK(s.st_mode)) return "a socket";
  if (S_ISCHR(s.st_mode) || S_ISBLK(s.st_mode)) return "a device";
  return "not a file";
}

// `read()`, with its std::invalid_argument rethrown as std::runtime_error.
template <typename Read>
auto AsRuntimeError(Read read) {
  try {
    return read();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace

void RequireRegularFile(const std::string& path, const std::string& what) {
  struct stat s {};
  // stat follows symbolic links: a link to a regular file is one.
  if (::stat(path.c_str(), &s) != 0)
    throw std::invalid_argument(
        "cannot read " + what + " '" + path + "': " +
        (errno == ENOENT ? std::string("no such file") : std::strerror(errno)));
  if (!S_ISREG(s.st_mode))
    throw std::invalid_argument("cannot read " + what + " '" + path +
                                "': not a regular file (" + KindOf(s) + ")");
}

std::ifstream OpenInputFile(const std::string& path, const std::string& what,
                            bool binary) {
  RequireRegularFile(path, what);
  std::ifstream in(path,
                   binary ? std::ios::in | std::ios::binary : std::ios::in);
  if (!in)
    throw std::invalid_argument("cannot read " + what + " '" + path +
                                "': " + std::strerror(errno));
  return in;
}

std::string ReadInputFile(const std::string& path, const std::string& what) {
  std::ifstream in = OpenInputFile(path, what, true);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw std::invalid_argument("cannot read " + what + " '" + path +
                                "': read error");
  return text.str();
}

std::string ReadInputFileOrRuntimeError(const std::string& path,
                                        const std::string& what) {
  return AsRuntimeError([&] { return ReadInputFile(path, what); });
}

std::ifstream OpenInputFileOrRuntimeError(const std::string& path,
                                          const std::string& what) {
  return AsRuntimeError([&] { return OpenInputFile(path, what); });
}

}  // namespace t2m::common
