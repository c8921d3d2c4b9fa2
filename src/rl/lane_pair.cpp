#include "treward/rl/lane_pair.h"

#include "treward/rl/gemm.h"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define TREWARD_PAUSE() _mm_pause()
#else
#define TREWARD_PAUSE() std::this_thread::yield()
#endif

namespace treward::rl {

namespace {
// The worker spins this long for the next task before it sleeps on the condition variable:
// regions of one update follow each other within microseconds, while between updates (the
// training loop steps the simulator) the worker should not burn a core.
constexpr auto kWorkerSpin = std::chrono::microseconds(200);
}  // namespace

LanePair::LanePair(int threads) {
  if (threads >= 2) worker_ = std::thread([this] { loop(); });
}

LanePair::~LanePair() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
  }
  cv_.notify_one();
  worker_.join();
}

unsigned long LanePair::post(void (*fn)(void*), void* arg) {
  const unsigned long seq = ++seq_;
  fn_ = fn;
  arg_ = arg;
  precision_ = static_cast<int>(gemm::threadPrecision());
  error_ = nullptr;
  {
    // The mutex orders the store against a worker that is just going to sleep.
    std::lock_guard<std::mutex> lock(mutex_);
    state_.store(2 * seq, std::memory_order_release);
  }
  if (sleeping_.load(std::memory_order_acquire)) cv_.notify_one();
  return seq;
}

bool LanePair::claim(unsigned long seq) {
  unsigned long expected = 2 * seq;
  return state_.compare_exchange_strong(expected, 2 * seq + 1, std::memory_order_acq_rel);
}

std::exception_ptr LanePair::wait(unsigned long seq) {
  int spins = 0;
  while (finished_.load(std::memory_order_acquire) != seq) {
    if (++spins < 4096) {
      TREWARD_PAUSE();
    } else {
      std::this_thread::yield();  // the worker may have been descheduled mid-task
    }
  }
  return error_;
}

void LanePair::loop() {
  unsigned long seen = 0;  // last state_ value handled
  for (;;) {
    // Spin for a while, then sleep until a new task is posted.
    auto start = std::chrono::steady_clock::now();
    int spins = 0;
    unsigned long st;
    while ((st = state_.load(std::memory_order_acquire)) == seen && !stop_.load()) {
      TREWARD_PAUSE();
      if ((++spins & 255) == 0 && std::chrono::steady_clock::now() - start > kWorkerSpin) {
        std::unique_lock<std::mutex> lock(mutex_);
        sleeping_.store(true, std::memory_order_release);
        cv_.wait(lock, [&] { return state_.load() != seen || stop_.load(); });
        sleeping_.store(false, std::memory_order_relaxed);
        start = std::chrono::steady_clock::now();
      }
    }
    if (st == seen) return;  // stop requested and nothing pending
    seen = st;
    if (st & 1u) continue;  // already claimed by the caller
    unsigned long expected = st;
    if (!state_.compare_exchange_strong(expected, st + 1, std::memory_order_acq_rel))
      continue;  // the caller took it (or already posted the next one): look again
    seen = st + 1;
    try {
      if (gemm::threadPrecision() != static_cast<gemm::Precision>(precision_))
        gemm::setThreadPrecision(static_cast<gemm::Precision>(precision_));
      fn_(arg_);
    } catch (...) {
      error_ = std::current_exception();
    }
    finished_.store(st / 2, std::memory_order_release);
  }
}

}  // namespace treward::rl
