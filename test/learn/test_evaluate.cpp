// Tests of learn::evaluatePolicy on a tiny setup: a 2-term reward, an untrained policy saved to
// a temporary file, short episodes. Checks that the fields are finite and consistent.
#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "treward/io/files.h"
#include "treward/learn/evaluate.h"
#include "treward/rl/sac.h"

using namespace treward;

namespace {

std::string tempPolicy(const std::string& name, uint64_t seed) {
  const std::string d = ::testing::TempDir() + "treward_eval_" + std::to_string(::getpid());
  io::makeDirectories(d);
  rl::SacConfig c;
  c.obs_dim = 17;  // HalfCheetah
  c.act_dim = 6;
  c.hidden = {16, 16};
  c.seed = seed;
  rl::Sac sac(c);
  const std::string path = d + "/" + name;
  sac.savePolicy(path);
  return path;
}

// R = 0.5 * rootx_vel - 0.2 * rootz_vel^2 on HalfCheetah's state, with a non-trivial normalizer.
core::RewardModel twoTermModel() {
  std::vector<core::Monomial> m = {core::Monomial::fromFactors({8}), core::Monomial::fromFactors({9, 9})};
  Eigen::VectorXd w(2);
  w << 0.5, -0.2;
  Eigen::VectorXd off = Eigen::VectorXd::Constant(17, 0.1), sc = Eigen::VectorXd::Constant(17, 2.0);
  return core::RewardModel("half_cheetah", {}, core::Normalizer(off, sc), m, w);
}

learn::EvaluationConfig tinyConfig() {
  learn::EvaluationConfig c;
  c.task = "half_cheetah";
  c.episodes = 2;
  c.seeds = 2;
  c.correlation_trajectories = 9;
  c.wasserstein_states = 40;
  c.max_episode_steps = 30;
  c.num_envs = 2;
  return c;
}

learn::EvaluationInputs tinyInputs(const std::string& policy) {
  learn::EvaluationInputs in;
  in.reward = learn::TrajectoryReward::of(twoTermModel());
  in.policy_file = policy;
  for (int i = 0; i < 4; ++i) in.expert.push_back(StateTrajectory::Random(25 + i, 17));
  in.expert_returns = {100.0, std::nan(""), 140.0, 120.0};  // one unknown
  in.non_expert = {StateTrajectory::Random(20, 17), StateTrajectory::Random(22, 17)};
  in.non_expert_returns = {-5.0, 7.0};
  return in;
}

}  // namespace

