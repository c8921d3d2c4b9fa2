// Tests of learn::SacTrainer: relabelled replay, the incremental replay-buffer checkpoint, reward scale, expert-state resets, agent resets, absorbing termination.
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

TEST(SacTrainer, RelabelledRewardsFollowTheta) {
  learn::TrainConfig tc = tinyConfig().train;
  tc.learning_starts = 1000000;  // random actions only: this test is about the buffer
  auto model = std::make_shared<core::RewardModel>(cheetahModel());
  learn::SacTrainer tr(tc, model);
  tr.train(60);
  const auto& buf = tr.buffer();
  ASSERT_EQ(buf.size(), 60u);
  Eigen::VectorXd theta(3);
  theta << -1.0, 2.0, 0.5;
  tr.setRewardWeights(theta);
  for (std::size_t i = 0; i < buf.size(); ++i) {
    const float* phi = buf.phiAt(i);
    // phi stored is phi(z(next_obs)): recompute from the stored next observation.
    std::vector<double> s(buf.nextObsAt(i), buf.nextObsAt(i) + 17);
    std::vector<double> ref(3);
    model->featuresOf(s.data(), ref.data());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(phi[k], ref[k], 1e-4 * (1 + std::abs(ref[k])));
    const double expect = theta[0] * phi[0] + theta[1] * phi[1] + theta[2] * phi[2];
    EXPECT_NEAR(buf.rewardAt(i), expect, 1e-4 * (1 + std::abs(expect)));
  }
}

namespace {
std::vector<std::string> bufferFilesIn(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".buffer.") != std::string::npos) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}
void expectSameTransitions(const rl::ReplayBuffer& a, const rl::ReplayBuffer& b) {
  ASSERT_EQ(a.added(), b.added());
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.featureDim(), b.featureDim());
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::size_t i = a.slotOfAge(k);
    ASSERT_EQ(i, b.slotOfAge(k));
    for (int j = 0; j < a.obsDim(); ++j) ASSERT_EQ(a.nextObsAt(i)[j], b.nextObsAt(i)[j]) << "slot " << i;
    for (int j = 0; j < a.actDim(); ++j) ASSERT_EQ(a.actAt(i)[j], b.actAt(i)[j]) << "slot " << i;
    for (int j = 0; j < a.featureDim(); ++j) ASSERT_EQ(a.phiAt(i)[j], b.phiAt(i)[j]) << "slot " << i;
    ASSERT_EQ(a.storedRewardAt(i), b.storedRewardAt(i));
    ASSERT_EQ(a.rewardAt(i), b.rewardAt(i));
  }
}
}  // namespace

