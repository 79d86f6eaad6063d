#include "apps/output_paths.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace t2m::apps {

namespace fs = std::filesystem;

void CheckWritableFile(const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw std::runtime_error("output '" + path + "' is a folder");
  const fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  if (!fs::is_directory(folder, ec))
    throw std::runtime_error("cannot write '" + path + "': folder '" + folder +
                             "' does not exist");
  if (::access(folder.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write '" + path + "': folder '" + folder +
                             "' is not writable");
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write '" + path + "': it is read-only");
}

void CheckWritableFolder(const std::string& path) {
  if (path.empty()) throw std::runtime_error("output folder is empty");
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw std::runtime_error("output folder '" + path + "' is a file");
  fs::create_directories(path, ec);
  if (ec)
    throw std::runtime_error("cannot create output folder '" + path +
                             "': " + ec.message());
  if (::access(path.c_str(), W_OK) != 0)
    throw std::runtime_error("output folder '" + path + "' is not writable");
}

}  // namespace t2m::apps
