// Output paths are checked before a command does its work, so that a typo
// in --csv or --out fails in a second with one line, not after an hour.
#ifndef T2M_APPS_OUTPUT_PATHS_H_
#define T2M_APPS_OUTPUT_PATHS_H_

#include <string>

namespace t2m::apps {

// Throws std::runtime_error with one line if the file `path` cannot be
// created or replaced (a missing or read-only folder, a folder in its way,
// a read-only file). An empty path (the output is optional) passes.
void CheckWritableFile(const std::string& path);

// Creates the folder `path` (and its parents) if needed and throws
// std::runtime_error with one line if that fails or it is not writable.
void CheckWritableFolder(const std::string& path);

}  // namespace t2m::apps

#endif  // T2M_APPS_OUTPUT_PATHS_H_
