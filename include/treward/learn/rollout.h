#pragma once
/// @file rollout.h
/// @brief Roll a policy out in a task: state trajectories and ground-truth returns.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "treward/core/types.h"
#include "treward/sim/vec_env.h"

namespace treward::learn {

/// One episode of a policy.
struct Rollout {
  /// Observations s_0 .. s_{T-1}: the state at each step before its action (s_0 = reset
  /// state), the same convention as the demo bags (State.step = row index).
  StateTrajectory states;
  double return_gt = 0;         ///< ground-truth return (sum of the task's reward)
  int length = 0;               ///< T
  bool terminated = false;      ///< ended by the health rule
  double mean_x_velocity = 0;   ///< mean of StepInfo::x_velocity (m/s)
};

/// Batched policy: observations (n x obs_dim) -> actions (n x act_dim).
using BatchPolicy = std::function<void(const Eigen::Ref<const RowMatrixXd>&, RowMatrixXd&)>;

/// @brief Run @p episodes episodes, env.size() at a time, episode e reset with seed
///        @p seed_base + e (so results do not depend on env.size()).
std::vector<Rollout> collectRollouts(sim::VecEnv& env, const BatchPolicy& policy, int episodes,
                                     uint64_t seed_base);

/// @brief States of @p episodes episodes of uniformly random actions in @p task (seeded),
///        stacked: what the authors' code fits its per-task clip box on ("random-action
///        rollouts"). Episodes end at the health rule when @p terminate_when_unhealthy.
/// @throw std::invalid_argument for an unknown task or episodes < 1.
RowMatrixXd randomActionStates(const std::string& task, int episodes, uint64_t seed,
                               bool terminate_when_unhealthy);

}  // namespace treward::learn
