// Output paths are checked before a command does its work, so that a typo
// in --csv or --out fails in a second with one line, not after an hour. One
// rule for every command (issue 60): an output is a regular file or a new
// name in an existing writable folder, never a device, FIFO, socket or
// folder, never one of the command's inputs, and no two outputs of one
// command are the same file.
#ifndef T2M_APPS_OUTPUT_PATHS_H_
#define T2M_APPS_OUTPUT_PATHS_H_

#include <string>
#include <vector>

namespace t2m::apps {

// A path with the flag (or role) that named it, for the error line.
struct NamedPath {
  std::string flag;  // "--csv", "the policy", "RUN/metrics.csv"
  std::string path;  // empty: not given (skipped)
};

// Throws std::runtime_error with one line if the file `path` cannot be
// created or replaced (a missing or read-only folder, a folder, device,
// FIFO or socket in its way, a read-only file). An empty path (the output
// is optional) passes.
void CheckWritableFile(const std::string& path);

// Creates the folder `path` (and its parents) if needed and throws
// std::runtime_error with one line if that fails or it is not writable.
void CheckWritableFolder(const std::string& path);

// True if `a` and `b` name the same file: the same inode when both exist
// (hard links, symlinks, "./x" and "x"), else the same normalized path.
bool SameFile(const std::string& a, const std::string& b);

// The whole rule: CheckWritableFile for each output, then no output equal
// to another output or to any input. Throws std::runtime_error naming the
// flags, e.g. "--csv and --trace are the same file 'x.csv'" or "--out
// 'p.pt' is the command's input (--policy): refusing to replace it".
void CheckOutputs(const std::vector<NamedPath>& outputs,
                  const std::vector<NamedPath>& inputs = {});

}  // namespace t2m::apps

#endif  // T2M_APPS_OUTPUT_PATHS_H_
