// A policy or checkpoint file is a zip archive (libtorch's format) whose
// reader checks no CRC: a flipped byte in its pickled records can crash
// libtorch's TorchScript type parser (SEGV, found by the policy_file
// fuzzer). Every stored entry's CRC-32 is checked here first, so a
// corrupted file is one line, not a crash.
#ifndef T2M_RL_ZIP_INTEGRITY_H_
#define T2M_RL_ZIP_INTEGRITY_H_

#include <string>

namespace t2m::rl {

// "" when `bytes` is a zip whose directory reads and whose stored entries
// match their CRC-32; otherwise what is wrong ("entry 'x/data.pkl' fails
// its CRC", "no zip directory").
std::string ZipIntegrityError(const std::string& bytes);

}  // namespace t2m::rl

#endif  // T2M_RL_ZIP_INTEGRITY_H_
