/// @file test_task.cpp
/// @brief Task semantics: sizes/names, dt, reward recomputed independently, termination on
///        crafted states, determinism, reset noise, clipping and physical sanity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "treward/sim/task.h"

using treward::sim::StepInfo;
using treward::sim::Task;
using treward::sim::EnvOptions;

namespace {

/// Expected constants written out from tasks.md (not read from the implementation).
struct Expected {
  const char* name;
  int obs, act;
  double dt;
  double ctrl_w;
  double healthy;  // 0 = no healthy term
  std::vector<std::string> state_names;
};

const std::vector<Expected>& expected() {
  static const std::vector<Expected> e = {
      {"hopper",
       11,
       3,
       0.008,
       1e-3,
       1.0,
       {"rootz", "rooty", "thigh_joint", "leg_joint", "foot_joint", "rootx_vel", "rootz_vel",
        "rooty_vel", "thigh_joint_vel", "leg_joint_vel", "foot_joint_vel"}},
      {"walker2d",
       17,
       6,
       0.008,
       1e-3,
       1.0,
       {"rootz", "rooty", "thigh_joint", "leg_joint", "foot_joint", "thigh_left_joint",
        "leg_left_joint", "foot_left_joint", "rootx_vel", "rootz_vel", "rooty_vel",
        "thigh_joint_vel", "leg_joint_vel", "foot_joint_vel", "thigh_left_joint_vel",
        "leg_left_joint_vel", "foot_left_joint_vel"}},
      {"half_cheetah",
       17,
       6,
       0.05,
       0.1,
       0.0,
       {"rootz", "rooty", "bthigh", "bshin", "bfoot", "fthigh", "fshin", "ffoot", "rootx_vel",
        "rootz_vel", "rooty_vel", "bthigh_vel", "bshin_vel", "bfoot_vel", "fthigh_vel", "fshin_vel",
        "ffoot_vel"}},
      {"ant", 27, 8, 0.05, 0.5, 1.0, {"torso_z",     "torso_qw",  "torso_qx",    "torso_qy",
                                      "torso_qz",    "hip_1",     "ankle_1",     "hip_2",
                                      "ankle_2",     "hip_3",     "ankle_3",     "hip_4",
                                      "ankle_4",     "torso_vx",  "torso_vy",    "torso_vz",
                                      "torso_wx",    "torso_wy",  "torso_wz",    "hip_1_vel",
                                      "ankle_1_vel", "hip_2_vel", "ankle_2_vel", "hip_3_vel",
                                      "ankle_3_vel", "hip_4_vel", "ankle_4_vel"}},
  };
  return e;
}

std::vector<double> qposOf(const Task& t) {
  return {t.data()->qpos, t.data()->qpos + t.model()->nq};
}
std::vector<double> qvelOf(const Task& t) {
  return {t.data()->qvel, t.data()->qvel + t.model()->nv};
}

/// Independent x for the forward reward: Ant reads the torso body position, the planar robots
/// the root slide joint rootx.
double xOf(const Task& t) {
  if (t.name() == "ant") {
    const int id = mj_name2id(t.model(), mjOBJ_BODY, "torso");
    return t.data()->xpos[3 * id];
  }
  return t.data()->qpos[mj_name2id(t.model(), mjOBJ_JOINT, "rootx")];
}

std::vector<double> randomActions(std::mt19937& g, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> a(n);
  for (auto& v : a) v = u(g);
  return a;
}

}  // namespace

TEST(SimTask, NamesAndUnknownName) {
  const auto names = Task::names();
  ASSERT_EQ(names.size(), 4u);
  try {
    Task::make("humanoid");
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("humanoid"), std::string::npos) << w;
    for (const auto& n : names) EXPECT_NE(w.find(n), std::string::npos) << w;
  }
}

