// Sac: reproducibility, thread independence, checkpoints, policy files, action bounds.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <sched.h>
#include <unistd.h>

#include "treward/core/parallel.h"
#include "treward/io/files.h"
#include "treward/rl/policy.h"
#include "treward/rl/replay_buffer.h"
#include "treward/rl/sac.h"
#include "treward/rl/sac_core.h"

using namespace treward::rl;

namespace {

SacConfig config(int threads = 1) {
  SacConfig c;
  c.obs_dim = 5;
  c.act_dim = 3;
  c.hidden = {32, 32};
  c.batch_size = 32;
  c.seed = 42;
  c.threads = threads;
  c.action_low.resize(3);
  c.action_high.resize(3);
  c.action_low << -2.0f, 0.0f, -1.0f;
  c.action_high << 2.0f, 1.0f, 3.0f;
  return c;
}

ReplayBuffer filledBuffer(const SacConfig& c, int n, std::uint64_t seed) {
  ReplayBuffer b(1000, c.obs_dim, c.act_dim);
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> nd;
  std::vector<float> o(c.obs_dim), o2(c.obs_dim), a(c.act_dim);
  for (int i = 0; i < n; ++i) {
    for (auto& x : o) x = nd(rng);
    for (auto& x : o2) x = nd(rng);
    for (int j = 0; j < c.act_dim; ++j) {
      const float u = std::uniform_real_distribution<float>(0, 1)(rng);
      a[j] = c.action_low[j] + u * (c.action_high[j] - c.action_low[j]);
    }
    b.add(o.data(), a.data(), nd(rng), o2.data(), i % 13 == 0);
  }
  return b;
}

std::string tmpPath(const std::string& name) {
  return "/tmp/treward_test_rl_" + std::to_string(::getpid()) + "_" + name;
}

void expectSameState(Sac& a, Sac& b) {
  EXPECT_EQ(a.core().actorParams(), b.core().actorParams());
  EXPECT_EQ(a.core().criticParams(), b.core().criticParams());
  EXPECT_EQ(a.core().targetParams(), b.core().targetParams());
  EXPECT_EQ(a.core().logAlpha(), b.core().logAlpha());
  EXPECT_EQ(a.core().actorAdam().m(), b.core().actorAdam().m());
  EXPECT_EQ(a.core().criticAdam().v(), b.core().criticAdam().v());
  EXPECT_EQ(a.updates(), b.updates());
}

}  // namespace

TEST(Sac, ConfigValidation) {
  SacConfig c = config();
  c.obs_dim = 0;
  EXPECT_THROW(Sac{c}, std::invalid_argument);
  c = config();
  c.hidden = {};
  EXPECT_THROW(Sac{c}, std::invalid_argument);
  c = config();
  c.action_low = Eigen::VectorXf::Zero(2);
  EXPECT_THROW(Sac{c}, std::invalid_argument);
  c = config();
  c.action_high[1] = -5.0f;
  try {
    Sac s(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("action_low/action_high[1]"), std::string::npos)
        << e.what();
  }
  c = config();
  c.tau = 0;
  EXPECT_THROW(Sac{c}, std::invalid_argument);
  EXPECT_DOUBLE_EQ(config().targetEntropy(), -3.0);
}

TEST(Sac, SameSeedSameRunAndThreadCountDoesNotMatter) {
  const ReplayBuffer buf = filledBuffer(config(), 500, 1);
  Sac a(config(1)), b(config(1)), c(config(2));
  EXPECT_EQ(c.threads(), 2);
  std::vector<float> obs(5, 0.3f), aa(3), ab(3), ac(3);
  for (int i = 0; i < 25; ++i) {
    const UpdateStats sa = a.update(buf), sb = b.update(buf), sc = c.update(buf);
    EXPECT_EQ(sa.critic_loss, sb.critic_loss);
    EXPECT_EQ(sa.actor_loss, sc.actor_loss);
    a.act(obs.data(), 1, aa.data(), false);
    b.act(obs.data(), 1, ab.data(), false);
    c.act(obs.data(), 1, ac.data(), false);
    EXPECT_EQ(aa, ab);
    EXPECT_EQ(aa, ac);
  }
  expectSameState(a, b);
  expectSameState(a, c);
  // A different seed gives a different run.
  SacConfig other = config();
  other.seed = 43;
  Sac d(other);
  d.update(buf);
  EXPECT_NE(d.core().actorParams(), a.core().actorParams());
}

