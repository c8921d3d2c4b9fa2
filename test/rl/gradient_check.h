#pragma once
// Finite-difference gradient checks shared by the rl tests (SAC losses, discriminators).
#include <cmath>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

namespace treward::test {

// Central difference of f w.r.t. p[i].
template <class F>
double centralDifference(std::vector<double>& p, std::size_t i, F&& f, double h = 1e-6) {
  const double keep = p[i];
  p[i] = keep + h;
  const double fp = f();
  p[i] = keep - h;
  const double fm = f();
  p[i] = keep;
  return (fp - fm) / (2 * h);
}

// The analytic gradient @p an against the numeric @p num, element by element; a gradient that is
// mostly zero fails too (it would pass vacuously).
inline void expectGradClose(const std::vector<double>& an, const std::vector<double>& num, const char* what) {
  ASSERT_EQ(an.size(), num.size());
  int nonzero = 0;
  for (std::size_t i = 0; i < an.size(); ++i) {
    EXPECT_NEAR(an[i], num[i], 1e-7 + 1e-5 * std::abs(num[i])) << what << " parameter " << i;
    if (std::abs(num[i]) > 1e-8) ++nonzero;
  }
  EXPECT_GT(nonzero, static_cast<int>(an.size()) / 3) << what << ": gradient mostly zero";
}

}  // namespace treward::test
