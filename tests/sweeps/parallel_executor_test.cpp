#include "sweeps/parallel_executor.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace vmc {
namespace {

TEST(ParallelExecutor, RunsEveryTaskOnceOnSeveralThreads) {
  std::mutex lock;
  std::multiset<size_t> seen;
  std::set<std::thread::id> workers;
  runParallel(200, 3, [&](size_t k) {
    std::this_thread::sleep_for(std::chrono::microseconds(50));
    const std::lock_guard<std::mutex> g(lock);
    seen.insert(k);
    workers.insert(std::this_thread::get_id());
  });
  ASSERT_EQ(seen.size(), 200u);
  for (size_t k = 0; k < 200; ++k) EXPECT_EQ(seen.count(k), 1u) << k;
  EXPECT_GT(workers.size(), 1u);
  EXPECT_LE(workers.size(), 3u);
}

TEST(ParallelExecutor, RethrowsTheFirstFailureAfterEveryThreadStopped) {
  std::atomic<int> ran{0};
  EXPECT_THROW(runParallel(1000, 2,
                           [&](size_t k) {
                             ++ran;
                             if (k == 3) throw std::runtime_error("task 3 failed");
                             // Slow enough that the failure stops the others long before the
                             // last task (trivial tasks let one thread finish all 1000 first).
                             if (k > 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                           }),
               std::runtime_error);
  EXPECT_LT(ran.load(), 1000);  // the remaining tasks were not started
}

TEST(ParallelExecutor, NoTasksAndMoreThreadsThanTasksAreFine) {
  int ran = 0;
  runParallel(0, 4, [&](size_t) { ++ran; });
  EXPECT_EQ(ran, 0);
  runParallel(1, 8, [&](size_t) { ++ran; });
  EXPECT_EQ(ran, 1);
}

}  // namespace
}  // namespace vmc
