// Tests of the fixed-reward training run behind `treward train-policy` (and the pieces
// train-expert shares): learning-curve CSV, training to marks, the output directory.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "treward/io/files.h"
#include "treward/learn/policy_training.h"
#include "treward/rl/policy.h"

using namespace treward;

namespace {

std::string tempDir(const std::string& name) {
  return ::testing::TempDir() + "treward_policy_training_" + name + "_" + std::to_string(::getpid());
}

// 2-term reward on HalfCheetah's 17-dim state: 1.0 * rootx_vel - 0.3 * rooty^2.
std::shared_ptr<const core::RewardModel> cheetahReward() {
  Eigen::VectorXd w(2);
  w << 1.0, -0.3;
  return std::make_shared<const core::RewardModel>(
      "half_cheetah", std::vector<std::string>{}, core::Normalizer::identity(17),
      std::vector<core::Monomial>{core::Monomial::fromFactors({8}), core::Monomial::fromFactors({1, 1})},
      w);
}

learn::TrainConfig tinyTrain() {
  learn::TrainConfig t;
  t.task = "half_cheetah";
  t.num_envs = 1;
  t.learning_starts = 100;
  t.updates_per_transition = 0.25;
  t.buffer_capacity = 1000;
  t.max_episode_steps = 50;  // 300 steps = 6 finished episodes
  t.sac.hidden = {16, 16};
  t.sac.batch_size = 32;
  t.seed = 3;
  return t;
}

struct CurveRow {
  long env_steps;
  int episode, length;
  double return_gt, return_learned;
  int terminated;
};

std::vector<CurveRow> readCurve(const std::string& path, std::string* header) {
  std::istringstream in(io::readFile(path));
  std::string line;
  std::getline(in, line);
  *header = line;
  std::vector<CurveRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    EXPECT_EQ(f.size(), 6u) << line;
    if (f.size() != 6) continue;
    rows.push_back({std::stol(f[0]), std::stoi(f[1]), std::stoi(f[2]), std::stod(f[3]),
                    std::stod(f[4]), std::stoi(f[5])});
  }
  return rows;
}

}  // namespace

TEST(PolicyTraining, LearningCurveCsv) {
  std::vector<learn::EpisodeRecord> eps = {{50, 50, 1.5, -2.25, false}, {80, 30, 7.0, 0.5, true}};
  EXPECT_EQ(learn::learningCurveCsv(eps, false),
            "env_steps,episode,length,return_gt,terminated\n50,0,50,1.5,0\n80,1,30,7,1\n");
  EXPECT_EQ(learn::learningCurveCsv(eps, true),
            "env_steps,episode,length,return_gt,return_learned,terminated\n"
            "50,0,50,1.5,-2.25,0\n80,1,30,7,0.5,1\n");
  EXPECT_EQ(learn::learningCurveCsv({}, true),
            "env_steps,episode,length,return_gt,return_learned,terminated\n");
}

TEST(PolicyTraining, TrainToMarksStopsAtEachMarkOnce) {
  learn::TrainConfig t = tinyTrain();
  t.learning_starts = 1000;  // random actions only: the marks are what is tested
  learn::SacTrainer trainer(t);
  std::vector<long> seen, at;
  learn::trainToMarks(trainer, 120, {80, 40, 40, 0, -5, 120, 500}, [&](long m) {
    seen.push_back(m);
    at.push_back(trainer.envSteps());
  });
  EXPECT_EQ(seen, (std::vector<long>{40, 80, 120}));
  EXPECT_EQ(at, seen);  // one env: every chunk lands exactly on its mark
  EXPECT_EQ(trainer.envSteps(), 120);
}