TEST(Evaluate, TinySetupFieldsAreConsistent) {
  const learn::EvaluationConfig cfg = tinyConfig();
  const learn::EvaluationInputs in = tinyInputs(tempPolicy("learner.bin", 1));
  const learn::EvaluationResult r = learn::evaluatePolicy(cfg, in);

  EXPECT_EQ(r.reward_parameters, 2);
  EXPECT_EQ(r.reward_parameters, twoTermModel().numTerms());
  // Returns: per seed and pooled.
  ASSERT_EQ(r.learner.per_seed.size(), 2u);
  std::vector<double> all;
  double vx = 0;
  for (const auto& s : r.learner.per_seed) {
    ASSERT_EQ(s.stats.episodes, 2);
    ASSERT_EQ(s.stats.returns.size(), 2u);
    EXPECT_NEAR(s.stats.mean, (s.stats.returns[0] + s.stats.returns[1]) / 2, 1e-9);
    EXPECT_NEAR(s.stats.std, std::abs(s.stats.returns[0] - s.stats.returns[1]) / 2, 1e-9);
    for (int l : s.stats.lengths) EXPECT_EQ(l, 30);  // HalfCheetah never terminates
    all.insert(all.end(), s.stats.returns.begin(), s.stats.returns.end());
    for (double v : s.stats.x_velocities) vx += v / 4;
  }
  EXPECT_EQ(r.learner.pooled.episodes, 4);
  EXPECT_NEAR(r.learner.pooled.mean, std::accumulate(all.begin(), all.end(), 0.0) / 4, 1e-9);
  EXPECT_NEAR(r.learner.pooled.mean_x_velocity, vx, 1e-12);
  EXPECT_TRUE(std::isfinite(r.learner.pooled.std));
  EXPECT_NE(r.learner.per_seed[0].stats.returns[0], r.learner.per_seed[1].stats.returns[0]);  // other initial states
  // Expert reference: the known demo returns (NaN skipped).
  EXPECT_TRUE(r.has_expert_demo_returns);
  EXPECT_FALSE(r.has_expert_policy);
  EXPECT_EQ(r.expert_reference, "expert_demos");
  EXPECT_EQ(r.expert_demos.episodes, 3);
  EXPECT_DOUBLE_EQ(r.expert_return, 120.0);
  EXPECT_NEAR(r.return_ratio, r.learner.pooled.mean / 120.0, 1e-12);
  // Correlation: 3 expert demos, 2 non-expert demos (all there are), 4 learner rollouts.
  ASSERT_EQ(r.correlation_samples.size(), 9u);
  ASSERT_EQ(r.correlation_mix.size(), 3u);
  EXPECT_EQ(r.correlation_mix[0].source, "expert_demos");
  EXPECT_EQ(r.correlation_mix[0].trajectories, 3);
  EXPECT_EQ(r.correlation_mix[1].source, "non_expert_demos");
  EXPECT_EQ(r.correlation_mix[1].trajectories, 2);
  EXPECT_EQ(r.correlation_mix[2].source, "learner_rollouts");
  EXPECT_EQ(r.correlation_mix[2].trajectories, 4);
  // Demo samples: the given return, and the learned return = sum of R over the states.
  EXPECT_DOUBLE_EQ(r.correlation_samples[1].ground_truth_return, 140.0);
  EXPECT_NEAR(r.correlation_samples[1].learned_return, twoTermModel().evaluateBatch(in.expert[2]).sum(), 1e-9);
  EXPECT_NEAR(r.correlation_samples[3].learned_return, twoTermModel().evaluateBatch(in.non_expert[0]).sum(), 1e-9);
  Eigen::VectorXd gt(9), lr(9);
  for (int i = 0; i < 9; ++i) {
    EXPECT_TRUE(std::isfinite(r.correlation_samples[i].learned_return));
    gt[i] = r.correlation_samples[i].ground_truth_return;
    lr[i] = r.correlation_samples[i].learned_return;
  }
  ASSERT_TRUE(std::isfinite(r.pearson)) << r.pearson_note;
  EXPECT_GE(r.pearson, -1.0);
  EXPECT_LE(r.pearson, 1.0);
  const Eigen::ArrayXd dg = gt.array() - gt.mean(), dl = lr.array() - lr.mean();
  EXPECT_NEAR(r.pearson, (dg * dl).sum() / std::sqrt(dg.square().sum() * dl.square().sum()), 1e-12);
  // Without the learner's rollouts: the first 5 samples (3 expert + 2 non-expert demos).
  const Eigen::ArrayXd g5 = gt.head(5).array() - gt.head(5).mean(), l5 = lr.head(5).array() - lr.head(5).mean();
  ASSERT_TRUE(std::isfinite(r.pearson_without_learner)) << r.pearson_without_learner_note;
  EXPECT_NEAR(r.pearson_without_learner, (g5 * l5).sum() / std::sqrt(g5.square().sum() * l5.square().sum()), 1e-12);
  // Wasserstein: expert 25+26+27+28 = 106 states, learner 4 x 30 = 120 -> 40 each.
  EXPECT_EQ(r.expert_states, 106);
  EXPECT_EQ(r.learner_states, 120);
  EXPECT_EQ(r.wasserstein_states_used, 40);
  EXPECT_TRUE(std::isfinite(r.wasserstein1));
  EXPECT_GT(r.wasserstein1, 0.0);
  EXPECT_LE(r.wasserstein1, r.wasserstein2 + 1e-12);
  // Output.
  const YAML::Node y = YAML::Load(r.toYaml());
  EXPECT_EQ(y["reward_parameters"].as<int>(), 2);
  EXPECT_NEAR(y["learner"]["pooled"]["return_mean"].as<double>(), r.learner.pooled.mean, 1e-6 * (1 + std::abs(r.learner.pooled.mean)));
  EXPECT_EQ(y["correlation"]["samples"].size(), 9u);
  EXPECT_EQ(y["correlation"]["mix"]["learner_rollouts"].as<int>(), 4);
  EXPECT_EQ(y["wasserstein"]["states_per_set"].as<int>(), 40);
  EXPECT_EQ(y["correlation"]["learned_return"].as<std::string>(),
            "sum over the trajectory's states of RewardModel::evaluate");
  EXPECT_NE(r.table().find("Pearson"), std::string::npos);
}

