// Which BLAS library libtorch's matrix products run on. The dynamic linker
// binds libtorch's sgemm_ to the first library that defines it; a program
// that links ATLAS ahead of libtorch (Debian's Ceres target does) silently
// runs every PPO update on ATLAS, 2x slower than on OpenBLAS here.
#ifndef T2M_RL_BLAS_LIBRARY_H_
#define T2M_RL_BLAS_LIBRARY_H_

#include <string>

namespace t2m::rl {

// The resolved path of the library that provides sgemm_ to this process
// ("" when none does).
std::string BlasLibrary();
// True when that library is ATLAS (its f77blas, atlas or libblas build).
bool BlasIsAtlas(const std::string& library);

// Sets OpenBLAS's thread count when OpenBLAS is the loaded BLAS; false (and
// nothing changed) for any other. Debian's OpenBLAS (libopenblas0-pthread)
// starts one thread per core and after each call lets them spin for the
// next: during collection they take a core from the env workers (measured
// at 10 Hz: physics 1.35 → 1.14 s per iteration, training 2,729 → 3,115
// steps/s; docs/results/throughput.md).
bool SetBlasThreads(int threads);

}  // namespace t2m::rl

#endif  // T2M_RL_BLAS_LIBRARY_H_
