#pragma once
/// @file adam.h
/// @brief Adam optimiser with PyTorch's conventions (torch.optim.Adam, no weight decay).
///
/// For step t = 1, 2, ...:  m = b1 m + (1 - b1) g;  v = b2 v + (1 - b2) g^2;
///   p -= (lr / (1 - b1^t)) * m / (sqrt(v) / sqrt(1 - b2^t) + eps).
/// The bias corrections are computed in double and the per-element update in S, like
/// PyTorch's single-tensor implementation.
#include <cstddef>
#include <vector>

namespace treward::rl {

/// @brief Adam state (first and second moments, step count) for a flat parameter vector.
template <class S>
class Adam {
 public:
  Adam() = default;
  /// @param n number of parameters. @throw std::invalid_argument for lr <= 0, betas outside
  ///        [0, 1) or eps < 0.
  Adam(std::size_t n, double lr, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);

  /// @brief One full step: beginStep() then apply() over all parameters.
  void step(S* params, const S* grads);
  /// @brief Advance the step counter (call once per step, before apply()).
  void beginStep();
  /// @brief Update parameters [begin, end) with the coefficients of the current step; disjoint
  ///        ranges may be applied concurrently, with the same result as one call.
  void apply(S* params, const S* grads, std::size_t begin, std::size_t end);

  std::size_t size() const { return m_.size(); }
  long steps() const { return t_; }
  double lr() const { return lr_; }
  /// Change the learning rate (takes effect at the next step).
  void setLr(double lr);
  double beta1() const { return beta1_; }
  double beta2() const { return beta2_; }
  double eps() const { return eps_; }

  /// Moments, for checkpoints and tests.
  std::vector<S>& m() { return m_; }
  std::vector<S>& v() { return v_; }
  const std::vector<S>& m() const { return m_; }
  const std::vector<S>& v() const { return v_; }
  /// Set the step counter (checkpoint restore).
  void setSteps(long t) { t_ = t; }

 private:
  std::vector<S> m_, v_;
  double lr_ = 1e-3, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
  long t_ = 0;
  S step_size_ = 0, bc2_sqrt_ = 1;  // coefficients of the current step
};

}  // namespace treward::rl
