// Where this process sits in a distributed run, read from the environment
// variables every cluster tool already sets: MASTER_ADDR, MASTER_PORT,
// WORLD_SIZE, RANK, LOCAL_RANK (torchrun, a Kubernetes job, by hand), or
// SLURM's SLURM_PROCID / SLURM_NTASKS / SLURM_LOCALID under srun when RANK
// and WORLD_SIZE are not set. No variable at all: one process (world size 1).
#ifndef T2M_RL_DISTRIBUTED_LAUNCH_SETTINGS_H_
#define T2M_RL_DISTRIBUTED_LAUNCH_SETTINGS_H_

#include <functional>
#include <string>

namespace t2m::rl::distributed {

struct LaunchSettings {
  std::string master_addr = "127.0.0.1";  // host of rank 0's TCP store
  int master_port = 29500;                // torch's default
  int world_size = 1;
  int rank = 0;
  int local_rank = 0;  // rank among the processes on this machine
  // Network interface for Gloo's traffic (GLOO_SOCKET_IFNAME, as in torch);
  // empty: the loopback device when MASTER_ADDR is local, else the address
  // the host name resolves to.
  std::string socket_interface;
  // How long a collective or the rendezvous may wait for the other ranks
  // before this rank gives up with an error naming the missing one [s].
  double timeout_s = 60;

  bool distributed() const { return world_size > 1; }
  // "rank 1/2" for log lines.
  std::string Describe() const;
};

// Reads the settings through `get` (std::getenv by default; a function so
// tests need not touch the process environment). Throws
// std::invalid_argument with one line naming the variable on a bad value:
// not a number, WORLD_SIZE < 1, RANK outside [0, WORLD_SIZE), a port
// outside 1-65535, or WORLD_SIZE > 1 without MASTER_ADDR. T2M_DIST_TIMEOUT
// sets timeout_s.
LaunchSettings ReadLaunchSettings(
    const std::function<const char*(const char*)>& get = nullptr);

// A TCP port on 127.0.0.1 that nobody listens on now (the kernel's pick),
// for runs on one machine (`train --nproc`) and the tests.
int FreeLoopbackPort();

}  // namespace t2m::rl::distributed

#endif  // T2M_RL_DISTRIBUTED_LAUNCH_SETTINGS_H_
