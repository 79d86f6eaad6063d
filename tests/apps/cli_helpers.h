// Helpers of the CLI tests: run the real binary as a child process and read
// what it printed; a training run small enough for a test.
#ifndef T2M_TESTS_APPS_CLI_HELPERS_H_
#define T2M_TESTS_APPS_CLI_HELPERS_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/hw/process.h"

namespace t2m {

struct Result {
  int rc = -1;
  std::string output;
};

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string Dir() {
  static const std::string dir = [] {
    std::string d =
        ::testing::TempDir() + "/t2m_cli_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Runs `args` (a program and its arguments) as a child process; `env`:
// "NAME=value" entries added to the child's environment.
inline Result RunCommand(const std::vector<std::string>& args, double timeout,
                         const std::vector<std::string>& env = {}) {
  const std::string log = Dir() + "/last.log";
  testing::Process p(args, log, env);
  Result r;
  r.rc = p.Wait(timeout);
  r.output = Slurp(log);
  return r;
}

// The tac2motion binary with `args`.
inline Result RunCli(std::vector<std::string> args, double timeout = 120,
                     const std::vector<std::string>& env = {}) {
  args.insert(args.begin(), T2M_BINARY);
  return RunCommand(args, timeout, env);
}

inline int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n + (!text.empty() && text.back() != '\n');
}

// A training run small enough for a test: 4 envs, tiny networks.
inline std::vector<std::string> TinyTrain(const std::string& out,
                                          long steps = 64) {
  return {"train",
          "--config",
          std::string(T2M_SOURCE_DIR) + "/configs/tac2motion_cylinder.yaml",
          "--out",
          out,
          "--set",
          "tactile.encoder=pooled",
          "--set",
          "ppo.num_envs=4",
          "--set",
          "ppo.horizon=8",
          "--set",
          "ppo.minibatch_size=16",
          "--set",
          "ppo.actor_hidden=[16]",
          "--set",
          "ppo.critic_hidden=[16]",
          "--set",
          "ppo.checkpoint_every=2",
          "--set",
          "ppo.total_steps=" + std::to_string(steps)};
}

}  // namespace t2m

#endif  // T2M_TESTS_APPS_CLI_HELPERS_H_
