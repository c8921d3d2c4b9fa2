/// @file vec_env.cpp
/// @brief VecEnv and its persistent worker pool.
#include "treward/sim/vec_env.h"

#include "treward/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace treward::sim {

/// @brief Fixed set of worker threads; run(job) calls job(w) for w = 0..size()-1, w = 0 on the
///        calling thread, and returns when all are done (rethrowing the first exception).
///
/// Workers spin briefly on an atomic generation counter before sleeping on a condition
/// variable, so back-to-back steps do not pay a full wake-up each time.
class VecEnv::Pool {
 public:
  explicit Pool(int n) : n_(n), errors_(n) {
    for (int w = 1; w < n_; ++w) workers_.emplace_back([this, w] { loop(w); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lk(mu_);
      stop_ = true;
      gen_.fetch_add(1, std::memory_order_release);
    }
    cv_.notify_all();
    for (auto& t : workers_) t.join();
  }
  int size() const { return n_; }

  void run(const std::function<void(int)>& job) {
    if (n_ == 1) {
      job(0);
      return;
    }
    job_ = &job;
    for (auto& e : errors_) e = nullptr;
    pending_.store(n_ - 1, std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lk(mu_);
      gen_.fetch_add(1, std::memory_order_release);
    }
    cv_.notify_all();
    runOne(0);
    // Wait for the workers: spin a little, then sleep.
    for (int i = 0; i < kSpin && pending_.load(std::memory_order_acquire) != 0; ++i) relax(i);
    if (pending_.load(std::memory_order_acquire) != 0) {
      std::unique_lock<std::mutex> lk(mu_);
      done_cv_.wait(lk, [this] { return pending_.load(std::memory_order_acquire) == 0; });
    }
    job_ = nullptr;
    for (auto& e : errors_) {
      if (e) std::rethrow_exception(e);
    }
  }

 private:
  // Short spin (a few tens of microseconds at most) before sleeping: long enough to catch
  // back-to-back steps, short enough not to steal a shared core from the caller's own work
  // (e.g. a SAC update between env steps).
  static constexpr int kSpin = 256;
  static void relax(int i) {
    if (i < 128) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }

  void runOne(int w) {
    try {
      (*job_)(w);
    } catch (...) {
      errors_[w] = std::current_exception();
    }
  }

  void loop(int w) {
    uint64_t seen = 0;
    while (true) {
      for (int i = 0; i < kSpin && gen_.load(std::memory_order_acquire) == seen; ++i) relax(i);
      if (gen_.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lk(mu_);
        cv_.wait(lk, [&] { return gen_.load(std::memory_order_acquire) != seen; });
      }
      seen = gen_.load(std::memory_order_acquire);
      if (stop_) return;
      runOne(w);
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lk(mu_);
        done_cv_.notify_one();
      }
    }
  }

  const int n_;
  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;
  const std::function<void(int)>* job_ = nullptr;
  std::mutex mu_;
  std::condition_variable cv_, done_cv_;
  std::atomic<uint64_t> gen_{0};
  std::atomic<int> pending_{0};
  bool stop_ = false;  // written under mu_ before the final generation bump
};

VecEnv::VecEnv(const std::string& task, int n, const EnvOptions& opts, int threads) {
  if (n < 1)
    throw std::invalid_argument("treward::sim::VecEnv: n must be >= 1, got " + std::to_string(n));
  if (threads < 0) {
    throw std::invalid_argument("treward::sim::VecEnv: threads must be >= 0, got " +
                                std::to_string(threads));
  }
  envs_.reserve(n);
  envs_.push_back(Task::make(task, opts));
  for (int i = 1; i < n; ++i) envs_.push_back(envs_.front()->clone());
  const int t = std::min(core::resolveThreads(threads), n);
  pool_ = std::make_unique<Pool>(t);
}

VecEnv::~VecEnv() = default;

int VecEnv::threads() const { return pool_->size(); }

Task& VecEnv::env(int i) {
  if (i < 0 || i >= size()) {
    throw std::out_of_range("treward::sim::VecEnv: env index " + std::to_string(i) +
                            " outside [0, " + std::to_string(size()) + ")");
  }
  return *envs_[i];
}

const Task& VecEnv::env(int i) const { return const_cast<VecEnv*>(this)->env(i); }

void VecEnv::reset(int i, uint64_t seed, double* obs) { env(i).reset(seed, obs); }

void VecEnv::resetAll(const std::vector<uint64_t>& seeds, RowMatrixXd& obs) {
  if (static_cast<int>(seeds.size()) != size()) {
    throw std::invalid_argument("treward::sim::VecEnv::resetAll: " + std::to_string(seeds.size()) +
                                " seeds for " + std::to_string(size()) + " envs");
  }
  obs.resize(size(), obsDim());
  for (int i = 0; i < size(); ++i) envs_[i]->reset(seeds[i], obs.row(i).data());
}

void VecEnv::step(const Eigen::Ref<const RowMatrixXd>& actions, RowMatrixXd& obs,
                  std::vector<StepInfo>& info) {
  const int n = size(), na = actDim();
  if (actions.rows() != n || actions.cols() != na) {
    std::ostringstream os;
    os << "treward::sim::VecEnv::step: actions must be " << n << " x " << na << ", got "
       << actions.rows() << " x " << actions.cols();
    throw std::invalid_argument(os.str());
  }
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < na; ++a) {
      if (!std::isfinite(actions(i, a))) {
        std::ostringstream os;
        os << "treward::sim::VecEnv::step: action (" << i << ", " << a
           << ") is not finite: " << actions(i, a);
        throw std::invalid_argument(os.str());
      }
    }
  }
  if (obs.rows() != n || obs.cols() != obsDim()) obs.resize(n, obsDim());
  info.resize(n);
  const int t = pool_->size();
  const std::function<void(int)> job = [&](int w) {
    const int begin = (n * w) / t, end = (n * (w + 1)) / t;
    for (int i = begin; i < end; ++i) {
      info[i] = envs_[i]->step(actions.row(i).data(), obs.row(i).data());
    }
  };
  pool_->run(job);
}

}  // namespace treward::sim