TEST(SimTask, SizesNamesDtAndActionBounds) {
  for (const auto& e : expected()) {
    SCOPED_TRACE(e.name);
    auto t = Task::make(e.name);
    EXPECT_EQ(t->name(), e.name);
    EXPECT_EQ(t->obsDim(), e.obs);
    EXPECT_EQ(t->actDim(), e.act);
    EXPECT_NEAR(t->dt(), e.dt, 1e-15);
    EXPECT_EQ(t->stateNames(), e.state_names);
    ASSERT_EQ(t->actionLow().size(), e.act);
    ASSERT_EQ(t->actionHigh().size(), e.act);
    for (int a = 0; a < e.act; ++a) {
      EXPECT_EQ(t->actionLow()[a], -1.0);
      EXPECT_EQ(t->actionHigh()[a], 1.0);
    }
    std::vector<double> obs(t->obsDim());
    t->reset(1, obs.data());
    EXPECT_EQ(t->episodeStep(), 0);
    for (double v : obs) EXPECT_TRUE(std::isfinite(v));
  }
  auto ant = Task::make("ant");
  const std::vector<std::string> ant_actions = {"hip_4", "ankle_4", "hip_1", "ankle_1",
                                                "hip_2", "ankle_2", "hip_3", "ankle_3"};
  EXPECT_EQ(ant->actionNames(), ant_actions);
  EXPECT_EQ(ant->frameSkip(), 5);
  EXPECT_EQ(Task::make("hopper")->frameSkip(), 4);
}

TEST(SimTask, ObservationLayoutFollowsQposQvel) {
  for (const auto& e : expected()) {
    SCOPED_TRACE(e.name);
    auto t = Task::make(e.name);
    std::vector<double> obs(t->obsDim());
    t->reset(3, nullptr);
    std::mt19937 g(5);
    auto a = randomActions(g, t->actDim(), -1, 1);
    t->step(a.data(), obs.data());
    const auto qp = qposOf(*t), qv = qvelOf(*t);
    const int skip = e.name == std::string("ant") ? 2 : 1;
    const bool clip = e.name == std::string("hopper") || e.name == std::string("walker2d");
    int k = 0;
    for (size_t i = skip; i < qp.size(); ++i) EXPECT_EQ(obs[k++], qp[i]);
    for (double v : qv) EXPECT_EQ(obs[k++], clip ? std::clamp(v, -10.0, 10.0) : v);
    EXPECT_EQ(k, t->obsDim());
  }
}

TEST(SimTask, VelocityClippingInObservation) {
  // Hopper and Walker clip qvel to [-10, 10] in the observation; HalfCheetah and Ant do not.
  for (const auto& e : expected()) {
    SCOPED_TRACE(e.name);
    auto t = Task::make(e.name);
    t->resetWithoutNoise(nullptr);
    auto qp = qposOf(*t), qv = qvelOf(*t);
    qv[0] = 50.0;
    qv.back() = -30.0;
    t->setState(qp.data(), qv.data());
    std::vector<double> obs(t->obsDim());
    t->observe(obs.data());
    const int vel0 = t->obsDim() - t->model()->nv;
    const bool clip = e.name == std::string("hopper") || e.name == std::string("walker2d");
    EXPECT_EQ(obs[vel0], clip ? 10.0 : 50.0);
    EXPECT_EQ(obs.back(), clip ? -10.0 : -30.0);
    EXPECT_EQ(t->data()->qvel[0], 50.0);  // the state itself is not clipped
  }
}

TEST(SimTask, RewardEqualsForwardMinusCtrlPlusHealthyRecomputed) {
  for (const auto& e : expected()) {
    SCOPED_TRACE(e.name);
    auto t = Task::make(e.name);
    std::vector<double> obs(t->obsDim());
    t->reset(11, obs.data());
    std::mt19937 g(17);
    for (int s = 0; s < 30; ++s) {
      // Some values outside [-1, 1] to exercise the clipped control cost.
      auto a = randomActions(g, t->actDim(), -1.5, 1.5);
      const double x0 = xOf(*t);
      const StepInfo info = t->step(a.data(), obs.data());
      const double x1 = xOf(*t);
      double sq = 0;
      for (double v : a) sq += std::pow(std::clamp(v, -1.0, 1.0), 2);
      const double vel = (x1 - x0) / e.dt;
      const double fwd = vel;  // forward_reward_weight 1 in all four tasks
      const double ctrl = e.ctrl_w * sq;
      const double healthy = e.healthy;  // paid every step with terminate_when_unhealthy
      EXPECT_NEAR(info.x_velocity, vel, 1e-9);
      EXPECT_NEAR(info.x_position, x1, 1e-15);
      EXPECT_NEAR(info.forward_reward, fwd, 1e-9);
      EXPECT_NEAR(info.ctrl_cost, ctrl, 1e-12);
      EXPECT_NEAR(info.healthy_reward, healthy, 1e-15);
      EXPECT_NEAR(info.reward, fwd - ctrl + healthy, 1e-9);
      if (info.terminated) break;
    }
  }
}