// Issue 37: the checkpoint writes the replay buffer incrementally. The first save writes it
// whole, later ones only what was added since; a resume reads the files the trainer file lists
// and has the same buffer; appended reward terms (induction) and a wrapped ring make the next
// save whole again; files no checkpoint names are removed once asked.
TEST(SacTrainer, CheckpointWritesTheReplayBufferIncrementally) {
  const std::string dir = tempDir("incremental_buffer");
  learn::TrainConfig tc = tinyConfig().train;
  tc.buffer_capacity = 1000;
  auto model = std::make_shared<core::RewardModel>(cheetahModel());
  learn::SacTrainer a(tc, model);
  a.train(300);
  a.saveCheckpoint(dir + "/t1", true);
  a.removeUnlistedBufferFiles();
  EXPECT_EQ(bufferFilesIn(dir), std::vector<std::string>{"t1.buffer.whole.300"});
  a.train(200);
  a.saveCheckpoint(dir + "/t2", true);
  a.removeUnlistedBufferFiles();  // t2 still needs t1's whole state
  EXPECT_EQ(bufferFilesIn(dir), (std::vector<std::string>{"t1.buffer.whole.300", "t2.buffer.300-500"}));
  EXPECT_LT(std::filesystem::file_size(dir + "/t2.buffer.300-500"),
            std::filesystem::file_size(dir + "/t1.buffer.whole.300"));
  {
    learn::SacTrainer b(tc, model);
    b.loadCheckpoint(dir + "/t2", true);
    expectSameTransitions(a.buffer(), b.buffer());
    EXPECT_EQ(b.envSteps(), a.envSteps());
    // the resumed trainer goes on appending chunks to the same files
    b.train(100);
    b.saveCheckpoint(dir + "/t3", true);
    b.removeUnlistedBufferFiles();
    EXPECT_EQ(bufferFilesIn(dir),
              (std::vector<std::string>{"t1.buffer.whole.300", "t2.buffer.300-500", "t3.buffer.500-600"}));
    learn::SacTrainer c(tc, model);
    c.loadCheckpoint(dir + "/t3", true);
    expectSameTransitions(b.buffer(), c.buffer());
  }
  // a reward term appended (feature induction): the stored features change, so a whole state
  core::RewardModel wider = cheetahModel();
  std::vector<core::Monomial> mono = wider.monomials();
  mono.push_back(core::Monomial::fromFactors({2}));
  Eigen::VectorXd w(4);
  w << wider.weights(), 0.5;
  auto model4 = std::make_shared<core::RewardModel>(
      core::RewardModel("half_cheetah", {}, wider.normalizer(), mono, w));
  a.setRewardModel(model4);
  a.saveCheckpoint(dir + "/t4", true);
  a.removeUnlistedBufferFiles();
  EXPECT_EQ(bufferFilesIn(dir), std::vector<std::string>{"t4.buffer.whole.500"});
  learn::SacTrainer d(tc, model4);
  d.loadCheckpoint(dir + "/t4", true);
  expectSameTransitions(a.buffer(), d.buffer());
  // past the capacity since the whole state: whole again (chunks would outgrow the buffer)
  a.train(1100);
  a.saveCheckpoint(dir + "/t5", true);
  a.removeUnlistedBufferFiles();
  EXPECT_EQ(bufferFilesIn(dir), std::vector<std::string>{"t5.buffer.whole.1600"});
  // without the buffer: no buffer file, and a resume that wants one says so
  a.saveCheckpoint(dir + "/t6", false);
  a.removeUnlistedBufferFiles();
  EXPECT_TRUE(bufferFilesIn(dir).empty());
  learn::SacTrainer e(tc, model4);
  try {
    e.loadCheckpoint(dir + "/t6", true);
    FAIL() << "a checkpoint without a buffer was loaded as one with it";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("lists no replay-buffer files"), std::string::npos) << err.what();
  }
  // a missing chunk is named
  a.saveCheckpoint(dir + "/t7", true);
  a.train(50);
  a.saveCheckpoint(dir + "/t8", true);
  std::filesystem::remove(dir + "/t8.buffer.1600-1650");
  learn::SacTrainer f(tc, model4);
  try {
    f.loadCheckpoint(dir + "/t8", true);
    FAIL() << "a checkpoint with a missing chunk was loaded";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("t8.buffer.1600-1650"), std::string::npos) << err.what();
  }
  // a path without a folder: the files go beside it, in the working directory
  const auto cwd = std::filesystem::current_path();
  std::filesystem::create_directories(dir + "/rel");
  std::filesystem::current_path(dir + "/rel");
  a.saveCheckpoint("t9", true);
  learn::SacTrainer g(tc, model4);
  g.loadCheckpoint("t9", true);
  std::filesystem::current_path(cwd);
  EXPECT_EQ(bufferFilesIn(dir + "/rel"), std::vector<std::string>{"t9.buffer.whole.1650"});
  expectSameTransitions(a.buffer(), g.buffer());
  std::filesystem::remove_all(dir);
}

// sac.reward_normalization: SAC trains on scale * theta . phi; the episodes' return_train stays in
// the learned reward's units, and the stored rewards follow the scale like the relabelled ones.
TEST(SacTrainer, RewardScaleMultipliesWhatSacTrainsOnAndNotTheLearnedReturn) {
  learn::TrainConfig tc = tinyConfig().train;
  tc.learning_starts = 1000000;  // random actions only
  tc.max_episode_steps = 20;
  auto model = std::make_shared<core::RewardModel>(cheetahModel());
  learn::SacTrainer plain(tc, model), scaled(tc, model);
  scaled.setRewardWeights(model->weights(), 4.0);
  EXPECT_DOUBLE_EQ(scaled.rewardScale(), 4.0);
  plain.train(60);
  scaled.train(60);
  ASSERT_EQ(plain.buffer().size(), scaled.buffer().size());
  for (std::size_t i = 0; i < plain.buffer().size(); ++i) {
    EXPECT_NEAR(scaled.buffer().rewardAt(i), 4.0 * plain.buffer().rewardAt(i), 1e-4 * (1 + std::abs(plain.buffer().rewardAt(i))));
    EXPECT_NEAR(scaled.buffer().storedRewardAt(i), 4.0 * plain.buffer().storedRewardAt(i),
                1e-4 * (1 + std::abs(plain.buffer().storedRewardAt(i))));
  }
  ASSERT_FALSE(plain.episodes().empty());
  ASSERT_EQ(plain.episodes().size(), scaled.episodes().size());
  for (std::size_t e = 0; e < plain.episodes().size(); ++e)
    EXPECT_NEAR(scaled.episodes()[e].return_train, plain.episodes()[e].return_train,
                1e-9 * (1 + std::abs(plain.episodes()[e].return_train)));
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(scaled.setRewardWeights(model->weights(), bad), std::invalid_argument) << bad;
  EXPECT_DOUBLE_EQ(scaled.rewardScale(), 4.0);  // a refused scale changes nothing
}

