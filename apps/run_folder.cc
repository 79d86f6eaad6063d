#include "apps/run_folder.h"

#include "apps/output_paths.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace t2m::apps {
namespace {

namespace fs = std::filesystem;

bool HoldsRun(const std::string& path) {
  for (const char* name : {"checkpoint.pt", "policy.pt", "metrics.csv"})
    if (fs::exists(path + "/" + name)) return true;
  return false;
}

// Dotted leaf keys of a YAML mapping with their emitted values.
void Flatten(const YAML::Node& node, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (node.IsMap()) {
    for (const auto& item : node)
      Flatten(item.second, prefix + item.first.as<std::string>() + ".", out);
    return;
  }
  YAML::Emitter e;
  e << YAML::Flow << node;
  out.emplace_back(prefix.substr(0, prefix.size() - 1), e.c_str());
}

}  // namespace

RunFolder::RunFolder(const std::string& path, bool resume, bool force)
    : path_(path) {
  CheckWritableFolder(path);
  const std::string lock = File(".lock");
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw std::runtime_error("cannot write in run folder '" + path + "'");
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(lock_fd_, pid, sizeof(pid) - 1, 0);
    std::string holder = n > 0 ? std::string(pid, n) : "?";
    while (!holder.empty() && (holder.back() == '\n')) holder.pop_back();
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw std::runtime_error("run folder '" + path +
                             "' is in use by another train (PID " + holder +
                             ")");
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 ||
      ::pwrite(lock_fd_, me.data(), me.size(), 0) < 0) {
    // The lock holds without the PID note; only the message loses it.
  }
  const bool has_run = HoldsRun(path);
  if (resume && !fs::exists(File("checkpoint.pt")))
    throw std::runtime_error("--resume: no checkpoint.pt in '" + path + "'");
  if (has_run && !resume && !force)
    throw std::runtime_error("run folder '" + path +
                             "' already holds a run: continue it with "
                             "--resume or replace it with --force");
  // Temporaries of writers that died before their rename.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) fs::remove(entry.path(), ec);
  }
}

RunFolder::~RunFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

std::string FirstExperimentDifference(const std::string& saved_yaml,
                                      const std::string& new_yaml) {
  static const std::set<std::string> kSchedule = {
      "ppo.total_steps", "ppo.checkpoint_every", "ppo.threads",
      "ppo.torch_threads"};
  std::vector<std::pair<std::string, std::string>> a, b;
  Flatten(YAML::Load(saved_yaml), "", a);
  Flatten(YAML::Load(new_yaml), "", b);
  std::map<std::string, std::string> ma(a.begin(), a.end()),
      mb(b.begin(), b.end());
  std::set<std::string> keys;
  for (const auto& [k, v] : ma) keys.insert(k);
  for (const auto& [k, v] : mb) keys.insert(k);
  for (const std::string& k : keys) {
    if (k.empty() || kSchedule.count(k)) continue;
    const auto ia = ma.find(k), ib = mb.find(k);
    const std::string va = ia == ma.end() ? "(unset)" : ia->second;
    const std::string vb = ib == mb.end() ? "(unset)" : ib->second;
    if (va != vb) {
      std::string difference = k;
      difference += ": ";
      difference += va;
      difference += " -> ";
      return difference += vb;
    }
  }
  return "";
}

std::string ConfigWithOverrides(const std::string& text,
                                const std::vector<std::string>& overrides) {
  YAML::Node root = YAML::Load(text);
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos) continue;  // the parser reports it
    const std::string key = o.substr(0, eq);
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t dot; (dot = key.find('.', start)) != std::string::npos;
         start = dot + 1)
      parts.push_back(key.substr(start, dot - start));
    parts.push_back(key.substr(start));
    // Walk with fresh handles (yaml-cpp nodes alias on assignment).
    std::vector<YAML::Node> path = {root};
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node child = path.back()[parts[i]];
      if (!child.IsMap()) {
        path.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
        child = path.back()[parts[i]];
      }
      path.push_back(child);
    }
    path.back()[parts.back()] = YAML::Load(o.substr(eq + 1));
  }
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

std::vector<NamedPath> RunOwnFiles(const std::string& folder) {
  static const char* const kRunFiles[] = {"config.yaml", "metrics.csv",
                                          "policy.pt", "checkpoint.pt",
                                          "machine.txt"};
  std::vector<NamedPath> files;
  std::error_code ec;
  if (folder.empty() || !fs::is_directory(folder, ec)) return files;
  for (const char* name : kRunFiles) {
    const fs::path path = fs::path(folder) / name;
    if (fs::is_regular_file(path, ec))
      files.push_back({std::string("the run's ") + name, path.string()});
  }
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(folder) / "policies", ec))
    if (e.is_regular_file(ec))
      files.push_back({"the run's snapshot " + e.path().filename().string(),
                       e.path().string()});
  return files;
}

}  // namespace t2m::apps
