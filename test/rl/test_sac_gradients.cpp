// SAC gradients against finite differences, in double precision: the squashed-Gaussian
// log-prob and its reparameterised gradient, the critic loss, the actor loss, the alpha loss;
// and the float update against the same functions composed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gradient_check.h"
#include "treward/rl/normal.h"
#include "treward/rl/sac_core.h"

using namespace treward::rl;

namespace {

constexpr int kObs = 3, kAct = 2, kBatch = 16;

SacConfig smallConfig() {
  SacConfig c;
  c.obs_dim = kObs;
  c.act_dim = kAct;
  c.hidden = {16, 16};
  c.batch_size = kBatch;
  c.gamma = 0.9;
  c.init_alpha = 0.3;
  return c;
}

template <class S>
struct TestBatch {
  std::vector<S> obs, act, reward, next_obs, done, eps_next, eps_cur;
  BatchRef<S> ref() const {
    BatchRef<S> b;
    b.n = static_cast<int>(reward.size());
    b.obs = obs.data();
    b.act = act.data();
    b.reward = reward.data();
    b.next_obs = next_obs.data();
    b.done = done.data();
    return b;
  }
};

template <class S>
TestBatch<S> makeBatch(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd;
  std::uniform_real_distribution<double> ud(-0.95, 0.95);
  TestBatch<S> b;
  for (int i = 0; i < n * kObs; ++i) b.obs.push_back(static_cast<S>(nd(rng)));
  for (int i = 0; i < n * kObs; ++i) b.next_obs.push_back(static_cast<S>(nd(rng)));
  for (int i = 0; i < n * kAct; ++i) b.act.push_back(static_cast<S>(ud(rng)));
  for (int i = 0; i < n; ++i) b.reward.push_back(static_cast<S>(nd(rng)));
  for (int i = 0; i < n; ++i) b.done.push_back(i % 5 == 2 ? S(1) : S(0));
  for (int i = 0; i < n * kAct; ++i) b.eps_next.push_back(static_cast<S>(nd(rng)));
  for (int i = 0; i < n * kAct; ++i) b.eps_cur.push_back(static_cast<S>(nd(rng)));
  return b;
}

using treward::test::expectGradClose;

}  // namespace

TEST(SquashedGaussian, LogProbMatchesTextbookFormula) {
  const int n = 5, A = 3;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> nd;
  std::vector<double> out(n * 2 * A), eps(n * A), a(n * A), logp(n), sigma(n * A), work(n * A);
  for (auto& x : out) x = 0.8 * nd(rng);
  for (auto& x : eps) x = nd(rng);
  out[A] = -30.0;            // below the clamp
  out[2 * A + A + 1] = 7.0;  // above the clamp
  squashForward<double>(n, A, out.data(), eps.data(), -20.0, 2.0, a.data(), logp.data(),
                        sigma.data(), work.data());
  for (int i = 0; i < n; ++i) {
    double expect = 0;
    for (int j = 0; j < A; ++j) {
      const double mu = out[i * 2 * A + j];
      const double ls = std::min(std::max(out[i * 2 * A + A + j], -20.0), 2.0);
      const double s = std::exp(ls);
      const double u = mu + s * eps[i * A + j];
      const double gauss = -0.5 * std::pow((u - mu) / s, 2) - ls - 0.5 * std::log(2 * M_PI);
      expect += gauss - std::log(1 - std::tanh(u) * std::tanh(u));
      EXPECT_NEAR(a[i * A + j], std::tanh(u), 1e-15);
      EXPECT_NEAR(sigma[i * A + j], s, 1e-15 * s);
    }
    EXPECT_NEAR(logp[i], expect, 1e-9) << i;
  }
  // Large |u|: the stable form stays finite where log(1 - tanh^2) underflows.
  std::vector<double> big{15.0, 0.0}, e1{0.0}, a1(1), l1(1), s1(1), w1(1);
  squashForward<double>(1, 1, big.data(), e1.data(), -20.0, 2.0, a1.data(), l1.data(), s1.data(),
                        w1.data());
  EXPECT_TRUE(std::isfinite(l1[0]));
  EXPECT_NEAR(l1[0],
              -0.5 * std::log(2 * M_PI) - 2 * (std::log(2.0) - 15.0 - std::log1p(std::exp(-30.0))),
              1e-9);
}