TEST(SimTask, ActionIsClippedToControlRange) {
  auto a1 = Task::make("half_cheetah");
  auto a2 = Task::make("half_cheetah");
  a1->reset(4, nullptr);
  a2->reset(4, nullptr);
  const std::vector<double> big = {5, -7, 1.5, 1, -1, 100};
  const std::vector<double> clipped = {1, -1, 1, 1, -1, 1};
  for (int s = 0; s < 5; ++s) {
    const StepInfo i1 = a1->step(big.data(), nullptr);
    const StepInfo i2 = a2->step(clipped.data(), nullptr);
    EXPECT_EQ(i1.ctrl_cost, i2.ctrl_cost);
    EXPECT_NEAR(i1.ctrl_cost, 0.6, 1e-12);
    EXPECT_EQ(i1.reward, i2.reward);
  }
  EXPECT_EQ(qposOf(*a1), qposOf(*a2));
  for (int a = 0; a < 6; ++a) EXPECT_EQ(a1->data()->ctrl[a], clipped[a]);
}

TEST(SimTask, NonFiniteActionIsRejectedWithIndex) {
  auto t = Task::make("walker2d");
  t->reset(2, nullptr);
  const auto before = qposOf(*t);
  std::vector<double> a(6, 0.1);
  a[4] = std::numeric_limits<double>::quiet_NaN();
  try {
    t->step(a.data(), nullptr);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("action[4]"), std::string::npos) << e.what();
  }
  a[4] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(t->step(a.data(), nullptr), std::invalid_argument);
  EXPECT_EQ(qposOf(*t), before);
  EXPECT_EQ(t->episodeStep(), 0);
}

TEST(SimTask, HopperTerminationRules) {
  auto t = Task::make("hopper");
  t->resetWithoutNoise(nullptr);
  EXPECT_TRUE(t->isHealthy());
  const auto q0 = qposOf(*t), v0 = qvelOf(*t);
  auto healthyWith = [&](int qi, double qval, int vi, double vval) {
    auto q = q0, v = v0;
    if (qi >= 0) q[qi] = qval;
    if (vi >= 0) v[vi] = vval;
    t->setState(q.data(), v.data());
    return t->isHealthy();
  };
  EXPECT_TRUE(healthyWith(1, 0.71, -1, 0));
  EXPECT_FALSE(healthyWith(1, 0.7, -1, 0));  // strict: z must be > 0.7
  EXPECT_FALSE(healthyWith(1, 0.5, -1, 0));
  EXPECT_TRUE(healthyWith(1, 5.0, -1, 0));  // no upper height bound
  EXPECT_TRUE(healthyWith(2, 0.19, -1, 0));
  EXPECT_FALSE(healthyWith(2, 0.2, -1, 0));  // strict angle
  EXPECT_FALSE(healthyWith(2, -0.2, -1, 0));
  EXPECT_TRUE(healthyWith(-1, 0, 5, 99.0));
  EXPECT_FALSE(healthyWith(-1, 0, 5, 100.0));   // state_vector[2:] strictly inside (-100, 100)
  EXPECT_FALSE(healthyWith(-1, 0, 0, -150.0));  // includes rootx velocity (qvel[0])
  EXPECT_TRUE(healthyWith(0, 1000.0, -1, 0));   // rootx position is not checked
  EXPECT_FALSE(healthyWith(-1, 0, 2, std::numeric_limits<double>::quiet_NaN()));

  // A falling hopper (tilted past 0.2 rad) terminates on the next step; the +1 is still paid
  // on that step. Fresh task: the NaN state above poisons MuJoCo's solver warm start.
  t = Task::make("hopper");
  t->resetWithoutNoise(nullptr);
  auto q = q0;
  q[2] = 0.4;
  t->setState(q.data(), v0.data());
  std::vector<double> zero(3, 0.0);
  StepInfo info = t->step(zero.data(), nullptr);
  EXPECT_TRUE(info.terminated);
  EXPECT_DOUBLE_EQ(info.healthy_reward, 1.0);

  // Switched off: never terminates, healthy reward only while healthy.
  t->setTerminateWhenUnhealthy(false);
  EXPECT_FALSE(t->terminateWhenUnhealthy());
  t->setState(q.data(), v0.data());
  info = t->step(zero.data(), nullptr);
  EXPECT_FALSE(info.terminated);
  EXPECT_DOUBLE_EQ(info.healthy_reward, 0.0);
  EXPECT_NEAR(info.reward, info.forward_reward - info.ctrl_cost, 1e-12);
  t->resetWithoutNoise(nullptr);
  info = t->step(zero.data(), nullptr);
  EXPECT_FALSE(info.terminated);
  EXPECT_DOUBLE_EQ(info.healthy_reward, 1.0);
}

