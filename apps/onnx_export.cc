#include "apps/onnx_export.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rl/torchscript_export.h"

extern char** environ;

namespace t2m::apps {

bool IsOnnxPath(const std::string& path) {
  return std::filesystem::path(path).extension() == ".onnx";
}

void ExportOnnx(const std::string& policy, const std::string& out) {
  const std::string script =
      std::string(T2M_SOURCE_DIR) + "/python/onnx_export.py";
  const std::string python = "/usr/bin/python3";  // Debian's, with its torch
  if (::access(python.c_str(), X_OK) != 0)
    throw std::runtime_error(
        "policy export: ONNX needs /usr/bin/python3 with python3-torch "
        "(scripts/install-deps.sh)");
  const std::string pid = std::to_string(::getpid());
  const std::string module = out + ".ts.tmp." + pid;
  const std::string log = out + ".log.tmp." + pid;
  rl::ExportTorchScript(policy, module);
  // No shell: the paths go to Python as they are.
  std::vector<std::string> args = {python, script, module, out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t child = 0;
  const int rc = posix_spawn(&child, python.c_str(), &actions, nullptr,
                             argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (rc == 0) ::waitpid(child, &status, 0);
  std::filesystem::remove(module);
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::filesystem::remove(log);
  if (rc != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("policy export: ONNX conversion failed: " +
                             (last.empty() ? std::string("no output") : last));
  std::printf("%s\n", last.c_str());
}

}  // namespace t2m::apps