TEST(SquashedGaussian, ReparameterisedGradientWrtActorParams) {
  // L = sum_ij w_ij a_ij + sum_i c_i logp_i, through the actor network, at fixed noise.
  const MlpShape shape({kObs, 16, 16, 2 * kAct});
  std::mt19937_64 rng(4);
  std::vector<double> p(shape.paramCount());
  shape.initParams(p.data(), rng);
  // Push log_std of action 1 above the clamp for every sample (its bias is large), so the
  // clamp's zero gradient is exercised too.
  p[shape.biasOffset(2) + kAct + 1] = 6.0;
  const int n = 8;
  const TestBatch<double> b = makeBatch<double>(n, 17);
  std::normal_distribution<double> nd;
  std::vector<double> w(n * kAct), c(n);
  for (auto& x : w) x = nd(rng);
  for (auto& x : c) x = nd(rng);
  MlpActivations<double> acts;
  std::vector<double> a(n * kAct), logp(n), sigma(n * kAct), work(n * kAct);
  auto loss = [&] {
    actorPolicy<double>(shape, p.data(), n, b.obs.data(), kObs, b.eps_cur.data(), -20.0, 2.0, acts,
                        a.data(), logp.data(), sigma.data(), work.data());
    double s = 0;
    for (int i = 0; i < n * kAct; ++i) s += w[i] * a[i];
    for (int i = 0; i < n; ++i) s += c[i] * logp[i];
    return s;
  };
  loss();
  std::vector<double> dout(n * 2 * kAct);
  squashBackward<double>(n, kAct, acts.act.back().data(), b.eps_cur.data(), a.data(), sigma.data(),
                         w.data(), c.data(), -20.0, 2.0, dout.data());
  MlpBackwardScratch<double> scratch;
  std::vector<double> grad(p.size());
  mlpBackward(shape, p.data(), n, b.obs.data(), kObs, acts, dout.data(), 2 * kAct, scratch,
              grad.data());
  std::vector<double> num(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) num[i] = treward::test::centralDifference(p, i, loss);
  expectGradClose(grad, num, "actor (log-prob + action)");
  // The clamped log_std unit gets exactly zero gradient.
  for (int r = 0; r < 16; ++r)
    EXPECT_EQ(grad[shape.weightOffset(2) + r * 2 * kAct + kAct + 1], 0.0);
  EXPECT_EQ(grad[shape.biasOffset(2) + kAct + 1], 0.0);
}