TEST(SimTask, WalkerTerminationRules) {
  auto t = Task::make("walker2d");
  t->resetWithoutNoise(nullptr);
  const auto q0 = qposOf(*t), v0 = qvelOf(*t);
  auto healthyWith = [&](int qi, double val) {
    auto q = q0;
    q[qi] = val;
    t->setState(q.data(), v0.data());
    return t->isHealthy();
  };
  EXPECT_TRUE(healthyWith(1, 0.81));
  EXPECT_FALSE(healthyWith(1, 0.8));
  EXPECT_TRUE(healthyWith(1, 1.99));
  EXPECT_FALSE(healthyWith(1, 2.0));
  EXPECT_TRUE(healthyWith(2, 0.99));
  EXPECT_FALSE(healthyWith(2, 1.0));
  EXPECT_FALSE(healthyWith(2, -1.0));
  EXPECT_TRUE(healthyWith(3, -2.5));  // joint angles are not checked
  auto v = v0;
  v[3] = 500.0;  // no state-range check for Walker
  t->setState(q0.data(), v.data());
  EXPECT_TRUE(t->isHealthy());
}

TEST(SimTask, HalfCheetahNeverTerminates) {
  auto t = Task::make("half_cheetah");
  t->resetWithoutNoise(nullptr);
  auto q = qposOf(*t), v = qvelOf(*t);
  q[1] = -0.65;  // torso on the floor
  q[2] = M_PI;   // upside down
  t->setState(q.data(), v.data());
  EXPECT_TRUE(t->isHealthy());
  std::vector<double> a(6, 0.0);
  for (int s = 0; s < 20; ++s) {
    const StepInfo info = t->step(a.data(), nullptr);
    EXPECT_FALSE(info.terminated);
    EXPECT_EQ(info.healthy_reward, 0.0);
    EXPECT_NEAR(info.reward, info.forward_reward - info.ctrl_cost, 1e-12);
  }
}

TEST(SimTask, AntTerminationRulesClosedInterval) {
  auto t = Task::make("ant");
  t->resetWithoutNoise(nullptr);
  const auto q0 = qposOf(*t), v0 = qvelOf(*t);
  auto healthyZ = [&](double z) {
    auto q = q0;
    q[2] = z;
    t->setState(q.data(), v0.data());
    return t->isHealthy();
  };
  EXPECT_TRUE(healthyZ(0.2));  // closed interval [0.2, 1.0]
  EXPECT_TRUE(healthyZ(1.0));
  EXPECT_TRUE(healthyZ(0.5));
  EXPECT_FALSE(healthyZ(0.19));
  EXPECT_FALSE(healthyZ(1.01));
  auto v = v0;
  v[7] = std::numeric_limits<double>::infinity();
  t->setState(q0.data(), v.data());
  EXPECT_FALSE(t->isHealthy());  // every state_vector entry must be finite
  v[7] = 1e6;
  t->setState(q0.data(), v.data());
  EXPECT_TRUE(t->isHealthy());  // no magnitude bound

  // Torso thrown above 1.0 terminates (fresh task, see the Hopper test).
  t = Task::make("ant");
  t->resetWithoutNoise(nullptr);
  auto q = q0;
  q[2] = 1.2;
  t->setState(q.data(), v0.data());
  std::vector<double> a(8, 0.0);
  EXPECT_TRUE(t->step(a.data(), nullptr).terminated);
}