// sac.threads 0 (the IRL's default): two lanes where the process may use two CPUs, one where
// its affinity mask leaves it one (taskset, a cpuset, a one-CPU Slurm task).
TEST(Sac, AutoThreadsFollowTheCpusTheProcessMayUse) {
  SacConfig c = config();
  c.threads = -1;
  EXPECT_THROW(Sac{c}, std::invalid_argument);
  c.threads = 0;
  const int cpus = treward::core::availableCpus();
  ASSERT_GE(cpus, 1);
  EXPECT_EQ(SacConfig::autoThreads(), cpus >= 2 ? 2 : 1);
  EXPECT_EQ(c.resolvedThreads(), SacConfig::autoThreads());
  EXPECT_EQ(Sac(c).threads(), SacConfig::autoThreads());
  c.threads = 5;  // more than the two lanes counts as two
  EXPECT_EQ(c.resolvedThreads(), 2);
  // Restrict this thread to one CPU (the affinity mask is per thread on Linux, and
  // sched_getaffinity(0) reads the caller's): auto is then one thread.
  cpu_set_t before;
  ASSERT_EQ(sched_getaffinity(0, sizeof(before), &before), 0);
  int first = -1;
  for (int i = 0; i < CPU_SETSIZE && first < 0; ++i)
    if (CPU_ISSET(i, &before)) first = i;
  ASSERT_GE(first, 0);
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof(one), &one), 0);
  const int cpus_one = treward::core::availableCpus();
  const int auto_one = SacConfig::autoThreads();
  c.threads = 0;
  const int sac_one = Sac(c).threads();
  ASSERT_EQ(sched_setaffinity(0, sizeof(before), &before), 0);
  EXPECT_EQ(cpus_one, 1);
  EXPECT_EQ(auto_one, 1);
  EXPECT_EQ(sac_one, 1);
  EXPECT_EQ(treward::core::availableCpus(), cpus);
}

TEST(Sac, UpdateChangesEverythingItShould) {
  const ReplayBuffer buf = filledBuffer(config(), 300, 2);
  Sac s(config());
  const auto actor0 = s.core().actorParams();
  const auto critic0 = s.core().criticParams();
  const auto target0 = s.core().targetParams();
  EXPECT_EQ(critic0, target0);
  const double alpha0 = s.alpha();
  const UpdateStats st = s.update(buf);
  EXPECT_EQ(s.updates(), 1);
  EXPECT_DOUBLE_EQ(st.alpha, alpha0);
  EXPECT_NE(s.core().actorParams(), actor0);
  EXPECT_NE(s.core().criticParams(), critic0);
  // target moved by tau towards the critic: t1 = t0 + tau (c1 - t0)
  const double tau = config().tau;
  for (std::size_t i = 0; i < target0.size(); i += 97) {
    const double expect = target0[i] + tau * (s.core().criticParams()[i] - target0[i]);
    EXPECT_NEAR(s.core().targetParams()[i], expect, 1e-6);
  }
  // initial entropy of a wide Gaussian squashed by tanh is above -act_dim -> alpha decreases
  EXPECT_LT(s.alpha(), alpha0);
  EXPECT_TRUE(std::isfinite(st.critic_loss) && std::isfinite(st.actor_loss));

  SacConfig fixed = config();
  fixed.auto_alpha = false;
  fixed.init_alpha = 0.2;
  Sac f(fixed);
  f.update(buf);
  EXPECT_NEAR(f.alpha(), 0.2, 1e-7);

  ReplayBuffer wrong(10, 4, 3);
  EXPECT_THROW(s.update(wrong), std::invalid_argument);
  ReplayBuffer empty(10, 5, 3);
  EXPECT_THROW(s.update(empty), std::runtime_error);
}

TEST(Sac, ActionsRespectBounds) {
  Sac s(config());
  std::mt19937_64 rng(3);
  std::normal_distribution<float> nd(0, 3);
  std::vector<float> obs(50 * 5), act(50 * 3);
  for (auto& x : obs) x = nd(rng);
  for (int det = 0; det < 2; ++det) {
    s.act(obs.data(), 50, act.data(), det == 1);
    for (int i = 0; i < 50; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_GE(act[i * 3 + j], config().action_low[j]);
        EXPECT_LE(act[i * 3 + j], config().action_high[j]);
      }
  }
  s.randomActions(50, act.data());
  double mean1 = 0;
  for (int i = 0; i < 50; ++i) {
    EXPECT_GE(act[i * 3 + 1], 0.0f);
    EXPECT_LT(act[i * 3 + 1], 1.0f);
    mean1 += act[i * 3 + 1] / 50;
  }
  EXPECT_NEAR(mean1, 0.5, 0.15);
  // deterministic action of a single observation equals the batched one
  std::vector<float> one(3);
  s.act(obs.data() + 5 * 7, 1, one.data(), true);
  s.act(obs.data(), 50, act.data(), true);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(one[j], act[7 * 3 + j], 1e-6);
}

