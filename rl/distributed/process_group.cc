#include "rl/distributed/process_group.h"

#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <chrono>
#include <stdexcept>
#include <vector>

#include "common/stopwatch.h"

namespace t2m::rl::distributed {

struct ProcessGroup::Handles {
  c10::intrusive_ptr<c10d::TCPStore> store;  // the calling thread's
  c10::intrusive_ptr<c10d::TCPStore> beats;  // the heartbeat thread's own
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

namespace {

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<long>(seconds * 1000));
}

// The first line of an exception's text (c10 errors append a backtrace).
std::string FirstLine(const std::exception& e) {
  const auto* c10_error = dynamic_cast<const c10::Error*>(&e);
  std::string text = c10_error ? c10_error->what_without_backtrace() : e.what();
  const size_t end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

std::string Key(const char* kind, int rank) {
  return std::string("t2m/") + kind + "/" + std::to_string(rank);
}

std::vector<uint8_t> Bytes(const std::string& text) {
  return std::vector<uint8_t>(text.begin(), text.end());
}

std::string ReadString(c10d::Store& store, const std::string& key) {
  const std::vector<uint8_t> bytes = store.get(key);
  return std::string(bytes.begin(), bytes.end());
}

c10::intrusive_ptr<c10d::TCPStore> Connect(const LaunchSettings& s,
                                           bool server) {
  c10d::TCPStoreOptions options;
  options.port = static_cast<uint16_t>(s.master_port);
  options.isServer = server;
  options.waitWorkers = false;  // the join is checked below, with names
  options.timeout = Milliseconds(s.timeout_s);
  return c10::make_intrusive<c10d::TCPStore>(s.master_addr, options);
}

bool IsLoopback(const std::string& address) {
  return address == "localhost" || address.rfind("127.", 0) == 0 ||
         address == "::1";
}

}  // namespace

ProcessGroup::ProcessGroup(const LaunchSettings& s)
    : settings_(s), handles_(std::make_unique<Handles>()) {
  const std::string where = s.master_addr + ":" + std::to_string(s.master_port);
  const std::string me = s.Describe();
  try {
    handles_->store = Connect(s, s.rank == 0);
  } catch (const std::exception& e) {
    if (s.rank == 0)
      throw std::runtime_error(me + ": cannot host the rendezvous store on " +
                               where + " (" + FirstLine(e) +
                               "); is another run using MASTER_PORT?");
    throw std::runtime_error(me + ": cannot reach rank 0's store at " + where +
                             " within " + std::to_string(int(s.timeout_s)) +
                             " s (" + FirstLine(e) +
                             "); is rank 0 running, and are MASTER_ADDR and "
                             "MASTER_PORT its address?");
  }
  c10d::TCPStore& store = *handles_->store;
  const auto timeout = Milliseconds(s.timeout_s);
  if (store.add(Key("rank", s.rank), 1) > 1)
    throw std::runtime_error(me + ": RANK=" + std::to_string(s.rank) +
                             " is already taken by another process of this "
                             "run (each process needs its own RANK)");
  store.set(Key("world", s.rank), Bytes(std::to_string(s.world_size)));
  store.add(Key("beat", s.rank), 1);  // exists before anyone can read it
  // Rank 0 waits for every rank by name; the others compare with rank 0.
  const int first = s.rank == 0 ? 1 : 0, last = s.rank == 0 ? s.world_size : 1;
  for (int r = first; r < last; ++r) {
    try {
      store.wait({Key("world", r)}, timeout);
    } catch (const std::exception&) {
      std::string error = me + ": rank ";
      error += std::to_string(r);
      error += " did not join within ";
      error += std::to_string(int(s.timeout_s));
      error += " s (is it started, with MASTER_ADDR:MASTER_PORT = ";
      error += where;
      throw std::runtime_error(error + "?)");
    }
    const std::string theirs = ReadString(store, Key("world", r));
    if (s.rank != 0) store.add(Key("read_world", s.rank), 1);
    if (theirs != std::to_string(s.world_size)) {
      // Rank 0 hosts the store: it waits (briefly) until the other rank has
      // read WORLD_SIZE, so that both can name the mismatch.
      if (s.rank == 0) {
        try {
          store.wait({Key("read_world", r)}, std::chrono::seconds(2));
        } catch (const std::exception&) {  // it names what it can
        }
      }
      std::string error = me + ": WORLD_SIZE mismatch: rank ";
      error += std::to_string(r);
      error += " has WORLD_SIZE=";
      error += theirs;
      error += ", this rank ";
      throw std::runtime_error(error + std::to_string(s.world_size));
    }
  }
  auto options = c10d::ProcessGroupGloo::Options::create(timeout);
  try {
    if (!s.socket_interface.empty())
      options->devices.push_back(
          c10d::ProcessGroupGloo::createDeviceForInterface(s.socket_interface));
    else if (IsLoopback(s.master_addr))
      options->devices.push_back(
          c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    else
      options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
  } catch (const std::exception& e) {
    const std::string error = me + ": no network device for Gloo (" +
                              FirstLine(e) + "); set GLOO_SOCKET_IFNAME";
    ReportFailure(error);  // the others then say why, not "Broken pipe"
    throw std::runtime_error(error);
  }
  options->threads = 1;  // one collective at a time: the learner's
  try {
    handles_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(
        c10::make_intrusive<c10d::PrefixStore>("gloo", handles_->store), s.rank,
        s.world_size, options);
    handles_->beats = Connect(s, false);
  } catch (const std::exception& e) {
    // A rank that failed first left its reason in the store.
    std::string first;
    try {
      for (int r = 0; r < s.world_size && first.empty(); ++r)
        if (r != s.rank && store.check({Key("error", r)}))
          first = "; rank " + std::to_string(r) +
                  " failed first: " + ReadString(store, Key("error", r));
    } catch (const std::exception&) {  // the store went with rank 0
    }
    throw std::runtime_error(me + ": Gloo could not connect the ranks (" +
                             FirstLine(e) + ")" + first);
  }
  heartbeat_ = std::thread([this] { Heartbeat(); });
}

ProcessGroup::~ProcessGroup() {
  stopping_ = true;
  if (heartbeat_.joinable()) heartbeat_.join();
}

void ProcessGroup::Heartbeat() {
  const std::string key = Key("beat", settings_.rank);
  while (!stopping_) {
    for (int i = 0; i < 10 && !stopping_; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    try {
      handles_->beats->add(key, 1);
    } catch (...) {  // the store is gone: the collectives will say so
      return;
    }
  }
}

std::vector<std::string> ProcessGroup::Exchange(const std::string& key,
                                                const std::string& value) {
  c10d::TCPStore& store = *handles_->store;
  store.set("t2m/exchange/" + key + "/" + std::to_string(settings_.rank),
            Bytes(value));
  std::vector<std::string> values(settings_.world_size);
  for (int r = 0; r < settings_.world_size; ++r) {
    const std::string k = "t2m/exchange/" + key + "/" + std::to_string(r);
    try {
      store.wait({k}, Milliseconds(settings_.timeout_s));
    } catch (const std::exception& e) {
      throw std::runtime_error(settings_.Describe() + ": rank " +
                               std::to_string(r) + " did not give its " + key +
                               " within " +
                               std::to_string(int(settings_.timeout_s)) +
                               " s (" + FirstLine(e) + ")");
    }
    values[r] = ReadString(store, k);
  }
  return values;
}

void ProcessGroup::ReportFailure(const std::string& message) {
  try {
    handles_->store->set(Key("error", settings_.rank), Bytes(message));
  } catch (...) {  // best effort: the store may be gone already
  }
}

std::string ProcessGroup::DiagnoseFailure(const char* what,
                                          const std::string& cause) {
  const std::string me = settings_.Describe();
  const std::string failed =
      std::string(what) + " failed on " + me + " (" + cause + ")";
  c10d::TCPStore& store = *handles_->store;
  try {
    store.setTimeout(std::chrono::seconds(5));
    std::vector<int> others;
    for (int r = 0; r < settings_.world_size; ++r)
      if (r != settings_.rank) others.push_back(r);
    for (int r : others)
      if (store.check({Key("error", r)}))
        return "rank " + std::to_string(r) +
               " failed: " + ReadString(store, Key("error", r)) + "; " + failed;
    std::vector<std::string> before;
    for (int r : others) before.push_back(ReadString(store, Key("beat", r)));
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    std::string stale;
    for (size_t i = 0; i < others.size(); ++i)
      if (ReadString(store, Key("beat", others[i])) == before[i])
        stale += (stale.empty() ? "" : ", ") + std::to_string(others[i]);
    if (!stale.empty())
      return "rank " + stale +
             " stopped responding (no heartbeat for 2.5 s): " + failed;
    return failed +
           "; every other rank's heartbeat still beats: one is "
           "alive but stuck, or the network dropped";
  } catch (const std::exception&) {
    return "rank 0 is gone (its rendezvous store at " + settings_.master_addr +
           ":" + std::to_string(settings_.master_port) +
           " does not answer): " + failed;
  }
}

void ProcessGroup::Run(const char* what,
                       const std::function<void()>& collective) {
  const common::Stopwatch watch;
  try {
    collective();
  } catch (const std::exception& e) {
    throw std::runtime_error(DiagnoseFailure(what, FirstLine(e)));
  }
  collective_seconds_ += watch.Seconds();
}

void ProcessGroup::AllReduceSum(torch::Tensor& tensor, const char* what) {
  Run(what, [&] {
    std::vector<torch::Tensor> tensors{tensor};
    handles_->group->allreduce(tensors)->wait();
  });
}

void ProcessGroup::AllReduceMax(torch::Tensor& tensor, const char* what) {
  Run(what, [&] {
    std::vector<torch::Tensor> tensors{tensor};
    c10d::AllreduceOptions options;
    options.reduceOp = c10d::ReduceOp::MAX;
    handles_->group->allreduce(tensors, options)->wait();
  });
}

void ProcessGroup::Broadcast(torch::Tensor& tensor, int root,
                             const char* what) {
  Run(what, [&] {
    std::vector<torch::Tensor> tensors{tensor};
    c10d::BroadcastOptions options;
    options.rootRank = root;
    handles_->group->broadcast(tensors, options)->wait();
  });
}

void ProcessGroup::Barrier(const char* what) {
  Run(what, [&] { handles_->group->barrier()->wait(); });
}

bool ProcessGroup::AnyRank(bool flag) {
  torch::Tensor value = torch::tensor({flag ? 1 : 0}, torch::kInt32);
  AllReduceMax(value, "stop vote");
  return value.item<int>() != 0;
}

double ProcessGroup::TakeCollectiveSeconds() {
  const double s = collective_seconds_;
  collective_seconds_ = 0;
  return s;
}

}  // namespace t2m::rl::distributed
