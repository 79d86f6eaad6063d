// The thread pool: static chunks cover the range once, and an exception in
// a worker's job comes back to the caller instead of std::terminate.
#include "common/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace t2m::common {
namespace {

TEST(ThreadPool, ChunksCoverTheRangeOnce) {
  ThreadPool pool(2);
  std::vector<std::atomic<int>> hits(101);
  pool.ParallelFor(101, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) ++hits[i];
  });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(ThreadPool, AWorkersExceptionReachesTheCaller) {
  ThreadPool pool(2);
  std::atomic<int> finished{0};
  // The last chunk runs on the worker thread.
  auto job = [&](int begin, int end) {
    if (end == 10)
      throw std::runtime_error("worker failed at " + std::to_string(begin));
    ++finished;
  };
  try {
    pool.ParallelFor(10, job);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "worker failed at 5");
  }
  EXPECT_EQ(finished.load(), 1);  // the caller's own chunk still ran
  // The pool is usable afterwards.
  std::atomic<int> sum{0};
  pool.ParallelFor(10, [&](int begin, int end) { sum += end - begin; });
  EXPECT_EQ(sum.load(), 10);
}

}  // namespace
}  // namespace t2m::common