TEST(SacGradients, CriticLoss) {
  SacCore<double> core(smallConfig());
  std::mt19937_64 rng(5);
  core.initParams(rng);
  // Targets different from the critics, so that the target term is not a copy.
  std::normal_distribution<double> nd(0.0, 0.05);
  for (auto& t : core.targetParams()) t += nd(rng);
  const TestBatch<double> b = makeBatch<double>(kBatch, 6);
  std::vector<double> grad(core.criticParams().size());
  const double loss = core.criticLoss(b.ref(), b.eps_next.data(), grad.data());
  EXPECT_GT(loss, 0.0);
  std::vector<double>& p = core.criticParams();
  std::vector<double> num(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    num[i] = treward::test::centralDifference(p, i, [&] { return core.criticLoss(b.ref(), b.eps_next.data(), nullptr); });
  expectGradClose(grad, num, "critic loss");
}

TEST(SacGradients, ActorLoss) {
  SacCore<double> core(smallConfig());
  std::mt19937_64 rng(7);
  core.initParams(rng);
  const TestBatch<double> b = makeBatch<double>(kBatch, 8);
  std::vector<double> grad(core.actorParams().size());
  double mean_logp = 0;
  core.actorLoss(b.ref(), b.eps_cur.data(), grad.data(), &mean_logp);
  EXPECT_TRUE(std::isfinite(mean_logp));
  std::vector<double>& p = core.actorParams();
  std::vector<double> num(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    num[i] = treward::test::centralDifference(p, i, [&] { return core.actorLoss(b.ref(), b.eps_cur.data(), nullptr); });
  expectGradClose(grad, num, "actor loss");

  // The minimum really switches between the critics on this batch (both paths are tested):
  // compare with the loss where each critic alone is used.
  std::vector<double> c2 = core.criticParams();
  const std::size_t pc = core.criticSize();
  std::vector<double> only1 = c2, only2 = c2;
  std::copy(c2.begin(), c2.begin() + pc, only1.begin() + pc);  // critic 2 := critic 1
  std::copy(c2.begin() + pc, c2.end(), only2.begin());         // critic 1 := critic 2
  const double l_min = core.actorLoss(b.ref(), b.eps_cur.data(), nullptr);
  core.criticParams() = only1;
  const double l_1 = core.actorLoss(b.ref(), b.eps_cur.data(), nullptr);
  core.criticParams() = only2;
  const double l_2 = core.actorLoss(b.ref(), b.eps_cur.data(), nullptr);
  core.criticParams() = c2;
  // -min(Q1, Q2) is larger than both -Q1 and -Q2 on average, strictly when rows differ.
  EXPECT_GT(l_min, l_1 + 1e-9);
  EXPECT_GT(l_min, l_2 + 1e-9);
}

TEST(SacGradients, AlphaLoss) {
  SacCore<double> core(smallConfig());
  std::mt19937_64 rng(9);
  core.initParams(rng);
  double g = 0;
  const double mean_logp = -1.3;
  const double l = core.alphaLoss(mean_logp, &g);
  EXPECT_NEAR(l, -std::log(0.3) * (mean_logp - kAct), 1e-12);
  const double h = 1e-6;
  core.logAlpha() += h;
  const double lp = core.alphaLoss(mean_logp, nullptr);
  core.logAlpha() -= 2 * h;
  const double lm = core.alphaLoss(mean_logp, nullptr);
  EXPECT_NEAR(g, (lp - lm) / (2 * h), 1e-8);
  // logp below the target entropy (too much entropy) -> gradient positive -> alpha decreases
  EXPECT_GT(g, 0.0);
}

// The optimised float update (two lanes, fused Adam/Polyak) equals the same steps composed by
// hand from the loss/gradient functions checked above.
TEST(SacGradients, FloatUpdateEqualsComposedSteps) {
  SacConfig cfg = smallConfig();
  cfg.hidden = {32, 32};
  SacCore<float> fast(cfg), ref(cfg);
  std::mt19937_64 r1(3), r2(3);
  fast.initParams(r1);
  ref.initParams(r2);
  for (int it = 0; it < 3; ++it) {
    const TestBatch<float> b = makeBatch<float>(kBatch, 100 + it);
    const UpdateStats st = fast.update(b.ref(), b.eps_next.data(), b.eps_cur.data());
    // critic step
    std::vector<float> gc(ref.criticParams().size()), ga(ref.actorParams().size());
    const float alpha = ref.alpha();
    const float lc = ref.criticLoss(b.ref(), b.eps_next.data(), gc.data());
    ref.criticAdam().step(ref.criticParams().data(), gc.data());
    // actor step with the updated critics
    float mean_logp = 0;
    const float la = ref.actorLoss(b.ref(), b.eps_cur.data(), ga.data(), &mean_logp);
    ref.actorAdam().step(ref.actorParams().data(), ga.data());
    // alpha step
    float g = 0;
    ref.alphaLoss(mean_logp, &g);
    ref.alphaAdam().step(&ref.logAlpha(), &g);
    // Polyak
    for (std::size_t i = 0; i < ref.targetParams().size(); ++i)
      ref.targetParams()[i] = ref.targetParams()[i] * (1.0f - static_cast<float>(cfg.tau)) +
                              static_cast<float>(cfg.tau) * ref.criticParams()[i];

    EXPECT_FLOAT_EQ(st.alpha, alpha);
    EXPECT_FLOAT_EQ(st.critic_loss, lc);
    EXPECT_FLOAT_EQ(st.actor_loss, la);
    EXPECT_FLOAT_EQ(st.entropy, -mean_logp);
    EXPECT_EQ(fast.criticParams(), ref.criticParams()) << "iteration " << it;
    EXPECT_EQ(fast.actorParams(), ref.actorParams()) << "iteration " << it;
    EXPECT_EQ(fast.logAlpha(), ref.logAlpha());
    for (std::size_t i = 0; i < ref.targetParams().size(); ++i)
      ASSERT_NEAR(fast.targetParams()[i], ref.targetParams()[i], 1e-7) << i;
    ref.targetParams() = fast.targetParams();  // rounding of the hand-written Polyak may differ
  }
  EXPECT_NE(fast.logAlpha(), static_cast<float>(std::log(0.3)));
}