TEST(Evaluate, ExpertPolicyRolloutsAndDeterminism) {
  learn::EvaluationConfig cfg = tinyConfig();
  cfg.seeds = 1;
  cfg.correlation_trajectories = 6;
  const std::string pol = tempPolicy("learner2.bin", 2);
  learn::EvaluationInputs in = tinyInputs(pol);
  in.expert_returns.clear();
  in.expert_policy_file = pol;  // the same policy as expert: same initial states -> same returns
  in.non_expert_policy_file = tempPolicy("non_expert.bin", 3);
  const learn::EvaluationResult r = learn::evaluatePolicy(cfg, in);
  ASSERT_TRUE(r.has_expert_policy);
  EXPECT_FALSE(r.has_expert_demo_returns);
  EXPECT_EQ(r.expert_reference, "expert_policy");
  EXPECT_EQ(r.expert_policy.pooled.returns, r.learner.pooled.returns);
  EXPECT_DOUBLE_EQ(r.return_ratio, 1.0);
  ASSERT_EQ(r.correlation_mix.size(), 3u);
  EXPECT_EQ(r.correlation_mix[0].source, "expert_policy_rollouts");
  EXPECT_EQ(r.correlation_mix[1].source, "non_expert_policy_rollouts");
  EXPECT_EQ(r.correlation_mix[2].source, "learner_rollouts");
  for (const auto& p : r.correlation_mix) EXPECT_EQ(p.trajectories, 2);
  for (const auto& s : r.correlation_samples) EXPECT_EQ(s.length, 30);
  // Same inputs, same numbers.
  const learn::EvaluationResult r2 = learn::evaluatePolicy(cfg, in);
  EXPECT_EQ(r2.learner.pooled.returns, r.learner.pooled.returns);
  EXPECT_EQ(r2.pearson, r.pearson);
  EXPECT_EQ(r2.wasserstein1, r.wasserstein1);
}

TEST(Evaluate, Errors) {
  const learn::EvaluationConfig cfg = tinyConfig();
  const std::string pol = tempPolicy("learner3.bin", 4);
  learn::EvaluationInputs in = tinyInputs(pol);
  in.expert.push_back(StateTrajectory::Random(5, 11));
  in.expert_returns.push_back(1.0);
  try {
    learn::evaluatePolicy(cfg, in);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expert trajectory 4 has dimension 11"), std::string::npos) << e.what();
  }
  in = tinyInputs(pol);
  in.expert_returns.pop_back();
  EXPECT_THROW(learn::evaluatePolicy(cfg, in), std::invalid_argument);
  in = tinyInputs(pol + ".missing");
  EXPECT_THROW(learn::evaluatePolicy(cfg, in), std::runtime_error);
  learn::EvaluationConfig bad = cfg;
  bad.episodes = 0;
  EXPECT_THROW(learn::evaluatePolicy(bad, tinyInputs(pol)), std::invalid_argument);
}

