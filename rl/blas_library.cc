#include "rl/blas_library.h"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

namespace t2m::rl {

std::string BlasLibrary() {
  void* sgemm = dlsym(RTLD_DEFAULT, "sgemm_");
  Dl_info info;
  if (sgemm == nullptr || dladdr(sgemm, &info) == 0 || !info.dli_fname)
    return "";
  std::error_code error;  // symlinks of the alternatives system, resolved
  const auto real = std::filesystem::canonical(info.dli_fname, error);
  return error ? info.dli_fname : real.string();
}

bool BlasIsAtlas(const std::string& library) {
  return library.find("atlas") != std::string::npos ||
         library.find("f77blas") != std::string::npos;
}

bool SetBlasThreads(int threads) {
  // Looked up at run time: only OpenBLAS has this entry point.
  using SetThreads = void (*)(int);
  const auto set = reinterpret_cast<SetThreads>(
      dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set == nullptr) return false;
  set(threads);
  return true;
}

}  // namespace t2m::rl
