// Tests of learn::collectRollouts: seeded rollouts, independent of the number of environments.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include "treward/core/feature_expectations.h"
#include "treward/io/files.h"
#include "treward/learn/irl.h"
#include "treward/learn/learning_job.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_dir.h"
#include "treward/learn/sac_trainer.h"

#include "learn_test_util.h"

using namespace treward;
using namespace treward::learn_test;

TEST(Rollouts, SeededAndIndependentOfEnvCount) {
  sim::EnvOptions o;
  o.max_episode_steps = 30;
  sim::VecEnv one("half_cheetah", 1, o, 1), three("half_cheetah", 3, o, 1);
  const learn::BatchPolicy zero = [](const Eigen::Ref<const RowMatrixXd>& obs, RowMatrixXd& a) {
    a = RowMatrixXd::Constant(obs.rows(), 6, 0.3);
  };
  const auto a = learn::collectRollouts(one, zero, 4, 77);
  const auto b = learn::collectRollouts(three, zero, 4, 77);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  for (int e = 0; e < 4; ++e) {
    EXPECT_EQ(a[e].length, 30);
    EXPECT_EQ(a[e].states, b[e].states);
    EXPECT_EQ(a[e].return_gt, b[e].return_gt);
  }
  EXPECT_NE(a[0].states, a[1].states);
}