// --protocol: the paper's protocol is the authors' evaluation (termination off, sampled actions,
// 5 episodes); gymnasium is the default. The name written to evaluation.yaml follows the fields.
TEST(Evaluate, Protocols) {
  learn::EvaluationConfig c;
  EXPECT_EQ(c.protocol(), "gymnasium");
  c.setProtocol("paper");
  EXPECT_FALSE(c.terminate_when_unhealthy);
  EXPECT_TRUE(c.stochastic_actions);
  EXPECT_EQ(c.episodes, 5);
  EXPECT_EQ(c.seeds, 1);
  EXPECT_EQ(c.protocol(), "paper");
  c.setProtocol("gymnasium");
  EXPECT_TRUE(c.terminate_when_unhealthy);
  EXPECT_FALSE(c.stochastic_actions);
  EXPECT_EQ(c.episodes, 10);
  EXPECT_EQ(c.seeds, 3);
  c.stochastic_actions = true;
  EXPECT_EQ(c.protocol(), "custom");
  try {
    c.setProtocol("Paper ");
    FAIL() << "an unknown protocol was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gymnasium"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("paper"), std::string::npos) << e.what();
  }
}

// `treward evaluate` twice on the same inputs gives the same per-episode figures, under both
// protocols (the paper's samples its actions from a seeded stream of its own).
TEST(Evaluate, BothProtocolsAreReproducibleEpisodeByEpisode) {
  const std::string pol = tempPolicy("repro.bin", 4);
  for (const char* protocol : {"gymnasium", "paper"}) {
    learn::EvaluationConfig cfg = tinyConfig();
    const int episodes = cfg.episodes, seeds = cfg.seeds;
    cfg.setProtocol(protocol);
    cfg.episodes = episodes;  // the tiny budget, the protocol's termination and actions
    cfg.seeds = seeds;
    const learn::EvaluationInputs in = tinyInputs(pol);
    const learn::EvaluationResult a = learn::evaluatePolicy(cfg, in);
    const learn::EvaluationResult b = learn::evaluatePolicy(cfg, in);
    ASSERT_EQ(a.learner.per_seed.size(), b.learner.per_seed.size()) << protocol;
    for (std::size_t s = 0; s < a.learner.per_seed.size(); ++s) {
      EXPECT_EQ(a.learner.per_seed[s].stats.returns, b.learner.per_seed[s].stats.returns) << protocol;
      EXPECT_EQ(a.learner.per_seed[s].stats.lengths, b.learner.per_seed[s].stats.lengths) << protocol;
    }
    EXPECT_EQ(a.pearson, b.pearson) << protocol;
    EXPECT_EQ(a.wasserstein1, b.wasserstein1) << protocol;
  }
}

// A run on the ground-truth reward has no learned reward: returns and W1 (in the expert's std
// units), no correlation set, the correlation NaN with a note saying why.
TEST(Evaluate, WithoutALearnedRewardReturnsAndWassersteinOnly) {
  const learn::EvaluationConfig cfg = tinyConfig();
  learn::EvaluationInputs in = tinyInputs(tempPolicy("learner_gt.bin", 1));
  in.reward = learn::TrajectoryReward{};
  in.reward.description = "none";
  const learn::EvaluationResult r = learn::evaluatePolicy(cfg, in);
  EXPECT_EQ(r.learner.pooled.episodes, cfg.seeds * cfg.episodes);
  EXPECT_TRUE(r.correlation_samples.empty());
  EXPECT_TRUE(std::isnan(r.pearson));
  EXPECT_NE(r.pearson_note.find("no learned reward"), std::string::npos) << r.pearson_note;
  EXPECT_TRUE(std::isfinite(r.wasserstein1) && r.wasserstein1 > 0);
  EXPECT_EQ(YAML::Load(r.toYaml())["correlation"]["learned_return"].as<std::string>(), "none (no learned reward)");
}

