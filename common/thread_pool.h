// A fixed pool of worker threads running one parallel-for at a time with
// static chunking: the same work goes to the same index whatever the thread
// count, so results do not depend on scheduling.
#ifndef T2M_COMMON_THREAD_POOL_H_
#define T2M_COMMON_THREAD_POOL_H_

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace t2m::common {

class ThreadPool {
 public:
  explicit ThreadPool(int num_threads);  // 1 runs everything on the caller
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls fn(begin, end) on disjoint chunks covering [0, n); returns when all
  // are done. If fn throws on any thread, the other chunks still finish and
  // the first exception is rethrown here, on the caller's thread.
  void ParallelFor(int n, const std::function<void(int, int)>& fn);
  // Which chunk (0 .. size()-1) item `item` of [0, n) belongs to: items of
  // one chunk always run on one thread, one after another.
  int ChunkOf(int n, int item) const;

 private:
  void WorkerLoop(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int job_size_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;  // the first exception of the current job
};

}  // namespace t2m::common

#endif  // T2M_COMMON_THREAD_POOL_H_
