// Input files: only regular files are opened. A FIFO would block a reader
// forever, a device or a folder reads as garbage or nothing; every command
// opens its inputs through these so the rule lives in one place.
#ifndef T2M_COMMON_INPUT_FILE_H_
#define T2M_COMMON_INPUT_FILE_H_

#include <fstream>
#include <string>

namespace t2m::common {

// Throws std::invalid_argument "cannot read <what> '<path>': no such file"
// (or "not a regular file (a FIFO)", "... (a folder)", "... (a device)").
void RequireRegularFile(const std::string& path, const std::string& what);

// The whole file, after RequireRegularFile; a read error is named too.
std::string ReadInputFile(const std::string& path, const std::string& what);

// An open stream on a checked regular file (binary mode if asked).
std::ifstream OpenInputFile(const std::string& path, const std::string& what,
                            bool binary = false);

// The same two for loaders whose errors are std::runtime_error (checkpoints,
// encoders, demos, trajectories): the same checks and line, their type.
std::string ReadInputFileOrRuntimeError(const std::string& path,
                                        const std::string& what);
std::ifstream OpenInputFileOrRuntimeError(const std::string& path,
                                          const std::string& what);

}  // namespace t2m::common

#endif  // T2M_COMMON_INPUT_FILE_H_