TEST(SacTrainer, ExpertStateResetsStartEpisodesAtExpertStates) {
  learn::TrainConfig tc = tinyConfig().train;
  tc.learning_starts = 1000000;  // random actions
  tc.max_episode_steps = 5;      // many resets
  learn::SacTrainer tr(tc, std::make_shared<core::RewardModel>(cheetahModel()));
  RowMatrixXd expert(2, 17);
  for (int j = 0; j < 17; ++j) {
    expert(0, j) = 0.01 * (j + 1);
    expert(1, j) = -0.02 * (j + 1);
  }
  expert(0, 8) = 5.5;  // running fast
  expert(1, 8) = 6.0;
  EXPECT_THROW(tr.setResetStates(RowMatrixXd(2, 5), 1.0), std::invalid_argument);
  EXPECT_THROW(tr.setResetStates(expert, 1.5), std::invalid_argument);
  tr.setResetStates(expert, 1.0);
  tr.train(2 * 5 * 4);  // 2 envs, 4 episodes each: every episode after the first starts at an expert state
  const auto& buf = tr.buffer();
  int starts = 0;
  for (std::size_t i = 0; i < buf.size(); ++i) {
    if ((i / 2) % 5 != 0 || i < 10) continue;  // first transition of each later episode (2 envs interleaved)
    const float* o = buf.obsAt(i);
    const bool is0 = std::abs(o[8] - 5.5f) < 1e-5f, is1 = std::abs(o[8] - 6.0f) < 1e-5f;
    EXPECT_TRUE(is0 || is1) << "transition " << i << " starts at rootx_vel " << o[8];
    for (int j = 0; j < 17; ++j) {
      if (j != 8) {
        EXPECT_NEAR(o[j], is0 ? expert(0, j) : expert(1, j), 1e-5) << i << "," << j;
      }
    }
    ++starts;
  }
  EXPECT_EQ(starts, 6);
  // probability 0: the task's own resets again (rootx_vel near 0 at the start); the episode in
  // progress already started from an expert state, the next one does not
  tr.setResetStates(expert, 0.0);
  tr.train(2 * 5 * 2);
  EXPECT_LT(std::abs(buf.obsAt(buf.size() - 10)[8]), 1.0f);
}

TEST(SacTrainer, ResetAgentKeepsTheBufferAndChangesTheActor) {
  learn::TrainConfig tc = tinyConfig().train;
  tc.learning_starts = 50;
  learn::SacTrainer tr(tc, std::make_shared<core::RewardModel>(cheetahModel()));
  tr.train(200);
  const std::size_t n = tr.buffer().size();
  RowMatrixXd obs = RowMatrixXd::Constant(1, 17, 0.1), a0, a1;
  tr.act(obs, a0);
  tr.resetAgent(12345, 10);
  tr.act(obs, a1);
  EXPECT_EQ(tr.buffer().size(), n);
  EXPECT_EQ(tr.envSteps(), 200);
  EXPECT_GT((a0 - a1).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(tr.sac().updates(), 10);
  tr.train(50);  // and training goes on
  EXPECT_EQ(tr.buffer().size(), n + 50);
}

TEST(SacTrainer, AbsorbingTerminationScalesTheTerminalReward) {
  // Hopper under random actions falls within ~20-50 steps: many terminal transitions.
  std::vector<core::Monomial> m = {core::Monomial::fromFactors({0}), core::Monomial::fromFactors({5})};
  Eigen::VectorXd w(2);
  w << -1.0, 0.5;
  auto model = std::make_shared<core::RewardModel>("hopper", std::vector<std::string>{},
                                                   core::Normalizer::identity(11), m, w);
  learn::TrainConfig tc = tinyConfig().train;
  tc.task = "hopper";
  tc.learning_starts = 1000000;  // random actions: this test is about the buffer
  tc.terminate_when_unhealthy = true;
  tc.absorbing_termination = true;
  learn::SacTrainer tr(tc, model);
  tr.train(400);
  const auto& buf = tr.buffer();
  const double scale = 1.0 / (1.0 - tc.sac.gamma);
  int terminal = 0;
  for (std::size_t i = 0; i < buf.size(); ++i) {
    std::vector<double> s(buf.nextObsAt(i), buf.nextObsAt(i) + 11), ref(2);
    model->featuresOf(s.data(), ref.data());
    const double f = buf.terminalAt(i) ? scale : 1.0;
    terminal += buf.terminalAt(i);
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(buf.phiAt(i)[k], f * ref[k], 1e-4 * (1 + std::abs(f * ref[k]))) << i;
    const double r = w.dot(Eigen::Vector2d(f * ref[0], f * ref[1]));
    EXPECT_NEAR(buf.rewardAt(i), r, 1e-3 * (1 + std::abs(r))) << i;
  }
  EXPECT_GT(terminal, 2);  // the property is exercised
  // Off (the default): terminal transitions keep the plain reward.
  tc.absorbing_termination = false;
  learn::SacTrainer plain(tc, model);
  plain.train(400);
  int checked = 0;
  for (std::size_t i = 0; i < plain.buffer().size(); ++i) {
    if (!plain.buffer().terminalAt(i)) continue;
    std::vector<double> s(plain.buffer().nextObsAt(i), plain.buffer().nextObsAt(i) + 11), ref(2);
    model->featuresOf(s.data(), ref.data());
    EXPECT_NEAR(plain.buffer().phiAt(i)[0], ref[0], 1e-4 * (1 + std::abs(ref[0])));
    ++checked;
  }
  EXPECT_GT(checked, 2);
}
