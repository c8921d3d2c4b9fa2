#pragma once
/// @file vec_env.h
/// @brief N independent copies of a task stepped in parallel by a persistent worker pool.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/types.h"
#include "treward/sim/task.h"

namespace treward::sim {

/// @brief Vectorised environment: N Tasks (shared compiled model, one mjData each).
///
/// step() steps every copy once, the copies split into contiguous blocks over the worker
/// threads (the calling thread works on the first block). There is no automatic reset: the
/// caller inspects StepInfo::terminated / truncated and calls reset(i, ...). Results are
/// identical to stepping the Tasks sequentially with the same seeds and actions.
class VecEnv {
 public:
  /// @brief Create @p n copies of task @p task.
  /// @param threads worker threads including the caller; 0 = min(n, the CPUs this process may use)
  /// @throw std::invalid_argument for n < 1, threads < 0 or an unknown task
  /// @throw std::runtime_error if the model cannot be loaded (see Task::make)
  VecEnv(const std::string& task, int n, const EnvOptions& opts = {}, int threads = 0);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  int obsDim() const { return envs_.front()->obsDim(); }
  int actDim() const { return envs_.front()->actDim(); }
  int threads() const;
  /// @brief Copy @p i. @throw std::out_of_range for a bad index.
  Task& env(int i);
  const Task& env(int i) const;

  /// @brief Reset copy @p i with @p seed (see Task::reset). @throw std::out_of_range.
  void reset(int i, uint64_t seed, double* obs);
  /// @brief Reset every copy, copy i with seeds[i]; obs resized to size() x obsDim().
  /// @throw std::invalid_argument if seeds.size() != size().
  void resetAll(const std::vector<uint64_t>& seeds, RowMatrixXd& obs);
  /// @brief Step every copy once.
  /// @param actions size() x actDim(), row i for copy i
  /// @param obs output, resized to size() x obsDim()
  /// @param info output, resized to size()
  /// @throw std::invalid_argument for a wrong shape or a NaN/Inf action (names row and
  ///        column); no copy is stepped then.
  void step(const Eigen::Ref<const RowMatrixXd>& actions, RowMatrixXd& obs,
            std::vector<StepInfo>& info);

 private:
  class Pool;
  std::vector<std::unique_ptr<Task>> envs_;
  std::unique_ptr<Pool> pool_;
};

}  // namespace treward::sim