TEST(PolicyTraining, TinyRunWritesPolicyCurveAndSummary) {
  learn::PolicyTrainingOptions o;
  o.train = tinyTrain();
  o.steps = 300;
  o.out_dir = tempDir("model");
  o.reward = cheetahReward();
  o.reward_source = "in-memory test reward";
  o.profile_source = "tinyTrain()";
  o.save_every = 100;
  o.eval_episodes = 1;
  std::vector<long> progress_steps;
  std::vector<std::string> log;
  const learn::PolicyTrainingSummary s = learn::trainPolicy(
      o, [&](const learn::TrainProgress& p) { progress_steps.push_back(p.env_steps); },
      [&](const std::string& m) { log.push_back(m); });
  EXPECT_EQ(s.env_steps, 300);
  EXPECT_EQ(s.episodes, 6);
  EXPECT_GT(s.updates, 0);
  ASSERT_FALSE(progress_steps.empty());
  EXPECT_EQ(progress_steps.back(), 300);
  ASSERT_FALSE(log.empty());

  // policy.bin: a readable policy file for the task
  const rl::Policy pol = rl::Policy::load(o.out_dir + "/policy.bin");
  EXPECT_EQ(pol.obsDim(), 17);
  EXPECT_EQ(pol.actDim(), 6);

  // learning curve: one row per finished episode, consistent with the run
  std::string header;
  const std::vector<CurveRow> rows = readCurve(o.out_dir + "/learning_curve.csv", &header);
  EXPECT_EQ(header, "env_steps,episode,length,return_gt,return_learned,terminated");
  ASSERT_EQ(rows.size(), 6u);
  long prev = 0, total_len = 0;
  double last10_gt = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].episode, static_cast<int>(i));
    EXPECT_GT(rows[i].env_steps, prev);
    prev = rows[i].env_steps;
    total_len += rows[i].length;
    EXPECT_EQ(rows[i].env_steps, total_len);  // one env: the steps are the episodes' lengths
    EXPECT_EQ(rows[i].length, 50);
    EXPECT_EQ(rows[i].terminated, 0);  // HalfCheetah never terminates
    EXPECT_TRUE(std::isfinite(rows[i].return_gt));
    EXPECT_TRUE(std::isfinite(rows[i].return_learned));
    last10_gt += rows[i].return_gt / 6;
  }
  EXPECT_NE(rows[0].return_learned, rows[0].return_gt);  // a different reward than the task's
  EXPECT_NEAR(s.recent_return_gt, last10_gt, 1e-6 * (1 + std::abs(last10_gt)));

  // train_policy.yaml: settings and the final summary
  const YAML::Node y = YAML::LoadFile(o.out_dir + "/train_policy.yaml");
  EXPECT_EQ(y["task"].as<std::string>(), "half_cheetah");
  EXPECT_EQ(y["reward"].as<std::string>(), "model");
  EXPECT_EQ(y["reward_expression"].as<std::string>(), o.reward->expression(6));
  EXPECT_EQ(y["steps"].as<long>(), 300);
  EXPECT_EQ(y["seed"].as<uint64_t>(), 3u);
  EXPECT_TRUE(y["finished"].as<bool>());
  EXPECT_EQ(y["sac"]["batch_size"].as<int>(), 32);
  EXPECT_EQ(y["summary"]["env_steps"].as<long>(), 300);
  EXPECT_EQ(y["summary"]["episodes"].as<int>(), 6);
  EXPECT_EQ(y["summary"]["eval_episodes"].as<int>(), 1);
  EXPECT_NEAR(y["summary"]["eval_return_mean"].as<double>(), s.evaluation.mean,
              1e-8 * (1 + std::abs(s.evaluation.mean)));  // written with 10 digits
  ASSERT_EQ(s.evaluation.returns.size(), 1u);
  EXPECT_TRUE(std::isfinite(s.evaluation.mean));
  std::filesystem::remove_all(o.out_dir);
}

TEST(PolicyTraining, GroundTruthRunHasNoLearnedReturn) {
  learn::PolicyTrainingOptions o;
  o.train = tinyTrain();
  o.steps = 150;
  o.out_dir = tempDir("gt");
  o.eval_episodes = 0;
  o.save_every = 0;
  const learn::PolicyTrainingSummary s = learn::trainPolicy(o);
  EXPECT_EQ(s.episodes, 3);
  EXPECT_TRUE(std::isnan(s.recent_return_learned));
  EXPECT_TRUE(s.evaluation.returns.empty());
  std::string header;
  const std::vector<CurveRow> rows = readCurve(o.out_dir + "/learning_curve.csv", &header);
  ASSERT_EQ(rows.size(), 3u);
  for (const CurveRow& r : rows) {
    EXPECT_TRUE(std::isnan(r.return_learned));
    EXPECT_TRUE(std::isfinite(r.return_gt));
  }
  const YAML::Node y = YAML::LoadFile(o.out_dir + "/train_policy.yaml");
  EXPECT_EQ(y["reward"].as<std::string>(), "ground_truth");
  EXPECT_FALSE(y["reward_expression"]);
  EXPECT_FALSE(y["summary"]["eval_return_mean"]);
  EXPECT_NO_THROW(rl::Policy::load(o.out_dir + "/policy.bin"));
  std::filesystem::remove_all(o.out_dir);
}

TEST(PolicyTraining, BadOptionsAreRejected) {
  learn::PolicyTrainingOptions o;
  o.train = tinyTrain();
  o.out_dir = tempDir("bad");
  o.steps = 0;
  EXPECT_THROW(learn::trainPolicy(o), std::invalid_argument);
  o.steps = 10;
  o.out_dir.clear();
  EXPECT_THROW(learn::trainPolicy(o), std::invalid_argument);
  o.out_dir = tempDir("bad");
  o.reward = std::make_shared<const core::RewardModel>(
      "hopper", std::vector<std::string>{}, core::Normalizer::identity(11),
      std::vector<core::Monomial>{core::Monomial::fromFactors({5})}, Eigen::VectorXd::Ones(1));
  EXPECT_THROW(learn::trainPolicy(o), std::invalid_argument);  // 11 dims on a 17-dim task
  std::filesystem::remove_all(o.out_dir);
}
