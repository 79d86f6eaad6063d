// The `tac2motion` command-line program. Thin: each subcommand parses its
// options and calls the libraries; exceptions become one clear line and a
// non-zero exit.
#include <spdlog/spdlog.h>

#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "apps/commands.h"
#include "rl/tactile_encoder_factory.h"
#include "sim/scene/mujoco_handles.h"

namespace {

int Run(int argc, char** argv) {
  // libtorch's OpenMP threads spin after each op by default and steal the
  // cores from the env workers (3x slower training here). libgomp reads
  // OMP_WAIT_POLICY when it loads, before main, so set it and re-exec once.
  // c10d's glog lines (a socket timeout while connecting) would duplicate
  // the one-line errors of distributed training: glog reads this at load
  // time too.
  const bool set_omp = std::getenv("OMP_WAIT_POLICY") == nullptr;
  const bool set_glog = std::getenv("GLOG_minloglevel") == nullptr;
  if (set_omp || set_glog) {
    if (set_omp) setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    if (set_glog) setenv("GLOG_minloglevel", "3", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: carry on
  }
  // Keep freed memory in the process: glibc returns large blocks (every
  // 2048×256 activation of a PPO update) to the kernel, and touching fresh
  // pages costs a page fault per 4 KB, a quarter of the update's time here
  // (docs/results/throughput.md).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // Over a file-size limit (ulimit -f) a write fails with EFBIG and the
  // same one-line error and cleanup as a full disk, instead of the default
  // SIGXFSZ that kills the process and leaves its temporaries behind.
  std::signal(SIGXFSZ, SIG_IGN);
  t2m::sim::InstallMujocoHandlers();
  // Pretrained and embedded tactile encoders are rl/'s (libtorch).
  t2m::rl::ProvideLearnedTactileEncoders();
  CLI::App app{"tac2motion: tactile-guided lid twisting with a Shadow Hand"};
  app.require_subcommand(1);
  t2m::apps::RegisterSceneCommands(app);
  t2m::apps::RegisterEnvCommands(app);
  t2m::apps::RegisterTrainCommands(app);
  t2m::apps::RegisterEvalCommands(app);
  t2m::apps::RegisterTactileCommands(app);
  t2m::apps::RegisterGaitCommands(app);
  t2m::apps::RegisterHwCommands(app);
  t2m::apps::RegisterRosCommands(app);
  t2m::apps::RegisterCompareCommands(app);
  t2m::apps::RegisterRenderCommands(app);
  t2m::apps::RegisterPolicyCommands(app);
  t2m::apps::RegisterConfigCommands(app);
  t2m::apps::RegisterReportCommands(app);
  // An unknown command or subcommand is named (CLI11 would only say one is
  // required): `tac2motion frobnicate`, `tac2motion policy frobnicate`.
  const CLI::App* level = &app;
  std::string prefix;  // the commands named so far, "policy "
  for (int i = 1; i < argc && argv[i][0] != '-'; ++i) {
    const auto subs = level->get_subcommands({});
    if (subs.empty()) break;  // a positional argument of a leaf command
    std::string known;
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : subs) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      if (sub->get_name() == argv[i]) next = sub;
    }
    if (next == nullptr) {
      std::cerr << "tac2motion: error: unknown command '" << prefix << argv[i]
                << "' (commands" << (prefix.empty() ? "" : " of '")
                << prefix.substr(0, prefix.empty() ? 0 : prefix.size() - 1)
                << (prefix.empty() ? "" : "'") << ": " << known << ")\n";
      return 1;
    }
    prefix += next->get_name() + " ";
    level = next;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other error (CLI11 adds a "Run with --help" line).
    std::cerr << "tac2motion: error: " << e.what() << " (see --help)\n";
    return e.get_exit_code() != 0 ? e.get_exit_code() : 1;
  } catch (const std::exception& e) {
    std::cerr << "tac2motion: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Setting up the commands can fail too (e.g. out of memory): one line.
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "tac2motion: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "tac2motion: error: unknown exception\n";
  }
  return 1;
}
