// SAC really learns: classic Pendulum swing-up (Gymnasium Pendulum-v1 dynamics), seeded.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "treward/rl/replay_buffer.h"
#include "treward/rl/sac.h"

using namespace treward::rl;

namespace {

// Pendulum-v1: theta = 0 upright; obs (cos, sin, theta_dot); torque in [-2, 2]; 200 steps;
// reward -(angle^2 + 0.1 theta_dot^2 + 0.001 u^2). Random policies score about -1200.
class Pendulum {
 public:
  explicit Pendulum(std::uint64_t seed) : rng_(seed) {}
  void reset(float* obs) {
    th_ = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng_);
    thdot_ = std::uniform_real_distribution<double>(-1.0, 1.0)(rng_);
    t_ = 0;
    observe(obs);
  }
  // returns reward; sets truncated at the time limit (the task never terminates)
  double step(double u, float* obs, bool* truncated) {
    u = std::clamp(u, -2.0, 2.0);
    const double g = 10.0, m = 1.0, l = 1.0, dt = 0.05;
    const double ang = std::remainder(th_, 2 * M_PI);
    const double cost = ang * ang + 0.1 * thdot_ * thdot_ + 0.001 * u * u;
    thdot_ = std::clamp(thdot_ + (3 * g / (2 * l) * std::sin(th_) + 3.0 / (m * l * l) * u) * dt,
                        -8.0, 8.0);
    th_ += thdot_ * dt;
    ++t_;
    *truncated = t_ >= 200;
    observe(obs);
    return -cost;
  }

 private:
  void observe(float* obs) const {
    obs[0] = static_cast<float>(std::cos(th_));
    obs[1] = static_cast<float>(std::sin(th_));
    obs[2] = static_cast<float>(thdot_);
  }
  std::mt19937_64 rng_;
  double th_ = 0, thdot_ = 0;
  int t_ = 0;
};

double evaluate(Sac& sac, int episodes, std::uint64_t seed) {
  Pendulum env(seed);
  double total = 0;
  float obs[3], a[1];
  for (int e = 0; e < episodes; ++e) {
    env.reset(obs);
    bool trunc = false;
    while (!trunc) {
      sac.act(obs, 1, a, true);
      total += env.step(a[0], obs, &trunc);
    }
  }
  return total / episodes;
}

}  // namespace

TEST(SacLearning, PendulumSwingUp) {
  SacConfig cfg;
  cfg.obs_dim = 3;
  cfg.act_dim = 1;
  cfg.hidden = {64, 64};
  cfg.batch_size = 128;
  cfg.lr = 1e-3;  // rl-zoo's Pendulum setting
  cfg.seed = 1;
  cfg.action_low = Eigen::VectorXf::Constant(1, -2.0f);
  cfg.action_high = Eigen::VectorXf::Constant(1, 2.0f);
  Sac sac(cfg);
  ReplayBuffer buf(50000, 3, 1);
  Pendulum env(2);
  const int total_steps = 8000, learning_starts = 1000;
  const auto t0 = std::chrono::steady_clock::now();
  const double before = evaluate(sac, 5, 77);
  float obs[3], next[3], a[1];
  env.reset(obs);
  for (int t = 0; t < total_steps; ++t) {
    if (t < learning_starts) {
      sac.randomActions(1, a);
    } else {
      sac.act(obs, 1, a, false);
    }
    bool trunc = false;
    const double r = env.step(a[0], next, &trunc);
    buf.add(obs, a, static_cast<float>(r), next, /*terminal=*/false);  // truncation != terminal
    if (t >= learning_starts) sac.update(buf);
    if (trunc) {
      env.reset(obs);
    } else {
      std::copy(next, next + 3, obs);
    }
  }
  const double after = evaluate(sac, 5, 77);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("Pendulum: return %.1f before, %.1f after %d steps (%ld updates, %.1f s)\n", before,
              after, total_steps, sac.updates(), secs);
  EXPECT_LT(before, -700.0);
  EXPECT_GT(after, -400.0);
}
