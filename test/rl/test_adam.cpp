// Adam against hand-computed steps (PyTorch convention).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "treward/rl/adam.h"

using treward::rl::Adam;

TEST(Adam, TwoStepsByHand) {
  const double lr = 0.1, b1 = 0.9, b2 = 0.999, eps = 1e-8;
  Adam<double> opt(3, lr, b1, b2, eps);
  std::vector<double> p{1.0, -2.0, 0.5};
  const std::vector<double> g1{0.5, -1.0, 0.0}, g2{-0.25, 3.0, 2.0};
  opt.step(p.data(), g1.data());
  // step 1: m = 0.1 g, v = 0.001 g^2, mhat = g, vhat = g^2 -> p -= lr * g / (|g| + eps)
  EXPECT_NEAR(p[0], 1.0 - 0.1 * 0.5 / (0.5 + eps), 1e-15);
  EXPECT_NEAR(p[1], -2.0 + 0.1 * 1.0 / (1.0 + eps), 1e-15);
  EXPECT_DOUBLE_EQ(p[2], 0.5);  // zero gradient: m = v = 0, no move
  opt.step(p.data(), g2.data());
  // step 2 by the formula
  const double q0 = 1.0 - 0.1 * 0.5 / (0.5 + eps), q1 = -2.0 + 0.1 / (1.0 + eps);
  const double gs1[3] = {0.5, -1.0, 0.0}, gs2[3] = {-0.25, 3.0, 2.0};
  const double start[3] = {q0, q1, 0.5};
  for (int i = 0; i < 3; ++i) {
    const double m = b1 * (1 - b1) * gs1[i] + (1 - b1) * gs2[i];
    const double v = b2 * (1 - b2) * gs1[i] * gs1[i] + (1 - b2) * gs2[i] * gs2[i];
    const double bc1 = 1 - b1 * b1, bc2 = 1 - b2 * b2;
    const double expect = start[i] - (lr / bc1) * m / (std::sqrt(v) / std::sqrt(bc2) + eps);
    EXPECT_NEAR(p[i], expect, 1e-14) << i;
    EXPECT_NEAR(opt.m()[i], m, 1e-15);
    EXPECT_NEAR(opt.v()[i], v, 1e-15);
  }
  EXPECT_EQ(opt.steps(), 2);
}

TEST(Adam, FloatFollowsDouble) {
  Adam<float> of(2, 3e-4);
  Adam<double> od(2, 3e-4);
  std::vector<float> pf{0.3f, -0.7f};
  std::vector<double> pd{0.3f, -0.7f};
  for (int t = 0; t < 50; ++t) {
    const double g0 = std::sin(0.3 * t), g1 = 0.01 * std::cos(t);
    const float gf[2] = {static_cast<float>(g0), static_cast<float>(g1)};
    const double gd[2] = {gf[0], gf[1]};
    of.step(pf.data(), gf);
    od.step(pd.data(), gd);
  }
  EXPECT_NEAR(pf[0], pd[0], 1e-6);
  EXPECT_NEAR(pf[1], pd[1], 1e-6);
  EXPECT_GT(std::abs(pd[0] - 0.3), 1e-3);  // it moved
}

TEST(Adam, RangesEqualOneStep) {
  const std::size_t n = 1000;
  Adam<float> a(n, 1e-3), b(n, 1e-3);
  std::vector<float> pa(n), pb(n), g(n);
  for (std::size_t i = 0; i < n; ++i) {
    pa[i] = pb[i] = std::sin(0.1f * i);
    g[i] = std::cos(0.37f * i);
  }
  for (int t = 0; t < 3; ++t) {
    a.step(pa.data(), g.data());
    b.beginStep();
    b.apply(pb.data(), g.data(), 0, 333);
    b.apply(pb.data(), g.data(), 333, n);
  }
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(pa[i], pb[i]) << i;
}

TEST(Adam, RejectsBadHyperParameters) {
  EXPECT_THROW(Adam<float>(3, 0.0), std::invalid_argument);
  EXPECT_THROW(Adam<float>(3, 1e-3, 1.0), std::invalid_argument);
  EXPECT_THROW(Adam<float>(3, 1e-3, 0.9, -0.1), std::invalid_argument);
}
