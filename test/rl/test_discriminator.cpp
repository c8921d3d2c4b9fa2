// The adversarial baselines' classifiers (rl/discriminator.h): loss gradients against finite
// differences, separation of two distributions, and a learner that follows the GAIL reward.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gradient_check.h"
#include "treward/rl/discriminator.h"

using namespace treward;
using namespace treward::rl;

namespace {

RowMatrixXd gaussian(std::mt19937_64& rng, int n, int d, double mean, double sd) {
  std::normal_distribution<double> nd(mean, sd);  // test data only; the library uses core/random.h
  RowMatrixXd x(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) x(i, j) = nd(rng);
  return x;
}

// The analytic gradient against central differences of loss(params), on every parameter.
template <class Loss>
void expectGradientMatches(std::vector<double>& params, const std::vector<double>& grad, Loss loss, const char* what) {
  std::vector<double> num(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) num[i] = test::centralDifference(params, i, loss);
  test::expectGradClose(grad, num, what);
}

AirlBatch airlBatch(std::mt19937_64& rng, int n, int d, double mean) {
  AirlBatch b;
  b.s = gaussian(rng, n, d, mean, 0.5);
  b.s_next = gaussian(rng, n, d, mean, 0.5);
  b.terminal = Eigen::VectorXd::Zero(n);
  b.terminal[0] = 1.0;  // one terminal transition: its h(s') term is dropped
  b.log_pi = gaussian(rng, n, 1, -1.0, 0.3).col(0);
  return b;
}

}  // namespace

TEST(Discriminator, GailLossGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(1);
  GailDiscriminator d(3, {8, 8}, 1e-3, 0.05, 7);
  const RowMatrixXd e = gaussian(rng, 6, 3, 1.0, 1.0), a = gaussian(rng, 5, 3, -1.0, 1.0);
  std::vector<double> grad;
  d.lossAndGradient(e, a, &grad);
  expectGradientMatches(d.params(), grad, [&] { return d.lossAndGradient(e, a, nullptr).loss; }, "loss");
}

TEST(Discriminator, AirlLossGradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(2);
  AirlDiscriminator d(2, {6}, 0.9, 1e-3, 0.05, 3);
  const AirlBatch e = airlBatch(rng, 5, 2, 1.0), a = airlBatch(rng, 4, 2, -1.0);
  std::vector<double> grad;
  d.lossAndGradient(e, a, &grad);
  EXPECT_EQ(grad.size(), d.gShape().paramCount() + d.hShape().paramCount());
  expectGradientMatches(d.params(), grad, [&] { return d.lossAndGradient(e, a, nullptr).loss; }, "loss");
  // f = g(s) + gamma h(s') - h(s), with h(s') dropped at the terminal row; the reward is f - log pi
  const Eigen::VectorXd f = d.f(e), r = d.reward(e);
  EXPECT_NEAR((r - (f - e.log_pi)).norm(), 0.0, 1e-12);
}

TEST(Discriminator, SeparatesTwoDistributions) {
  std::mt19937_64 rng(3);
  GailDiscriminator gail(2, {32, 32}, 3e-3, 1e-3, 11);
  AirlDiscriminator airl(2, {32, 32}, 0.99, 3e-3, 1e-3, 11);
  ClassifierLoss first, last, airl_last;
  for (int step = 0; step < 300; ++step) {
    const RowMatrixXd e = gaussian(rng, 64, 2, 1.0, 0.5), a = gaussian(rng, 64, 2, -1.0, 0.5);
    last = gail.update(e, a);
    if (step == 0) first = last;
    AirlBatch be, ba;
    be.s = e;
    be.s_next = e;
    ba.s = a;
    ba.s_next = a;
    be.terminal = ba.terminal = Eigen::VectorXd::Zero(64);
    be.log_pi = ba.log_pi = Eigen::VectorXd::Zero(64);
    airl_last = airl.update(be, ba);
  }
  EXPECT_LT(last.loss, first.loss);
  EXPECT_GT(last.accuracy_expert, 0.9);
  EXPECT_GT(last.accuracy_learner, 0.9);
  EXPECT_GT(airl_last.accuracy_expert, 0.9);
  EXPECT_GT(airl_last.accuracy_learner, 0.9);
  // the GAIL reward is higher on expert-like states; the recovered AIRL reward orders them too
  RowMatrixXd probe(2, 2);
  probe << 1.0, 1.0, -1.0, -1.0;
  const Eigen::VectorXd r = gail.reward(probe);
  EXPECT_GT(r[0], r[1]);
  EXPECT_GE(r.minCoeff(), 0.0);  // softplus: never negative
  const Eigen::VectorXd gr = airl.g(probe);
  EXPECT_GT(gr[0], gr[1]);
}

// A Gaussian learner following its GAIL reward (REINFORCE on its mean) moves to the expert.
TEST(Discriminator, ALearnerOnTheGailRewardMovesTowardTheExpert) {
  std::mt19937_64 rng(4);
  GailDiscriminator d(1, {16}, 1e-2, 1e-3, 5);
  const double expert_mean = 2.0, sd = 0.5;
  double mu = -1.0;
  for (int round = 0; round < 300; ++round) {
    const RowMatrixXd e = gaussian(rng, 64, 1, expert_mean, sd), a = gaussian(rng, 64, 1, mu, sd);
    for (int k = 0; k < 2; ++k) d.update(e, a);
    const Eigen::VectorXd r = d.reward(a);
    const double base = r.mean();
    double g = 0;
    for (int i = 0; i < a.rows(); ++i) g += (r[i] - base) * (a(i, 0) - mu) / (sd * sd);
    mu += 0.05 * g / static_cast<double>(a.rows());
  }
  EXPECT_NEAR(mu, expert_mean, 0.5);
}

TEST(Discriminator, BadArgumentsAreRefused) {
  EXPECT_THROW(GailDiscriminator(0, {8}, 1e-3, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(GailDiscriminator(2, {}, 1e-3, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(GailDiscriminator(2, {8}, 0.0, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(GailDiscriminator(2, {8}, 1e-3, -1.0, 1), std::invalid_argument);
  EXPECT_THROW(AirlDiscriminator(2, {8}, 1.5, 1e-3, 0.0, 1), std::invalid_argument);
  GailDiscriminator d(2, {4}, 1e-3, 0.0, 1);
  EXPECT_THROW(d.logits(RowMatrixXd::Zero(3, 5)), std::invalid_argument);
  EXPECT_THROW(d.update(RowMatrixXd::Zero(0, 2), RowMatrixXd::Zero(3, 2)), std::invalid_argument);
  AirlDiscriminator a(2, {4}, 0.9, 1e-3, 0.0, 1);
  AirlBatch b;
  b.s = b.s_next = RowMatrixXd::Zero(3, 2);
  b.terminal = Eigen::VectorXd::Zero(2);  // wrong length
  b.log_pi = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(a.f(b), std::invalid_argument);
}
