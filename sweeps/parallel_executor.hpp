#pragma once
// The one executor behind sweeps and tuning: `count` independent tasks handed out to `threads`
// worker threads in index order (each thread takes the next undone index). Sweeps run their
// points through it, tuning its multi-start optimisations. The first exception a task throws is
// rethrown in the caller once every thread has stopped; the other tasks then stop being started.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vmc {

inline void runParallel(std::size_t count, int threads, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_lock;
  const auto worker = [&]() {
    for (std::size_t k; !failed && (k = next++) < count;) {
      try {
        task(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_lock);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int n = static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), count)));
  std::vector<std::thread> pool;
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace vmc
