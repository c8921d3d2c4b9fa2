#pragma once
// Small builders shared by the core and io tests of reward models and selections.
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "treward/core/monomial.h"
#include "treward/core/normalizer.h"
#include "treward/core/reward_model.h"

namespace treward::test {

/// Monomial from its factors, e.g. {0, 0, 3} = z0^2 z3.
inline core::Monomial mono(std::vector<int> factors) { return core::Monomial::fromFactors(std::move(factors)); }

/// Eigen vector from a list.
inline Eigen::VectorXd vec(std::vector<double> v) {
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// 3-dim model: R = 2*z0 - 0.5*z1*z2^2 + 1.5*z0^2,  z = (s - [1, 0, -1]) / [2, 1, 0.5]
inline core::RewardModel smallModel() {
  Eigen::VectorXd off(3), sc(3), w(3);
  off << 1.0, 0.0, -1.0;
  sc << 2.0, 1.0, 0.5;
  w << 2.0, -0.5, 1.5;
  std::vector<core::Monomial> m = {mono({0}), mono({1, 2, 2}), mono({0, 0})};
  return core::RewardModel("toy", {"x", "vx", "theta"}, core::Normalizer(off, sc), m, w);
}

/// The message of the std::invalid_argument @p f throws, or "<no error>".
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace treward::test
