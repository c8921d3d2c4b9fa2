#pragma once
/// @file parallel.h
/// @brief A minimal parallel-for over an index range on std::thread (no pool, no OpenMP).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

namespace treward::core {

/// @brief Thrown by parallelFor() when the calling thread's cancel flag (CancelScope) is set.
class OperationCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief The cancel flag of the current thread (nullptr = none); see CancelScope.
inline const std::atomic<bool>*& currentCancelFlag() {
  thread_local const std::atomic<bool>* flag = nullptr;
  return flag;
}

/// @brief While alive, every parallelFor() called from this thread checks @p flag before each
///        item and throws OperationCancelled once it is true: long computations built on
///        parallelFor (KDE pseudo-labels, feature expectations) stop within one item of work
///        (a node's Ctrl-C), without a flag argument through every layer.
class CancelScope {
 public:
  explicit CancelScope(const std::atomic<bool>* flag) : previous_(currentCancelFlag()) { currentCancelFlag() = flag; }
  ~CancelScope() { currentCancelFlag() = previous_; }
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

/// @throw OperationCancelled when @p flag is set.
inline void throwIfCancelled(const std::atomic<bool>* flag) {
  if (flag && flag->load(std::memory_order_relaxed)) throw OperationCancelled("cancelled");
}

/// @brief The CPUs this process may run on: the size of its affinity mask (what taskset, cgroup
///        cpusets and Slurm's CPU binding leave it), else std::thread::hardware_concurrency();
///        at least 1.
inline int availableCpus() {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
#endif
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

/// @brief Number of worker threads to use for a request of @p requested threads:
///        requested > 0 is taken as is, 0 (or negative) means availableCpus().
inline int resolveThreads(int requested) { return requested > 0 ? requested : availableCpus(); }

/// @brief Call fn(i, worker) for every i in [0, n) on up to @p threads threads
///        (0 = all cores). Items are handed out dynamically one at a time, so the items should be
///        coarse (a block of work each). @p worker is in [0, number of threads used) and lets the
///        caller keep per-thread scratch. The first exception thrown by @p fn is rethrown in the
///        calling thread after all workers stopped (remaining items are skipped). With a
///        CancelScope active in the calling thread, a raised flag throws OperationCancelled.
/// @return the number of threads actually used (>= 1).
template <class Fn>
int parallelFor(std::size_t n, int threads, Fn&& fn) {
  const int t = static_cast<int>(std::max<std::size_t>(
      1, std::min<std::size_t>(n, static_cast<std::size_t>(resolveThreads(threads)))));
  const std::atomic<bool>* cancel = currentCancelFlag();
  if (t == 1) {
    for (std::size_t i = 0; i < n; ++i) {
      throwIfCancelled(cancel);
      fn(i, 0);
    }
    return 1;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int worker) {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) break;
      try {
        throwIfCancelled(cancel);
        fn(i, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(t - 1));
  for (int w = 1; w < t; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return t;
}

}  // namespace treward::core
