// The BLAS libtorch runs on: found, not ATLAS (install-deps.sh installs
// OpenBLAS), and its thread count set by the trainer really changes.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>

#include "rl/blas_library.h"

namespace t2m::rl {
namespace {

int OpenBlasThreads() {
  using GetThreads = int (*)();
  const auto get = reinterpret_cast<GetThreads>(
      dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return get ? get() : -1;
}

TEST(BlasLibrary, LibtorchRunsOnOpenBlas) {
  const std::string library = BlasLibrary();
  ASSERT_FALSE(library.empty());
  EXPECT_FALSE(BlasIsAtlas(library)) << library;
  EXPECT_NE(library.find("openblas"), std::string::npos) << library;
  EXPECT_TRUE(BlasIsAtlas("/usr/lib/x86_64-linux-gnu/atlas/libblas.so.3"));
}

TEST(BlasLibrary, SetBlasThreadsSetsOpenBlassCount) {
  ASSERT_TRUE(SetBlasThreads(1));
  EXPECT_EQ(OpenBlasThreads(), 1);
  ASSERT_TRUE(SetBlasThreads(2));
  EXPECT_EQ(OpenBlasThreads(), 2);
  SetBlasThreads(1);
}

}  // namespace
}  // namespace t2m::rl
