// The ranks of a distributed run and the collectives PPO needs, on the
// engine libtorch already contains: c10d's TCPStore for the rendezvous and
// ProcessGroupGloo for all-reduce and broadcast over TCP.
//
// Failures are named: a rank that dies or stops responding makes every
// other rank's next collective fail within LaunchSettings::timeout_s with
// "rank K stopped responding ..." (each rank bumps a heartbeat counter in
// the store every second from its own thread and connection; on a failed
// collective the counters that stopped moving name the culprit).
#ifndef T2M_RL_DISTRIBUTED_PROCESS_GROUP_H_
#define T2M_RL_DISTRIBUTED_PROCESS_GROUP_H_

#include <torch/types.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "rl/distributed/launch_settings.h"

namespace t2m::rl::distributed {

class ProcessGroup {
 public:
  // The rendezvous: rank 0 hosts the store at MASTER_ADDR:MASTER_PORT, the
  // others connect; every rank checks that all agree on WORLD_SIZE and that
  // no RANK is taken twice, then Gloo connects the ranks. Throws
  // std::runtime_error with one line on an unreachable address, a port in
  // use, a mismatched world size, a duplicate rank or a rank that does not
  // join within the timeout.
  explicit ProcessGroup(const LaunchSettings& settings);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return settings_.rank; }
  int world_size() const { return settings_.world_size; }
  const LaunchSettings& settings() const { return settings_; }

  // In place on a contiguous CPU tensor, the same on every rank. `what`
  // names the collective in an error ("gradient all-reduce").
  void AllReduceSum(torch::Tensor& tensor, const char* what);
  void AllReduceMax(torch::Tensor& tensor, const char* what);
  void Broadcast(torch::Tensor& tensor, int root, const char* what);
  void Barrier(const char* what);
  // True on every rank when `flag` is true on any (e.g. a stop signal).
  bool AnyRank(bool flag);

  // Every rank's `value` for `key`, indexed by rank (through the store, not
  // Gloo: it works before any collective, e.g. to compare the configs that
  // size the collectives; a mismatch there aborts inside Gloo's threads).
  std::vector<std::string> Exchange(const std::string& key,
                                    const std::string& value);

  // Tells the other ranks why this one is about to exit (their failed
  // collective then quotes it); best effort.
  void ReportFailure(const std::string& message);

  // Wall-clock spent inside collectives since the last call [s].
  double TakeCollectiveSeconds();

 private:
  void Run(const char* what, const std::function<void()>& collective);
  // The error after a failed collective, naming the rank(s) whose heartbeat
  // stopped (or rank 0 when its store is gone).
  std::string DiagnoseFailure(const char* what, const std::string& cause);
  void Heartbeat();

  struct Handles;  // c10d's store and Gloo group (process_group.cc)

  LaunchSettings settings_;
  std::unique_ptr<Handles> handles_;
  std::atomic<bool> stopping_{false};
  std::thread heartbeat_;
  double collective_seconds_ = 0;
};

}  // namespace t2m::rl::distributed

#endif  // T2M_RL_DISTRIBUTED_PROCESS_GROUP_H_
