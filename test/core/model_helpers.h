#pragma once
// Small builders shared by the core tests of reward models (export, factored form).
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "treward/core/monomial.h"

namespace treward::test {

/// Monomial from its factors, e.g. {0, 0, 3} = z0^2 z3.
inline core::Monomial mono(std::vector<int> factors) { return core::Monomial::fromFactors(std::move(factors)); }

/// Eigen vector from a list.
inline Eigen::VectorXd vec(std::vector<double> v) {
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace treward::test
