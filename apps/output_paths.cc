#include "apps/output_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace t2m::apps {

namespace fs = std::filesystem;

namespace {

// What a non-regular existing path is, in words; empty for a regular file.
std::string NotRegularKind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";  // a new name
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  return "not a regular file";
}

}  // namespace

void CheckWritableFile(const std::string& path) {
  if (path.empty()) return;
  const std::string kind = NotRegularKind(path);
  if (kind == "a folder")
    throw std::runtime_error("output '" + path + "' is a folder");
  if (!kind.empty())
    throw std::runtime_error("cannot write '" + path + "': it is " + kind +
                             ", not a regular file (nothing replaced)");
  std::error_code ec;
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

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  // A new name: compare the resolved folder and the file name.
  const fs::path pa = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path pb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return pa.lexically_normal() == pb.lexically_normal();
}

void CheckOutputs(const std::vector<NamedPath>& outputs,
                  const std::vector<NamedPath>& inputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    CheckWritableFile(out.path);
    for (size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && SameFile(outputs[j].path, out.path))
        throw std::runtime_error(outputs[j].flag + " and " + out.flag +
                                 " are the same file '" + out.path +
                                 "': give each output its own file");
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && SameFile(in.path, out.path))
        throw std::runtime_error(out.flag + " '" + out.path +
                                 "' is the command's input (" + in.flag +
                                 "): refusing to replace it");
  }
}

}  // namespace t2m::apps
