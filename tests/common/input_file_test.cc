// Inputs are regular files only, outputs replace a file whole or not at
// all, and the memory check refuses what cannot fit.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "common/atomic_file.h"
#include "common/input_file.h"
#include "common/memory_check.h"

namespace t2m::common {
namespace {

namespace fs = std::filesystem;

std::string Temp(const std::string& name) {
  return ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid());
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, NamesWhatAPathIsWhenItIsNotARegularFile) {
  const std::string dir = Temp("input_dir");
  fs::create_directories(dir);
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ErrorOf([&] { RequireRegularFile(fifo, "policy"); }),
            "cannot read policy '" + fifo + "': not a regular file (a FIFO)");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile(dir, "config"); }),
            "cannot read config '" + dir + "': not a regular file (a folder)");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile("/dev/null", "config"); }),
            "cannot read config '/dev/null': not a regular file (a device)");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile(dir + "/none", "demos"); }),
            "cannot read demos '" + dir + "/none': no such file");
  const std::string file = dir + "/file.yaml";
  std::ofstream(file) << "a: 1\n";
  fs::create_symlink(file, dir + "/link.yaml");  // a link to a file is one
  EXPECT_EQ(ReadInputFile(dir + "/link.yaml", "config"), "a: 1\n");
  fs::remove_all(dir);
}

TEST(AtomicFile, AFileSizeLimitKeepsThePreviousFileAndNoTemporary) {
  const std::string dir = Temp("atomic_dir");
  fs::create_directories(dir);
  const std::string path = dir + "/out.csv";
  WriteFileAtomically(path, "old");
  struct rlimit old_limit;
  getrlimit(RLIMIT_FSIZE, &old_limit);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // as main() does
  struct rlimit small = old_limit;
  small.rlim_cur = 1024;
  setrlimit(RLIMIT_FSIZE, &small);
  const std::string error =
      ErrorOf([&] { WriteFileAtomically(path, std::string(4096, 'x')); });
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error,
            "cannot write '" + path + "': File too large (nothing replaced)");
  std::ifstream in(path);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.exists();
  EXPECT_EQ(files, 1) << "a temporary was left behind";
  fs::remove_all(dir);
}

TEST(MemoryCheck, RefusesMoreThanTheMachineHasFree) {
  const double free = AvailableMemoryBytes();
  ASSERT_GT(free, 0) << "/proc/meminfo has MemAvailable";
  EXPECT_NO_THROW(RequireMemory(0.5 * free, "half"));
  const std::string error = ErrorOf([&] { RequireMemory(2 * free, "a lot"); });
  EXPECT_EQ(error.rfind("a lot needs about ", 0), 0u) << error;
  EXPECT_NE(error.find("more than this machine has free"), std::string::npos);
}

}  // namespace
}  // namespace t2m::common
