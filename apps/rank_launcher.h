// `train --nproc N`: starts N ranks of this same program on this machine,
// with the variables a cluster launcher would set (MASTER_ADDR=127.0.0.1, a
// free MASTER_PORT, WORLD_SIZE, RANK, LOCAL_RANK), and waits for them. A
// stop signal is forwarded once to every rank; when one rank fails, the
// others get the distributed timeout plus a grace period to exit on their
// own (they name the failed rank) before they are killed.
#ifndef T2M_APPS_RANK_LAUNCHER_H_
#define T2M_APPS_RANK_LAUNCHER_H_

#include <string>
#include <vector>

namespace t2m::apps {

// Runs `args` (args[0]: the program) as ranks 0..nproc-1; returns 0 when
// every rank succeeded, else the exit code of the first rank that failed
// (128 + signal for a rank killed by one).
int LaunchRanks(int nproc, const std::vector<std::string>& args,
                double timeout_s);

// This process's command line without `--nproc N` / `--nproc=N`.
std::vector<std::string> CommandLineWithoutNproc();

}  // namespace t2m::apps

#endif  // T2M_APPS_RANK_LAUNCHER_H_
