/// @file test_vec_env.cpp
/// @brief VecEnv equals sequential Tasks with the same seeds; shape and NaN errors.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "treward/sim/vec_env.h"

using treward::RowMatrixXd;
using treward::sim::StepInfo;
using treward::sim::Task;
using treward::sim::VecEnv;

namespace {

void compareWithSequential(const std::string& task, int n, int threads, int steps) {
  SCOPED_TRACE(task + " n=" + std::to_string(n) + " threads=" + std::to_string(threads));
  VecEnv vec(task, n, {}, threads);
  ASSERT_EQ(vec.size(), n);
  EXPECT_EQ(vec.threads(), std::min(threads, n));
  std::vector<std::unique_ptr<Task>> seq;
  for (int i = 0; i < n; ++i) seq.push_back(Task::make(task));
  const int od = vec.obsDim(), ad = vec.actDim();
  ASSERT_EQ(od, seq[0]->obsDim());

  RowMatrixXd vobs, sobs(n, od);
  std::vector<uint64_t> seeds(n);
  for (int i = 0; i < n; ++i) seeds[i] = 1000 + i;
  vec.resetAll(seeds, vobs);
  for (int i = 0; i < n; ++i) seq[i]->reset(seeds[i], sobs.row(i).data());
  ASSERT_TRUE(vobs == sobs);

  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-1, 1);
  RowMatrixXd act(n, ad);
  std::vector<StepInfo> vinfo;
  uint64_t next_seed = 5000;
  for (int s = 0; s < steps; ++s) {
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < ad; ++a) act(i, a) = u(g);
    vec.step(act, vobs, vinfo);
    ASSERT_EQ(vinfo.size(), static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const StepInfo si = seq[i]->step(act.row(i).data(), sobs.row(i).data());
      ASSERT_EQ(si.reward, vinfo[i].reward) << "step " << s << " env " << i;
      ASSERT_EQ(si.terminated, vinfo[i].terminated);
      ASSERT_EQ(si.truncated, vinfo[i].truncated);
      if (si.terminated || si.truncated) {  // no auto-reset: the caller resets
        vec.reset(i, next_seed, vobs.row(i).data());
        seq[i]->reset(next_seed, sobs.row(i).data());
        ++next_seed;
      }
    }
    ASSERT_TRUE(vobs == sobs) << "step " << s;
  }
}

}  // namespace

TEST(SimVecEnv, MatchesSequentialTasks) {
  compareWithSequential("hopper", 4, 2, 300);  // hopper falls: exercises the resets
  compareWithSequential("ant", 4, 2, 60);
  compareWithSequential("half_cheetah", 3, 2, 60);  // uneven split
  compareWithSequential("walker2d", 2, 1, 60);      // inline (single thread)
}

TEST(SimVecEnv, CopiesAreIndependent) {
  VecEnv vec("half_cheetah", 2, {}, 2);
  RowMatrixXd obs;
  vec.resetAll({7, 7}, obs);
  ASSERT_TRUE(obs.row(0) == obs.row(1));
  RowMatrixXd act = RowMatrixXd::Zero(2, vec.actDim());
  act(1, 0) = 1.0;  // only copy 1 moves
  std::vector<StepInfo> info;
  for (int s = 0; s < 5; ++s) vec.step(act, obs, info);
  EXPECT_FALSE(obs.row(0) == obs.row(1));
  EXPECT_NE(vec.env(0).data(), vec.env(1).data());
  EXPECT_EQ(vec.env(0).model(), vec.env(1).model());  // shared compiled model
}

TEST(SimVecEnv, BadInputsThrowWithoutStepping) {
  EXPECT_THROW(VecEnv("hopper", 0), std::invalid_argument);
  EXPECT_THROW(VecEnv("nope", 2), std::invalid_argument);
  VecEnv vec("hopper", 3, {}, 2);
  RowMatrixXd obs;
  vec.resetAll({1, 2, 3}, obs);
  std::vector<StepInfo> info;
  RowMatrixXd wrong = RowMatrixXd::Zero(3, 2);
  EXPECT_THROW(vec.step(wrong, obs, info), std::invalid_argument);
  RowMatrixXd act = RowMatrixXd::Zero(3, 3);
  act(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    vec.step(act, obs, info);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(2, 1)"), std::string::npos) << e.what();
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(vec.env(i).episodeStep(), 0);
  EXPECT_THROW(vec.env(3), std::out_of_range);
  EXPECT_THROW(vec.resetAll({1}, obs), std::invalid_argument);
}
