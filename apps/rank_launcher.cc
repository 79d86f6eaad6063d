#include "apps/rank_launcher.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include "apps/stop_signal.h"
#include "rl/distributed/launch_settings.h"

extern char** environ;

namespace t2m::apps {
namespace {

// The environment of rank `rank`: ours without the launch variables, plus
// the ones for this run.
std::vector<std::string> RankEnvironment(int rank, int nproc, int port) {
  static const char* kLaunch[] = {
      "MASTER_ADDR=", "MASTER_PORT=",  "WORLD_SIZE=",   "RANK=",
      "LOCAL_RANK=",  "SLURM_PROCID=", "SLURM_NTASKS=", "SLURM_LOCALID="};
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    bool launch = false;
    for (const char* prefix : kLaunch)
      launch = launch || entry.rfind(prefix, 0) == 0;
    if (!launch) env.push_back(entry);
  }
  env.push_back("MASTER_ADDR=127.0.0.1");
  env.push_back("MASTER_PORT=" + std::to_string(port));
  env.push_back("WORLD_SIZE=" + std::to_string(nproc));
  env.push_back("RANK=" + std::to_string(rank));
  env.push_back("LOCAL_RANK=" + std::to_string(rank));
  return env;
}

std::vector<char*> Pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (auto& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

int ExitCode(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

std::vector<std::string> CommandLineWithoutNproc() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)),
                        std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  for (size_t begin = 0; begin < all.size();) {
    const size_t end = all.find('\0', begin);
    args.push_back(all.substr(begin, end - begin));
    begin = end == std::string::npos ? all.size() : end + 1;
  }
  std::vector<std::string> kept;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--nproc") {
      ++i;  // and its value
      continue;
    }
    if (args[i].rfind("--nproc=", 0) == 0) continue;
    kept.push_back(args[i]);
  }
  if (!kept.empty()) kept[0] = "/proc/self/exe";  // this very binary
  return kept;
}

int LaunchRanks(int nproc, const std::vector<std::string>& args,
                double timeout_s) {
  const int port = rl::distributed::FreeLoopbackPort();
  std::printf("--nproc %d: ranks 0-%d on 127.0.0.1:%d\n", nproc, nproc - 1,
              port);
  std::fflush(stdout);
  const std::atomic<bool>& interrupted = StopOnSignal();
  std::vector<pid_t> pids;
  pid_t group = 0;
  for (int rank = 0; rank < nproc; ++rank) {
    std::vector<std::string> argv = args,
                             env = RankEnvironment(rank, nproc, port);
    auto argv_p = Pointers(argv), env_p = Pointers(env);
    // One process group for the ranks: a terminal's Ctrl-C reaches the
    // launcher alone, which forwards it once.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, group);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, "/proc/self/exe", nullptr, &attributes,
                                  argv_p.data(), env_p.data());
    posix_spawnattr_destroy(&attributes);
    if (error != 0) {
      if (group != 0) kill(-group, SIGKILL);
      throw std::runtime_error("--nproc: cannot start rank " +
                               std::to_string(rank));
    }
    if (group == 0) group = pid;
    pids.push_back(pid);
  }
  int result = 0, running = nproc;
  bool forwarded = false;
  auto deadline = std::chrono::steady_clock::time_point::max();
  while (running > 0) {
    int status = 0;
    const pid_t pid = waitpid(-group, &status, WNOHANG);
    if (pid > 0) {
      --running;
      const int rank = static_cast<int>(
          std::find(pids.begin(), pids.end(), pid) - pids.begin());
      const int code = ExitCode(status);
      if (code != 0) {
        std::fprintf(stderr, "--nproc: rank %d exited with code %d\n", rank,
                     code);
        if (result == 0) {
          result = code;
          deadline = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::nanoseconds>(
                         std::chrono::duration<double>(timeout_s + 15));
        }
      }
      continue;
    }
    if (interrupted && !forwarded) {
      kill(-group, StopSignalNumber() != 0 ? StopSignalNumber() : SIGINT);
      forwarded = true;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      std::fprintf(stderr,
                   "--nproc: %d rank(s) still running %.0f s after the first "
                   "failure: killing them\n",
                   running, timeout_s + 15);
      kill(-group, SIGKILL);
      deadline = std::chrono::steady_clock::time_point::max();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return result;
}

}  // namespace t2m::apps