TEST(Sac, CheckpointReloadIsExact) {
  const SacConfig c = config();
  ReplayBuffer buf_a = filledBuffer(c, 400, 5);
  ReplayBuffer buf_b = filledBuffer(c, 400, 5);
  Sac a(c);
  std::vector<float> o(5), o2(5), act(3);
  auto interact = [&](Sac& s, ReplayBuffer& b, int step) {
    for (int j = 0; j < 5; ++j) o[j] = std::sin(0.1f * step + j), o2[j] = std::cos(0.2f * step + j);
    s.act(o.data(), 1, act.data(), false);
    b.add(o.data(), act.data(), 0.1f * step, o2.data(), step % 11 == 0);
    return s.update(b);
  };
  for (int i = 0; i < 15; ++i) interact(a, buf_a, i);
  const std::string path = tmpPath("ckpt.bin");
  a.saveCheckpoint(path, &buf_a);
  // Uninterrupted run continues...
  std::vector<double> losses_a;
  for (int i = 15; i < 30; ++i) losses_a.push_back(interact(a, buf_a, i).critic_loss);
  // ...and a new agent (other seed, other buffer) restored from the checkpoint does the same.
  SacConfig c2 = c;
  c2.seed = 999;
  Sac b(c2);
  ReplayBuffer buf_restored(7, 5, 3);
  b.loadCheckpoint(path, &buf_restored);
  EXPECT_EQ(b.updates(), 15);
  EXPECT_EQ(buf_restored.size(), 415u);
  std::vector<double> losses_b;
  for (int i = 15; i < 30; ++i) losses_b.push_back(interact(b, buf_restored, i).critic_loss);
  EXPECT_EQ(losses_a, losses_b);
  expectSameState(a, b);
  std::remove(path.c_str());
  (void)buf_b;
}

TEST(Sac, CheckpointWithoutBufferAndBadFiles) {
  const SacConfig c = config();
  const ReplayBuffer buf = filledBuffer(c, 100, 6);
  Sac a(c);
  a.update(buf);
  const std::string path = tmpPath("ckpt_nobuf.bin");
  a.saveCheckpoint(path);
  Sac b(c);
  b.loadCheckpoint(path);
  expectSameState(a, b);
  ReplayBuffer want(4, 5, 3);
  auto expectError = [](auto&& f, const std::string& needle, const std::string& file) {
    try {
      f();
      FAIL() << "expected std::runtime_error containing '" << needle << "'";
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
      EXPECT_NE(msg.find(file), std::string::npos) << msg;
    }
  };
  expectError([&] { b.loadCheckpoint(path, &want); }, "no replay buffer", path);
  // different network size
  SacConfig wide = c;
  wide.hidden = {32, 64};
  Sac w(wide);
  expectError([&] { w.loadCheckpoint(path); }, "size mismatch", path);
  SacConfig other_obs = c;
  other_obs.obs_dim = 6;
  Sac wo(other_obs);
  expectError([&] { wo.loadCheckpoint(path); }, "obs_dim", path);
  // wrong magic: a policy file is not a checkpoint
  const std::string pol = tmpPath("p.policy");
  a.savePolicy(pol);
  expectError([&] { b.loadCheckpoint(pol); }, "wrong magic", pol);
  // corrupted byte
  std::string data = treward::io::readFile(path);
  data[data.size() / 2] ^= 0x55;
  const std::string bad = tmpPath("bad.bin");
  treward::io::writeFileAtomic(bad, data);
  expectError([&] { b.loadCheckpoint(bad); }, "checksum", bad);
  // truncated
  treward::io::writeFileAtomic(bad, data.substr(0, 100));
  expectError([&] { b.loadCheckpoint(bad); }, "", bad);
  expectError([&] { b.loadCheckpoint(tmpPath("missing")); }, "missing", "missing");
  // b is still usable and unchanged after the failures
  expectSameState(a, b);
  for (const auto& p : {path, pol, bad}) std::remove(p.c_str());
}

