#pragma once
/// @file lane_pair.h
/// @brief A two-lane task runner: the fixed work decomposition of the SAC update.
///
/// The SAC update is written as a sequence of regions, each made of exactly two tasks (lane 0
/// and lane 1) that touch disjoint data. With one thread both lanes run one after the other on
/// the caller; with two threads lane 1 runs on a worker thread. The decomposition never depends
/// on the thread count, so the results are bit-identical for 1 and 2 threads.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>

namespace treward::rl {

/// @brief Runs pairs of tasks, on the caller only (threads = 1) or on the caller and one
///        persistent worker thread (threads >= 2). Not reentrant; one caller at a time.
class LanePair {
 public:
  /// @param threads 1 = serial; 2 or more = one worker thread (the decomposition has two lanes).
  explicit LanePair(int threads = 1);
  ~LanePair();
  LanePair(const LanePair&) = delete;
  LanePair& operator=(const LanePair&) = delete;

  /// Number of threads used (1 or 2).
  int threads() const { return worker_.joinable() ? 2 : 1; }

  /// @brief Run lane0() and lane1(); returns when both are done. An exception thrown by a lane
  ///        is rethrown here (the one of lane 0 first).
  template <class F0, class F1>
  void run(F0&& lane0, F1&& lane1) {
    if (!worker_.joinable()) {
      lane0();
      lane1();
      return;
    }
    const unsigned long seq =
        post(&invoke<std::remove_reference_t<F1>>, static_cast<void*>(&lane1));
    std::exception_ptr err0;
    try {
      lane0();
    } catch (...) {
      err0 = std::current_exception();
    }
    // If the worker has not picked lane 1 up yet (descheduled on a busy machine), run it here:
    // whoever claims it runs it, the results are the same.
    std::exception_ptr err1;
    if (claim(seq)) {
      try {
        lane1();
      } catch (...) {
        err1 = std::current_exception();
      }
    } else {
      err1 = wait(seq);
    }
    if (err0) std::rethrow_exception(err0);
    if (err1) std::rethrow_exception(err1);
  }


 private:
  template <class F>
  static void invoke(void* f) {
    (*static_cast<F*>(f))();
  }
  unsigned long post(void (*fn)(void*), void* arg);
  bool claim(unsigned long seq);
  std::exception_ptr wait(unsigned long seq);
  void loop();

  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable cv_;
  // state_ = 2 * seq + claimed: the last posted task and whether someone took it.
  std::atomic<unsigned long> state_{0};
  std::atomic<unsigned long> finished_{0};  // seq of the last task the worker finished
  std::atomic<bool> sleeping_{false};
  std::atomic<bool> stop_{false};
  unsigned long seq_ = 0;
  void (*fn_)(void*) = nullptr;
  int precision_ = 0;  // the poster's gemm precision (a task runs in it on either thread)
  void* arg_ = nullptr;
  std::exception_ptr error_;
};

}  // namespace treward::rl