TEST(SimTask, TruncatesAtMaxEpisodeSteps) {
  EnvOptions opts;
  opts.max_episode_steps = 7;
  auto t = Task::make("half_cheetah", opts);
  t->reset(0, nullptr);
  std::vector<double> a(6, 0.0);
  for (int s = 1; s <= 7; ++s) {
    const StepInfo info = t->step(a.data(), nullptr);
    EXPECT_EQ(t->episodeStep(), s);
    EXPECT_EQ(info.truncated, s == 7) << "step " << s;
  }
  t->reset(1, nullptr);
  EXPECT_EQ(t->episodeStep(), 0);
  EXPECT_FALSE(t->step(a.data(), nullptr).truncated);
  EXPECT_EQ(Task::make("hopper")->options().max_episode_steps, 1000);
}

TEST(SimTask, SameSeedBitIdenticalDifferentSeedsDiffer) {
  for (const auto& e : expected()) {
    SCOPED_TRACE(e.name);
    auto run = [&](uint64_t seed) {
      auto t = Task::make(e.name);
      t->setTerminateWhenUnhealthy(false);
      std::vector<double> obs(t->obsDim()), all;
      t->reset(seed, obs.data());
      all.insert(all.end(), obs.begin(), obs.end());
      std::mt19937 g(99);  // same actions for every seed
      for (int s = 0; s < 40; ++s) {
        auto a = randomActions(g, t->actDim(), -1, 1);
        const StepInfo info = t->step(a.data(), obs.data());
        all.insert(all.end(), obs.begin(), obs.end());
        all.push_back(info.reward);
      }
      return all;
    };
    const auto a = run(42), b = run(42), c = run(43);
    EXPECT_EQ(a, b);  // bit-identical
    ASSERT_EQ(a.size(), c.size());
    EXPECT_NE(a, c);
    // The reset observation alone already differs between seeds.
    int differing = 0;
    for (int i = 0; i < e.obs; ++i) differing += a[i] != c[i];
    EXPECT_EQ(differing, e.obs);
  }
}

TEST(SimTask, ResetNoiseWithinDocumentedRange) {
  struct N {
    const char* name;
    double scale;
    bool normal_qvel;
  };
  for (const N& n : {N{"hopper", 5e-3, false}, N{"walker2d", 5e-3, false},
                     N{"half_cheetah", 0.1, true}, N{"ant", 0.1, true}}) {
    SCOPED_TRACE(n.name);
    auto t = Task::make(n.name);
    const mjModel* m = t->model();
    std::vector<double> dq, dv;
    double qmax = 0, vmax = 0;
    for (uint64_t seed = 0; seed < 200; ++seed) {
      t->reset(seed, nullptr);
      EXPECT_EQ(t->data()->time, 0.0);
      for (int i = 0; i < m->nq; ++i) {
        if (std::string(n.name) == "ant" && i >= 3 && i < 7) continue;  // quaternion, normalised
        const double d = t->data()->qpos[i] - m->qpos0[i];
        dq.push_back(d);
        qmax = std::max(qmax, std::abs(d));
      }
      for (int i = 0; i < m->nv; ++i) {
        dv.push_back(t->data()->qvel[i]);
        vmax = std::max(vmax, std::abs(t->data()->qvel[i]));
      }
      if (std::string(n.name) == "ant") {
        const double* qq = t->data()->qpos + 3;
        EXPECT_NEAR(qq[0] * qq[0] + qq[1] * qq[1] + qq[2] * qq[2] + qq[3] * qq[3], 1.0, 1e-12);
      }
    }
    EXPECT_LE(qmax, n.scale);
    EXPECT_GT(qmax, 0.9 * n.scale);  // the noise actually spans the range
    auto stddev = [](const std::vector<double>& x) {
      double mu = 0, s2 = 0;
      for (double v : x) mu += v;
      mu /= x.size();
      for (double v : x) s2 += (v - mu) * (v - mu);
      return std::sqrt(s2 / x.size());
    };
    // U(-s, s) has std s/sqrt(3).
    EXPECT_NEAR(stddev(dq), n.scale / std::sqrt(3.0), 0.1 * n.scale);
    if (n.normal_qvel) {
      EXPECT_NEAR(stddev(dv), n.scale, 0.1 * n.scale);
      EXPECT_GT(vmax, n.scale);  // a normal exceeds one sigma
    } else {
      EXPECT_LE(vmax, n.scale);
      EXPECT_NEAR(stddev(dv), n.scale / std::sqrt(3.0), 0.1 * n.scale);
    }
  }
}

