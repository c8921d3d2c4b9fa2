#pragma once
/// @file policy.h
/// @brief A trained SAC actor for deployment (simulation node, evaluation, demo recording).
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/types.h"
#include "treward/rl/mlp.h"

namespace treward::rl {

/// @brief Actor network of a SAC agent plus its action bounds; computes in float32 exactly
///        like Sac::act, with a double interface.
///
/// File format ("policy file", written by Sac::savePolicy / Policy::save), little-endian:
///   magic "TRWPOL01" | u32 version = 1 | i32 n_sizes | i32 sizes[n_sizes] (obs, hidden...,
///   2*act) | f64 log_std_min | f64 log_std_max | f32 action_low[act] | f32 action_high[act] |
///   u64 n_params | f32 params[n_params] (layers [W (in x out, row-major), b]...) |
///   u64 checksum of all preceding bytes.
class Policy {
 public:
  Policy() = default;
  /// @brief Build from an actor network (sizes {obs, hidden..., 2*act}) and its parameters.
  /// @throw std::invalid_argument on inconsistent sizes or bounds.
  Policy(const std::vector<int>& sizes, std::vector<float> params, Eigen::VectorXf action_low,
         Eigen::VectorXf action_high, double log_std_min, double log_std_max);

  /// @brief Read a policy file.
  /// @throw std::runtime_error naming the file and the problem (unreadable, wrong magic,
  ///        version, size mismatch, truncated, checksum).
  static Policy load(const std::string& path);
  /// @brief Write a policy file atomically. @throw std::runtime_error naming the file.
  void save(const std::string& path) const;

  int obsDim() const { return shape_.layers() ? shape_.inputDim() : 0; }
  int actDim() const { return shape_.layers() ? shape_.outputDim() / 2 : 0; }
  const MlpShape& shape() const { return shape_; }
  const std::vector<float>& params() const { return params_; }
  const Eigen::VectorXf& actionLow() const { return low_; }
  const Eigen::VectorXf& actionHigh() const { return high_; }
  double logStdMin() const { return log_std_min_; }
  double logStdMax() const { return log_std_max_; }

  /// @brief Deterministic action tanh(mean), scaled to the bounds. obs: obsDim() values,
  ///        action: actDim() values.
  void act(const double* obs, double* action) const;
  /// @brief Deterministic actions for every row of @p obs (n x obsDim()); @p actions resized.
  /// @throw std::invalid_argument if obs has the wrong number of columns.
  void actBatch(const Eigen::Ref<const RowMatrixXd>& obs, RowMatrixXd& actions) const;
  /// @brief Stochastic action tanh(mean + sigma eps), eps ~ N(0, I) drawn from @p rng.
  void sample(const double* obs, double* action, std::mt19937_64& rng) const;
  /// @brief Float interface: n observations -> n actions (eps null = deterministic).
  void actFloat(int n, const float* obs, const float* eps, float* actions) const;

  /// @brief log pi(a | s) of given actions (env scale, n x actDim()) at the rows of @p obs
  ///        (n x obsDim()), in the form of SacCore's logp (the tanh-squashed Gaussian on the
  ///        normalised action; the constant Jacobian of the scaling to the bounds is left out).
  ///        Actions on or beyond a bound are moved 1e-6 inside it. Computed in double from the
  ///        float parameters.
  /// @throw std::invalid_argument if the shapes differ from the policy's.
  Eigen::VectorXd logProb(const Eigen::Ref<const RowMatrixXd>& obs, const Eigen::Ref<const RowMatrixXd>& actions) const;
  /// @brief log pi(a~ | s) of one action a~ ~ pi(. | s) sampled per row of @p obs (noise from
  ///        @p rng): a one-sample estimate of -H(pi(. | s)), the same form as logProb().
  Eigen::VectorXd sampledLogProb(const Eigen::Ref<const RowMatrixXd>& obs, std::mt19937_64& rng) const;

 private:
  MlpShape shape_;
  std::vector<float> params_;
  Eigen::VectorXf low_, high_;
  double log_std_min_ = -20, log_std_max_ = 2;
};

}  // namespace treward::rl