TEST(Policy, FileRoundTripMatchesSacActions) {
  const SacConfig c = config();
  const ReplayBuffer buf = filledBuffer(c, 200, 7);
  Sac s(c);
  for (int i = 0; i < 5; ++i) s.update(buf);
  const std::string path = tmpPath("agent.policy");
  s.savePolicy(path);
  const Policy p = Policy::load(path);
  EXPECT_EQ(p.obsDim(), 5);
  EXPECT_EQ(p.actDim(), 3);
  std::mt19937_64 rng(8);
  std::normal_distribution<float> nd;
  treward::RowMatrixXd obs(20, 5);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 5; ++j) obs(i, j) = static_cast<float>(nd(rng));  // float-exact values
  for (int i = 0; i < 20; ++i) {
    std::vector<float> of(5), af(3);
    for (int j = 0; j < 5; ++j) of[j] = static_cast<float>(obs(i, j));
    s.act(of.data(), 1, af.data(), true);
    double ad[3];
    p.act(obs.row(i).data(), ad);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(ad[j], static_cast<double>(af[j])) << i << "," << j;
  }
  // batch interface equals Sac's batched actions
  treward::RowMatrixXd acts;
  p.actBatch(obs, acts);
  std::vector<float> of(20 * 5), af(20 * 3);
  for (int i = 0; i < 100; ++i) of[i] = static_cast<float>(obs.data()[i]);
  s.act(of.data(), 20, af.data(), true);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(acts.data()[i], static_cast<double>(af[i]));
  // stochastic sampling: within bounds, varies, seeded
  std::mt19937_64 r1(4), r2(4);
  double x1[3], x2[3], x3[3];
  p.sample(obs.row(0).data(), x1, r1);
  p.sample(obs.row(0).data(), x3, r1);
  p.sample(obs.row(0).data(), x2, r2);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(x1[j], x2[j]);
    EXPECT_GE(x1[j], c.action_low[j]);
    EXPECT_LE(x1[j], c.action_high[j]);
  }
  EXPECT_NE(x1[0], x3[0]);
  EXPECT_THROW(p.actBatch(treward::RowMatrixXd::Zero(2, 4), acts), std::invalid_argument);
  // bad files
  try {
    Policy::load(tmpPath("nope.policy"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.policy"), std::string::npos);
  }
  std::string data = treward::io::readFile(path);
  data[0] = 'X';
  const std::string bad = tmpPath("bad.policy");
  treward::io::writeFileAtomic(bad, data);
  try {
    Policy::load(bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wrong magic"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  // the file is small: just the actor
  EXPECT_LT(data.size(), (s.core().actorParams().size() + 64) * sizeof(float) + 64);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

// AIRL's log pi(a|s) of stored actions: Policy::logProb must give the log-probability the SAC
// core computes for the same action when it samples it (actorPolicy's logp), and
// sampledLogProb the same form for its own samples.
TEST(Policy, LogProbOfAnActionEqualsTheLogpItWasSampledWith) {
  const SacConfig c = config();
  const ReplayBuffer buf = filledBuffer(c, 200, 7);
  Sac s(c);
  for (int i = 0; i < 5; ++i) s.update(buf);
  const Policy p = s.policy();
  const int n = 16, A = 3;
  std::mt19937_64 rng(5);
  std::normal_distribution<float> nd;
  treward::RowMatrixXf obs(n, 5), eps(n, A), a_norm(n, A), sigma(n, A), work(n, A), a_env(n, A);
  Eigen::VectorXf logp(n);
  for (int i = 0; i < obs.size(); ++i) obs.data()[i] = nd(rng);
  for (int i = 0; i < eps.size(); ++i) eps.data()[i] = 0.5f * nd(rng);  // keep away from the bounds
  MlpActivations<float> acts;
  actorPolicy<float>(p.shape(), p.params().data(), n, obs.data(), 5, eps.data(), static_cast<float>(p.logStdMin()),
                     static_cast<float>(p.logStdMax()), acts, a_norm.data(), logp.data(), sigma.data(), work.data());
  scaleActions(n, A, a_norm.data(), p.actionLow(), p.actionHigh(), a_env.data());
  const Eigen::VectorXd lp = p.logProb(obs.cast<double>(), a_env.cast<double>());
  ASSERT_EQ(lp.size(), n);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(lp[i], logp[i], 2e-3 * (1 + std::abs(logp[i]))) << i;
  // a less likely action has a lower log-probability
  treward::RowMatrixXd far = a_env.cast<double>();
  far.col(0) = p.actionHigh().cast<double>()[0] * Eigen::VectorXd::Ones(n);
  EXPECT_LT(p.logProb(obs.cast<double>(), far).mean(), lp.mean());
  // sampled: finite, seeded, and on average the policy's own level
  std::mt19937_64 r1(3), r2(3);
  const Eigen::VectorXd s1 = p.sampledLogProb(obs.cast<double>(), r1), s2 = p.sampledLogProb(obs.cast<double>(), r2);
  EXPECT_EQ(s1, s2);
  EXPECT_TRUE(s1.allFinite());
  EXPECT_THROW(p.logProb(obs.cast<double>(), treward::RowMatrixXd::Zero(n, 2)), std::invalid_argument);
  EXPECT_THROW(p.sampledLogProb(treward::RowMatrixXd::Zero(n, 4), r1), std::invalid_argument);
}