TEST(SimTask, HalfCheetahStaysOnTheFloorUnderZeroAction) {
  auto t = Task::make("half_cheetah");
  std::vector<double> obs(t->obsDim()), a(6, 0.0);
  t->reset(7, obs.data());
  const mjModel* m = t->model();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  double min_z = 1e9;
  StepInfo info;
  for (int s = 0; s < 1000; ++s) {
    info = t->step(a.data(), obs.data());
    for (double v : obs) ASSERT_TRUE(std::isfinite(v)) << "step " << s;
    for (int v = 0; v < m->nv; ++v) ASSERT_LT(std::abs(t->data()->qvel[v]), 50.0) << "step " << s;
    for (int g = 0; g < m->ngeom; ++g) {
      if (g == floor) continue;
      // lowest point of a capsule: centre z - |axis_z| * half-length - radius
      const double* R = t->data()->geom_xmat + 9 * g;
      const double zc = t->data()->geom_xpos[3 * g + 2];
      min_z = std::min(min_z, zc - std::abs(R[8]) * m->geom_size[3 * g + 1] - m->geom_size[3 * g]);
    }
    const double torso_z = t->data()->qpos[1] + 0.7;
    ASSERT_GT(torso_z, 0.0) << "step " << s;
    ASSERT_LT(torso_z, 1.0) << "step " << s;
  }
  EXPECT_FALSE(info.terminated);
  EXPECT_TRUE(info.truncated);
  EXPECT_GT(min_z, -0.02);                       // never sinks through the floor
  EXPECT_LT(std::abs(t->data()->qpos[0]), 0.5);  // does not drift away at rest
  EXPECT_GT(t->data()->ncon, 0);                 // it stands on the floor at the end
}

TEST(SimTask, AntTorsoHeightStaysInRangeAtRest) {
  auto t = Task::make("ant");
  std::vector<double> obs(t->obsDim()), a(8, 0.0);
  t->reset(3, obs.data());
  for (int s = 0; s < 1000; ++s) {
    const StepInfo info = t->step(a.data(), obs.data());
    ASSERT_FALSE(info.terminated) << "step " << s;
    ASSERT_GE(obs[0], 0.2);
    ASSERT_LE(obs[0], 1.0);
    EXPECT_DOUBLE_EQ(info.healthy_reward, 1.0);
  }
  EXPECT_NEAR(obs[0], 0.3725, 0.02);  // settles on its legs
}

TEST(SimTask, CloneSharesModelAndContinuesIdentically) {
  auto t = Task::make("hopper");
  t->reset(5, nullptr);
  std::vector<double> a = {0.3, -0.2, 0.1};
  t->step(a.data(), nullptr);
  auto c = t->clone();
  EXPECT_EQ(c->model(), t->model());
  EXPECT_NE(c->data(), t->data());
  EXPECT_EQ(c->episodeStep(), 1);
  const StepInfo i1 = t->step(a.data(), nullptr);
  const StepInfo i2 = c->step(a.data(), nullptr);
  EXPECT_EQ(i1.reward, i2.reward);
  EXPECT_EQ(qposOf(*t), qposOf(*c));
}

TEST(SimTask, BaseTravelStatesAreTheBasesHorizontalVelocity) {
  // planar tasks: the observed velocity of the horizontal slide rootx; Ant: its free base's vx, vy
  for (const std::string task : {"half_cheetah", "hopper", "walker2d"}) {
    auto t = Task::make(task);
    ASSERT_EQ(t->baseTravelStates().size(), 1u) << task;
    EXPECT_EQ(t->stateNames()[static_cast<std::size_t>(t->baseTravelStates()[0])], "rootx_vel") << task;
  }
  auto ant = Task::make("ant");
  ASSERT_EQ(ant->baseTravelStates().size(), 2u);
  EXPECT_EQ(ant->stateNames()[static_cast<std::size_t>(ant->baseTravelStates()[0])], "torso_vx");
  EXPECT_EQ(ant->stateNames()[static_cast<std::size_t>(ant->baseTravelStates()[1])], "torso_vy");
}