// A task file without ground_truth: (a robot of your own with no true reward): no return,
// no ratio, no correlation; the Wasserstein distance and the learned-return gap instead.
TEST(Evaluate, WithoutGroundTruthReportsNoReturn) {
  const std::string d = ::testing::TempDir() + "treward_eval_nogt_" + std::to_string(::getpid());
  io::makeDirectories(d);
  const std::string src = std::string(TREWARD_TEST_DIR) + "/../examples/robots/strider/";
  io::writeFileAtomic(d + "/strider.urdf", io::readFile(src + "strider.urdf"));
  std::string yaml = io::readFile(src + "strider.yaml");
  const auto gt = yaml.find("  ground_truth:"), bag = yaml.find("  bag:");
  ASSERT_NE(gt, std::string::npos);
  ASSERT_NE(bag, std::string::npos);
  yaml.erase(gt, bag - gt);  // no ground truth
  io::writeFileAtomic(d + "/robot.yaml", yaml);

  learn::EvaluationConfig cfg = tinyConfig();
  cfg.task = d + "/robot.yaml";
  rl::SacConfig sc;
  sc.obs_dim = 13;
  sc.act_dim = 4;
  sc.hidden = {16, 16};
  rl::Sac sac(sc);
  sac.savePolicy(d + "/learner.bin");
  learn::EvaluationInputs in;
  std::vector<core::Monomial> m = {core::Monomial::fromFactors({6})};  // rootx_vel
  in.reward = learn::TrajectoryReward::of(
      core::RewardModel("robot", {}, core::Normalizer(Eigen::VectorXd::Zero(13), Eigen::VectorXd::Ones(13)), m,
                        Eigen::VectorXd::Ones(1)));
  in.policy_file = d + "/learner.bin";
  for (int i = 0; i < 3; ++i) in.expert.push_back(StateTrajectory::Constant(30, 13, 1.0));  // rootx_vel 1 for 30 states
  const learn::EvaluationResult r = learn::evaluatePolicy(cfg, in);
  EXPECT_FALSE(r.has_ground_truth);
  EXPECT_EQ(r.learner.pooled.mean, 0.0);  // no reward in the simulation
  EXPECT_TRUE(std::isnan(r.return_ratio));
  EXPECT_TRUE(r.correlation_samples.empty());
  ASSERT_TRUE(std::isfinite(r.learned_return_gap));
  // expert demos: 30 x 1; the learner's rollouts: sum of their rootx_vel (an untrained policy)
  EXPECT_LT(r.learned_return_gap, 30.0 + 30 * 5.0);
  EXPECT_GT(r.learned_return_gap, 30.0 - 30 * 5.0);
  EXPECT_TRUE(std::isfinite(r.wasserstein1));
  const YAML::Node y = YAML::Load(r.toYaml());
  EXPECT_FALSE(y["ground_truth"].as<bool>());
  EXPECT_NE(y["note"].as<std::string>().find("no ground-truth reward"), std::string::npos);
  EXPECT_NE(r.table().find("there is no return to report"), std::string::npos);
}

// The expert policy evaluate compares with by default: a task name's shipped policy; for a task
// file, the one beside it, else the package's of the robot's name.
TEST(Evaluate, DefaultExpertPolicyOfATaskFile) {
  EXPECT_NE(learn::defaultExpertPolicy("hopper").find("data/policies/hopper_expert.bin"), std::string::npos);
  const std::string d = ::testing::TempDir() + "treward_eval_expert_" + std::to_string(::getpid());
  io::makeDirectories(d);
  const std::string src = std::string(TREWARD_TEST_DIR) + "/../examples/robots/strider/";
  io::writeFileAtomic(d + "/strider.urdf", io::readFile(src + "strider.urdf"));
  io::writeFileAtomic(d + "/strider.yaml", io::readFile(src + "strider.yaml"));
  // robot.name strider: the package's strider policy
  EXPECT_NE(learn::defaultExpertPolicy(d + "/strider.yaml").find("data/policies/strider_expert.bin"), std::string::npos);
  io::writeFileAtomic(d + "/strider_expert.bin", "a policy");
  EXPECT_EQ(learn::defaultExpertPolicy(d + "/strider.yaml"), d + "/strider_expert.bin");  // the one beside it
  std::string yaml = io::readFile(src + "strider.yaml");
  yaml.replace(yaml.find("name: strider"), 13, "name: nobody");
  io::writeFileAtomic(d + "/nobody.yaml", yaml);
  EXPECT_EQ(learn::defaultExpertPolicy(d + "/nobody.yaml"), "");
  std::filesystem::remove_all(d);
}
