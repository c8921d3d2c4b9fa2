// Tests of the IRL learner: the update rule, the feature-matching gradient, the run and its resume, feature induction, the checkpoint history.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <functional>
#include <map>
#include <string>
#include <vector>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include "treward/core/feature_expectations.h"
#include "treward/io/files.h"
#include "treward/io/reward_model_file.h"
#include "treward/learn/irl.h"
#include "treward/learn/learning_job.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_dir.h"
#include "treward/learn/sac_trainer.h"
#include "treward/sim/robot.h"

#include "learn_test_util.h"

using namespace treward;
using namespace treward::learn_test;

TEST(IrlUpdate, GradientAscentWithDecay) {
  learn::RunConfig c;
  c.learning_rate = 0.1;
  c.lr_decay = 0.5;
  learn::IrlUpdateState st;
  Eigen::VectorXd th(2), g(2);
  th << 1.0, -1.0;
  g << 2.0, 4.0;
  const Eigen::VectorXd t1 = learn::irlUpdate(th, g, c, 1, st);
  EXPECT_DOUBLE_EQ(t1[0], 1.2);
  EXPECT_DOUBLE_EQ(t1[1], -0.6);
  const Eigen::VectorXd t3 = learn::irlUpdate(th, g, c, 3, st);  // lr = 0.1 * 0.25
  EXPECT_DOUBLE_EQ(t3[0], 1.05);
  EXPECT_DOUBLE_EQ(learn::irlLearningRate(c, 3), 0.025);
}

TEST(IrlUpdate, AdamClipsAndBiasCorrects) {
  learn::RunConfig c;
  c.update = learn::IrlUpdate::Adam;
  c.learning_rate = 0.01;
  c.grad_clip = 1.0;
  learn::IrlUpdateState st;
  Eigen::VectorXd th = Eigen::VectorXd::Zero(2), g(2);
  g << 50.0, -0.5;  // first component clipped to 1
  const Eigen::VectorXd t1 = learn::irlUpdate(th, g, c, 1, st);
  // After one step with bias correction, the step is lr * g/|g| (up to eps) per component.
  EXPECT_NEAR(t1[0], 0.01, 1e-8);
  EXPECT_NEAR(t1[1], -0.01, 1e-8);
  EXPECT_NEAR(st.m[0], 0.1, 1e-12);  // (1 - 0.9) * clipped 1
}

TEST(IrlGradient, ZeroWhenLearnerReplaysExpertData) {
  const core::RewardModel m = cheetahModel();
  std::vector<StateTrajectory> trajs;
  for (int e = 0; e < 3; ++e) trajs.push_back(StateTrajectory::Random(50 + 10 * e, 17));
  const Eigen::VectorXd mu_e = core::meanFeatureExpectation(m.features(), m.normalizer(), trajs);
  const Eigen::VectorXd mu_a = core::meanFeatureExpectation(m.features(), m.normalizer(), trajs);
  learn::RunConfig c;
  const Eigen::VectorXd g = learn::irlGradient(mu_e, mu_a, c, 60.0);
  EXPECT_EQ(g.norm(), 0.0);
  learn::IrlUpdateState st;
  EXPECT_EQ(learn::irlUpdate(m.weights(), g, c, 1, st), m.weights());
  // Per-state scaling divides the summed gradient by the expert length.
  const Eigen::VectorXd g2 = learn::irlGradient(mu_e, Eigen::VectorXd::Zero(3), c, 60.0);
  EXPECT_NEAR((g2 * 60.0 - mu_e).norm(), 0.0, 1e-12);
  // Mean and discounted expectations are per-state already: never divided again.
  for (const auto kind : {core::ExpectationKind::Mean, core::ExpectationKind::Discounted}) {
    learn::RunConfig cm;
    cm.expectation.kind = kind;
    const Eigen::VectorXd g3 = learn::irlGradient(mu_e, Eigen::VectorXd::Zero(3), cm, 60.0);
    EXPECT_NEAR((g3 - mu_e).norm(), 0.0, 1e-12) << core::toString(kind);
  }
}

TEST(IrlLearner, RewardNormalizationDividesSacRewardByItsStdOnTheExpertStates) {
  EXPECT_EQ(learn::RunConfig::fromYaml(YAML::Load("{}"), "ant").sac_reward_normalization,
            learn::SacRewardNormalization::None);
  EXPECT_EQ(learn::RunConfig::fromYaml(YAML::Load("sac: {reward_normalization: expert_std}"), "ant")
                .sac_reward_normalization,
            learn::SacRewardNormalization::ExpertStd);
  EXPECT_THROW(learn::RunConfig::fromYaml(YAML::Load("sac: {reward_normalization: median}"), "ant"),
               std::invalid_argument);

  const core::RewardModel m = cheetahModel();
  const RowMatrixXd states = RowMatrixXd::Random(50, 17);
  std::vector<double> r;
  for (Eigen::Index i = 0; i < states.rows(); ++i) r.push_back(m.evaluate(states.row(i).transpose().eval()));
  double mean = 0, ss = 0;
  for (double v : r) mean += v / r.size();
  for (double v : r) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / (r.size() - 1));
  EXPECT_NEAR(learn::sacRewardScale(m, learn::SacRewardNormalization::ExpertStd, states), 1.0 / sd, 1e-9 / sd);
  EXPECT_DOUBLE_EQ(learn::sacRewardScale(m, learn::SacRewardNormalization::None, states), 1.0);
  core::RewardModel flat = m;
  flat.setWeights(Eigen::VectorXd::Zero(3));  // constant on every state: nothing to divide by
  EXPECT_DOUBLE_EQ(learn::sacRewardScale(flat, learn::SacRewardNormalization::ExpertStd, states), 1.0);

  learn::RunConfig c = tinyConfig();
  c.iterations = 2;
  c.sac_reward_normalization = learn::SacRewardNormalization::ExpertStd;
  const std::string dir = tempDir("reward_normalization");
  learn::IrlInputs in = irlInputs(m, Eigen::VectorXd::Constant(3, 5.0), 100.0, states);
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
    // iteration 1 trained SAC on the initial weights
    EXPECT_NEAR(l.trainer().rewardScale(), 1.0 / sd, 1e-9 / sd);
    l.runIteration();
    // iteration 2 on the weights after the first reward step: the factor follows them
    core::RewardModel after = m;
    after.setWeights(l.history()[0].theta);
    const double s1 = learn::sacRewardScale(after, learn::SacRewardNormalization::ExpertStd, states);
    ASSERT_GT(std::abs(s1 * sd - 1.0), 1e-6) << "the first reward step did not change the spread";
    EXPECT_NEAR(l.trainer().rewardScale(), s1, 1e-9 * s1);
    const auto& buf = l.trainer().buffer();
    for (std::size_t i = 0; i < buf.size(); i += 97) {
      const float* phi = buf.phiAt(i);
      double learned = 0;
      for (int k = 0; k < 3; ++k) learned += l.history()[0].theta[k] * phi[k];
      EXPECT_NEAR(buf.rewardAt(i), s1 * learned, 1e-4 * (1 + std::abs(s1 * learned)));
    }
  }
  // without the expert states it refuses, naming the setting and what to give
  learn::IrlInputs bare = irlInputs(m, Eigen::VectorXd::Constant(3, 5.0), 100.0);
  try {
    learn::IrlLearner l(c, bare, tempDir("reward_normalization_bare"));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sac.reward_normalization"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--bag"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(IrlLearner, WritesRunDirectoryAndResumesAfterStop) {
  const std::string dir = tempDir("resume");
  // Expert states only feed the Wasserstein and verdict columns of metrics.csv; their base
  // travels (rootx_vel, state 8, around 3 m/s), so the verdict measures the distance ratio.
  RowMatrixXd demo_states = RowMatrixXd::Random(40, 17);
  demo_states.col(8).array() += 3.0;
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, demo_states);
  {
    learn::IrlLearner l(tinyConfig(), in, dir);
    EXPECT_EQ(l.resume(), 0);
    const learn::IterationRecord r = l.runIteration();
    EXPECT_EQ(r.iteration, 1);
    EXPECT_GT(r.env_steps_iteration, 0);
    EXPECT_TRUE(r.theta.allFinite());
    EXPECT_EQ(l.model().revision(), 1u);
    EXPECT_TRUE(std::isfinite(r.wasserstein) && r.wasserstein > 0) << r.wasserstein;
  }  // "stopped" after iteration 1
  const core::RewardModel after1 = io::loadRewardModelYaml(dir + "/reward_iter_001.yaml");
  learn::IrlLearner l2(tinyConfig(), in, dir);
  ASSERT_EQ(l2.resume(), 1);
  EXPECT_EQ(l2.model().weights(), after1.weights());
  const learn::IterationRecord r2 = l2.runIteration();
  EXPECT_EQ(r2.iteration, 2);
  EXPECT_TRUE(l2.finished());
  const core::RewardModel final_model = io::loadRewardModelYaml(dir + "/reward.yaml");
  EXPECT_EQ(final_model.revision(), 2u);
  EXPECT_EQ(final_model.numTerms(), 3);
  EXPECT_NO_THROW(io::loadRewardModelYaml(dir + "/reward_iter_002.yaml"));
  EXPECT_FALSE(io::fileExists(dir + "/kept.yaml"));  // irl.keep: last leaves the last iteration's
  // sac.threads 0 (the default: auto) is recorded as the count the run used, never as 0
  ASSERT_EQ(tinyConfig().train.sac.threads, 0);
  const YAML::Node settings = YAML::LoadFile(dir + "/settings.yaml");
  EXPECT_EQ(settings["sac.threads"].as<int>(), rl::SacConfig::autoThreads());
  std::ifstream metrics(dir + "/metrics.csv");
  std::vector<std::string> mrows;
  for (std::string l; std::getline(metrics, l);) mrows.push_back(l);
  ASSERT_EQ(mrows.size(), 3u);  // header + 2 iterations
  const auto fields = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  const std::vector<std::string> header = fields(mrows[0]);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name << " not in " << mrows[0];
    return static_cast<std::size_t>(it - header.begin());
  };
  for (int i = 1; i <= 2; ++i) {  // iteration 1's values survive the resume
    const std::vector<std::string> f = fields(mrows[i]);
    ASSERT_EQ(f.size(), header.size()) << mrows[i];
    const double w = std::stod(f[col("wasserstein")]);
    EXPECT_TRUE(std::isfinite(w) && w > 0) << mrows[i];
    // the verdict of the iteration's rollouts against the demos
    EXPECT_TRUE(f[col("verdict")] == "does" || f[col("verdict")] == "does_not") << mrows[i];
    EXPECT_GT(std::stod(f[col("largest_gap")]), 0) << mrows[i];
    EXPECT_FALSE(f[col("largest_gap_state")].empty()) << mrows[i];
    EXPECT_GT(std::stod(f[col("length_ratio")]), 0) << mrows[i];
    // HalfCheetah's demos travel: the distance ratio is measured (and survives the resume)
    EXPECT_TRUE(std::isfinite(std::stod(f[col("progress_ratio")]))) << mrows[i];
  }
  std::ifstream fe(dir + "/feature_expectations.csv");
  std::vector<std::string> rows;
  for (std::string l; std::getline(fe, l);) rows.push_back(l);
  ASSERT_EQ(rows.size(), 4u);  // header, mu_e, and mu_a + theta of iteration 2 (1 was resumed)
  EXPECT_EQ(rows[0].rfind("iteration,quantity,s8,s9^2,s1*s2", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("0,mu_e,5,5,5", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("2,mu_a,", 0), 0u) << rows[2];
  // A different selection must not resume from this directory.
  learn::IrlInputs other = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 7.0), 100.0);
  learn::IrlLearner l3(tinyConfig(), other, dir);
  EXPECT_THROW(l3.resume(), std::runtime_error);
  std::filesystem::remove_all(dir);
}

namespace {
learn::PolicyCheck check(bool does, double w1, double length_ratio, double progress_ratio) {
  learn::PolicyCheck c;
  c.measured = c.verdict.measured = true;
  c.verdict.matches = does;
  c.wasserstein = w1;
  c.verdict.length_ratio = length_ratio;
  c.verdict.travels = std::isfinite(progress_ratio);
  c.verdict.progress_ratio = progress_ratio;
  return c;
}
}  // namespace

TEST(KeepRule, ACheckThatDoesBeatsOneThatDoesNotThenTheNearerToTheDemosThenTheCloserToPassing) {
  const learn::PolicyCheck none;
  const learn::PolicyCheck does_far = check(true, 0.5, 1.0, 1.3), does_near = check(true, 0.3, 0.9, 0.85);
  const learn::PolicyCheck falls = check(false, 0.2, 0.3, 0.25), slow = check(false, 0.4, 1.0, 0.6);
  EXPECT_FALSE(learn::keepInstead(none, does_far));  // nothing measured is never kept
  EXPECT_TRUE(learn::keepInstead(falls, none));      // anything measured beats nothing
  EXPECT_TRUE(learn::keepInstead(does_far, falls));  // does what the demos do, though farther in W1
  EXPECT_FALSE(learn::keepInstead(falls, does_far));
  EXPECT_TRUE(learn::keepInstead(does_near, does_far));  // both do: the nearer to the demos' states
  EXPECT_FALSE(learn::keepInstead(does_far, does_near));  // ... though it travels farther
  EXPECT_TRUE(learn::keepInstead(does_near, does_near));  // a tie goes to the later iteration
  // neither does: the larger min(length ratio, distance ratio), whatever W1 says
  EXPECT_TRUE(learn::keepInstead(slow, falls));
  EXPECT_FALSE(learn::keepInstead(falls, slow));
  // where the demos' base does not travel, the length alone
  EXPECT_TRUE(learn::keepInstead(check(false, 1.0, 0.7, std::nan("")), check(false, 0.1, 0.6, std::nan(""))));
  // a W1 that was not measured loses to one that was
  EXPECT_TRUE(learn::keepInstead(check(true, 0.9, 1, 1), check(true, std::nan(""), 1, 1)));
  EXPECT_FALSE(learn::keepInstead(check(true, std::nan(""), 1, 1), check(true, 0.9, 1, 1)));
}

TEST(IrlLearner, TheRunLeavesTheIterationItsPolicyCheckJudgesBestAndAResumeKeepsIt) {
  const std::string dir = tempDir("keep");
  RowMatrixXd demo_states = RowMatrixXd::Random(40, 17);
  demo_states.col(8).array() += 3.0;  // the demos' base travels (rootx_vel)
  const core::RewardModel initial = cheetahModel();
  learn::IrlInputs in = irlInputs(initial, Eigen::VectorXd::Constant(3, 5.0), 100.0, demo_states);
  learn::RunConfig c = tinyConfig();
  c.iterations = 4;
  c.keep = learn::KeepRule::Verdict;
  c.check_episodes = 3;
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
    l.runIteration();
    EXPECT_FALSE(io::fileExists(dir + "/kept.yaml"));  // only a finished run says what it keeps
  }  // stopped after iteration 2
  learn::IrlLearner l2(c, in, dir);
  ASSERT_EQ(l2.resume(), 2);
  l2.runIteration();
  l2.runIteration();
  ASSERT_TRUE(l2.finished());
  // every iteration's check, and the kept iteration after it, as keepInstead() folds them
  std::vector<learn::PolicyCheck> checks;
  int expect_kept = 0;
  for (const learn::IterationRecord& r : l2.history()) {
    ASSERT_TRUE(r.check.measured) << r.iteration;
    EXPECT_TRUE(std::isfinite(r.check.wasserstein) && r.check.wasserstein > 0) << r.iteration;
    EXPECT_TRUE(std::isfinite(r.check.verdict.progress_ratio)) << r.iteration;
    if (expect_kept == 0 || learn::keepInstead(r.check, checks[static_cast<std::size_t>(expect_kept - 1)]))
      expect_kept = r.iteration;
    checks.push_back(r.check);
    EXPECT_EQ(r.kept, expect_kept) << r.iteration;
  }
  const int k = l2.keptIteration();
  ASSERT_EQ(k, expect_kept);
  // policy.bin is the kept policy; the last one is policy_last.bin
  char tag[8];
  std::snprintf(tag, sizeof tag, "%03d", k);
  EXPECT_EQ(io::readFile(dir + "/policy.bin"), io::readFile(dir + "/checkpoint/kept_policy_" + tag + ".bin"));
  EXPECT_TRUE(io::fileExists(dir + "/policy_last.bin"));
  // reward.yaml is the reward SAC trained on in iteration k: the one after iteration k - 1
  const core::RewardModel left = io::loadRewardModelYaml(dir + "/reward.yaml");
  const Eigen::VectorXd trained_on =
      k == 1 ? initial.weights() : io::loadRewardModelYaml(dir + "/" + learn::run_files::rewardIter(k - 1)).weights();
  EXPECT_TRUE(left.weights().isApprox(trained_on, 1e-12)) << left.weights().transpose() << " vs " << trained_on.transpose();
  ASSERT_NE(l2.resultRewardModel(), nullptr);
  EXPECT_TRUE(l2.resultRewardModel()->weights().isApprox(trained_on, 1e-12));
  const YAML::Node kept = YAML::LoadFile(dir + "/kept.yaml");
  EXPECT_EQ(kept["kept_iteration"].as<int>(), k);
  EXPECT_EQ(kept["iterations"].as<int>(), 4);
  EXPECT_EQ(kept["last_reward"].as<std::string>(), "reward_iter_004.yaml");
  EXPECT_EQ(kept["verdict"].as<std::string>(), checks[static_cast<std::size_t>(k - 1)].verdict.matches ? "does" : "does_not");
  // the checkpoint holds the kept iteration's files and no other's
  int kept_files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/checkpoint"))
    if (e.path().filename().string().rfind("kept_", 0) == 0) {
      ++kept_files;
      EXPECT_NE(e.path().filename().string().find(tag), std::string::npos) << e.path();
    }
  EXPECT_EQ(kept_files, 2);
  // metrics.csv: the check's columns and the kept iteration
  std::ifstream metrics(dir + "/metrics.csv");
  std::string header, last;
  std::getline(metrics, header);
  for (std::string line; std::getline(metrics, line);) last = line;
  EXPECT_NE(header.find(",check_verdict,check_length_ratio,check_progress_ratio,check_wasserstein,check_return_gt,kept"),
            std::string::npos) << header;
  EXPECT_EQ(last.substr(last.rfind(',') + 1), std::to_string(k)) << last;
  // a finished run resumed leaves the same
  learn::IrlLearner l3(c, in, dir);
  ASSERT_EQ(l3.resume(), 4);
  EXPECT_EQ(l3.keptIteration(), k);
  EXPECT_EQ(io::readFile(dir + "/policy.bin"), io::readFile(dir + "/checkpoint/kept_policy_" + tag + ".bin"));
  ASSERT_NE(l3.resultRewardModel(), nullptr);
  EXPECT_TRUE(l3.resultRewardModel()->weights().isApprox(trained_on, 1e-12));
  std::filesystem::remove_all(dir);
}

TEST(IrlLearner, ResumeRefusesAnotherConfigurationNamingTheKey) {
  const std::string dir = tempDir("resume_cfg");
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  learn::RunConfig c = tinyConfig();
  c.wasserstein_states = 0;
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
  }
  learn::RunConfig lr = c;
  lr.learning_rate = 0.5;
  learn::IrlLearner l2(lr, in, dir);
  try {
    l2.resume();
    FAIL() << "a checkpoint of another learning rate was resumed";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("irl.learning_rate = 0.05"), std::string::npos) << m;
    EXPECT_NE(m.find("irl.learning_rate = 0.5"), std::string::npos) << m;
  }
  learn::RunConfig env = c;
  env.train.num_envs = 3;
  learn::IrlLearner l3(env, in, dir);
  try {
    l3.resume();
    FAIL() << "a checkpoint of another num_envs was resumed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sac.num_envs"), std::string::npos) << e.what();
  }
  // The same selection's mu_e but another term is another selection.
  core::RewardModel m = cheetahModel();
  std::vector<core::Monomial> mono = m.monomials();
  mono[2] = core::Monomial::fromFactors({1, 3});
  learn::IrlInputs other =
      irlInputs(core::RewardModel("half_cheetah", {}, core::Normalizer::identity(17), mono, m.weights()), in.mu_e, 100.0);
  learn::IrlLearner l4(c, other, dir);
  try {
    l4.resume();
    FAIL() << "a checkpoint of another selection was resumed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("term 3"), std::string::npos) << e.what();
  }
  // More iterations (extending the run) and other thread counts resume.
  learn::RunConfig longer = c;
  longer.iterations = 3;
  longer.train.sac.threads = 2;
  learn::IrlLearner l5(longer, in, dir);
  EXPECT_EQ(l5.resume(), 1);
  std::filesystem::remove_all(dir);
}

// settings.yaml and the checkpoint record sac.threads and sac.precision as resolved here; a
// resume with the same profile (still auto) compares them resolved, and is not refused.
TEST(IrlLearner, AutoThreadsAndPrecisionResumeAsTheyWereResolved) {
  const std::string dir = tempDir("resume_auto");
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  learn::RunConfig c = tinyConfig();
  c.wasserstein_states = 0;
  c.train.sac.threads = 0;
  c.train.sac.precision = rl::gemm::Precision::Auto;
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
  }
  const YAML::Node settings = YAML::LoadFile(dir + "/settings.yaml");
  EXPECT_EQ(settings["sac.precision"].as<std::string>(), rl::gemm::bf16Available() ? "bf16" : "fp32");
  EXPECT_EQ(settings["sac.threads"].as<int>(), rl::SacConfig::autoThreads());
  EXPECT_EQ(learn::checkResume(dir, c, &in), 1);
  learn::IrlLearner again(c, in, dir);
  EXPECT_EQ(again.resume(), 1);
  // the other precision, named, is refused
  learn::RunConfig other = c;
  other.train.sac.precision = rl::gemm::bf16Available() ? rl::gemm::Precision::Fp32 : rl::gemm::Precision::Bf16;
  if (other.train.sac.precision == rl::gemm::Precision::Fp32) {
    try {
      learn::checkResume(dir, other, &in);
      FAIL() << "a resume in another precision was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("sac.precision"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

namespace {
// Every file under dir with its bytes: "byte-identical" as a value.
std::map<std::string, std::string> treeOf(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().string()] = io::readFile(e.path().string());
  return out;
}
}  // namespace

// Issue 28: learn::checkResume() is the whole resume check and writes nothing, so the CLI and
// irl_learner can refuse a resume before anything in the run directory changes.
TEST(IrlLearner, CheckResumeRefusesWithoutTouchingTheRunDirectory) {
  const std::string dir = tempDir("check_resume");
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  learn::RunConfig c = tinyConfig();
  c.wasserstein_states = 0;
  EXPECT_EQ(learn::checkResume(dir, c, &in), 0);  // nothing to resume yet
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
  }
  const auto before = treeOf(dir);
  EXPECT_EQ(learn::checkResume(dir, c, &in), 1);
  EXPECT_EQ(learn::checkResume(dir, c, nullptr), 1);
  learn::RunConfig other = c;
  other.learning_rate = 0.5;
  const learn::IrlInputs* selections[] = {nullptr, &in};
  for (const learn::IrlInputs* sel : selections) {
    try {
      learn::checkResume(dir, other, sel);
      FAIL() << "another learning rate passed the check";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("irl.learning_rate = 0.05 but this run has irl.learning_rate = 0.5"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("checkpoint/state.yaml"), std::string::npos) << e.what();
    }
  }
  learn::IrlInputs moved = in;
  moved.mu_e[1] += 1.0;
  EXPECT_THROW(learn::checkResume(dir, c, &moved), std::runtime_error);
  EXPECT_EQ(learn::checkResume(dir, c, nullptr), 1);  // the settings alone do not see the selection
  // A new setting that an older checkpoint did not record counts as its default value.
  learn::RunConfig penalty = c;
  penalty.train.action_penalty = 0.5;
  EXPECT_THROW(learn::checkResume(dir, penalty, &in), std::runtime_error);
  EXPECT_EQ(treeOf(dir), before);
  std::filesystem::remove_all(dir);
}

// Extending a finished run (standard -> long: more iterations, a larger replay buffer): the
// resume grows the buffer and keeps every transition, so the extended run goes on exactly as a
// run of the longer profile from the start, resumed at the same iteration (a resume restarts
// the episodes in progress, so it is compared with a resume). A lower capacity is refused
// before anything changes.
TEST(IrlLearner, ExtendingAFinishedRunGrowsItsReplayBufferAndMatchesTheLongerRun) {
  const std::string dir = tempDir("extend"), direct = tempDir("extend_direct");
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  learn::RunConfig c = tinyConfig();
  c.wasserstein_states = 0;
  c.train.sac.threads = 1;
  c.checkpoint_replay_buffer = true;
  // 400 + 200 env steps: the buffer is exactly full when the run ends, as a standard run's;
  // episodes of 100 steps on 2 envs end at the iteration boundaries, so none is in progress.
  c.train.buffer_capacity = 600;
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
    l.runIteration();
    EXPECT_TRUE(l.finished());
  }
  learn::RunConfig longer = c;
  longer.iterations = 3;
  longer.train.buffer_capacity = 5000;
  learn::RunConfig smaller = longer;
  smaller.train.buffer_capacity = 599;
  const auto before = treeOf(dir);
  try {
    learn::checkResume(dir, smaller, &in);
    FAIL() << "a resume with a smaller replay buffer was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sac.buffer_capacity = 600 but this run has sac.buffer_capacity = 599"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("sac.buffer_capacity >= 600"), std::string::npos) << e.what();
  }
  EXPECT_EQ(treeOf(dir), before);
  learn::IrlLearner extended(longer, in, dir);
  ASSERT_EQ(extended.resume(), 2);
  EXPECT_FALSE(extended.finished());
  const learn::IterationRecord r3 = extended.runIteration();
  EXPECT_EQ(r3.iteration, 3);
  EXPECT_TRUE(extended.finished());
  {
    learn::IrlLearner one_run(longer, in, direct);
    one_run.runIteration();
    one_run.runIteration();
  }
  learn::IrlLearner one_run(longer, in, direct);
  ASSERT_EQ(one_run.resume(), 2);
  const learn::IterationRecord d3 = one_run.runIteration();
  EXPECT_EQ(r3.theta, d3.theta);
  EXPECT_EQ(r3.return_gt_mean, d3.return_gt_mean);
  EXPECT_EQ(r3.env_steps_total, d3.env_steps_total);
  EXPECT_EQ(YAML::LoadFile(dir + "/settings.yaml")["sac.buffer_capacity"].as<std::size_t>(), 5000u);
  // Its checkpoint holds the grown buffer: a whole state, written again after the growth (the
  // chunks of the 600-transition state would no longer extend it), with every transition.
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint/trainer_003.buffer.whole.800"));
  learn::SacTrainer t(longer.train, std::make_shared<core::RewardModel>(cheetahModel()));
  t.loadCheckpoint(dir + "/checkpoint/trainer_003", true);
  EXPECT_EQ(t.buffer().capacity(), 5000u);
  EXPECT_EQ(t.buffer().size(), 800u);
  learn::IrlLearner again(longer, in, dir);
  EXPECT_EQ(again.resume(), 3);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(direct);
}

TEST(IrlLearner, StopFlagEndsAnIterationWithinASecondAndTheCheckpointResumes) {
  const std::string dir = tempDir("stop");
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  learn::RunConfig c = tinyConfig();
  c.wasserstein_states = 0;
  c.iterations = 3;
  std::atomic<bool> stop{false};
  {
    learn::IrlLearner l(c, in, dir);
    l.setStopFlag(&stop);
    l.runIteration();  // iteration 1 completes and is checkpointed
    // Training that would take minutes: raise the flag after 0.3 s (the learner's trainer
    // sees the learner's flag).
    std::thread raiser([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      stop = true;
    });
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_THROW(
        {
          for (int i = 0; i < 1000; ++i) l.trainer().train(100000);  // far longer than 0.3 s
        },
        learn::TrainingStopped);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    raiser.join();
    EXPECT_LT(s, 1.3) << "training did not stop within a second of the flag";
    EXPECT_THROW(l.runIteration(), learn::TrainingStopped);  // a raised flag stops at once
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/reward_iter_002.yaml"));
  learn::IrlLearner l2(c, in, dir);
  EXPECT_EQ(l2.resume(), 1);  // the checkpoint of iteration 1 is complete
  EXPECT_EQ(l2.runIteration().iteration, 2);
  std::filesystem::remove_all(dir);
}

TEST(IrlUpdate, PreconditionedStepAndWeightBound) {
  learn::RunConfig c;
  c.learning_rate = 0.5;
  c.lr_decay = 1.0;
  learn::IrlUpdateState st;
  Eigen::VectorXd theta(3), g(3), s(3);
  theta << 0.0, 1.0, -1.0;
  g << 0.2, 0.2, -0.1;
  s << 0.1, 1.0, 2.0;
  // no scales: plain gradient ascent, whatever the flags say
  c.precondition = true;
  EXPECT_TRUE(learn::irlScaledUpdate(theta, g, Eigen::VectorXd(), c, 1, st).isApprox(theta + 0.5 * g));
  // precondition: g_k / s_k^2, so a feature measured in 10x smaller units gets a 100x larger
  // weight step (the same step in reward per feature std)
  const Eigen::VectorXd t = learn::irlScaledUpdate(theta, g, s, c, 1, st);
  EXPECT_NEAR(t[0], 0.5 * 0.2 / 0.01, 1e-12);
  EXPECT_NEAR(t[1], 1.0 + 0.5 * 0.2, 1e-12);
  EXPECT_NEAR(t[2], -1.0 - 0.5 * 0.1 / 4.0, 1e-12);
  // bound: |theta_k| s_k <= 0.5
  c.weight_bound = 0.5;
  const Eigen::VectorXd b = learn::irlScaledUpdate(theta, g, s, c, 1, st);
  EXPECT_NEAR(b[0], 5.0, 1e-12);   // 10 clipped to 0.5 / 0.1
  EXPECT_NEAR(b[1], 0.5, 1e-12);   // 1.1 clipped to 0.5 / 1
  EXPECT_NEAR(b[2], -0.25, 1e-12); // -1.0125 clipped to -0.5 / 2
  EXPECT_THROW(learn::irlScaledUpdate(theta, g, Eigen::VectorXd::Ones(2), c, 1, st), std::invalid_argument);
}

TEST(IrlLearner, InductionAddsTheTermTheLearnerLacksServesItAndResumeRestoresIt) {
  const std::string dir = tempDir("induction");
  learn::RunConfig c = tinyConfig();
  c.iterations = 2;
  c.induction.every = 1;
  c.induction.start = 1;
  c.induction.per_step = 1;
  c.induction.min_gap = 3.0;
  const std::vector<StateTrajectory> expert = bshinExpert();
  const io::SelectionRecord sel = tinySelection(c, expert);
  learn::RunConfig c1 = c;
  c1.iterations = 1;
  std::vector<core::RewardModel> served;  // what the node publishes after each iteration
  learn::LearningCallbacks cb;
  std::vector<std::string> lines;
  cb.log = [&](const std::string& l) { lines.push_back(l); };
  cb.iteration = [&](const learn::IterationRecord&, const learn::Learner& l) {
    ASSERT_NE(l.rewardModel(), nullptr);
    served.push_back(*l.rewardModel());
  };
  const learn::LearningOutcome first = learn::runLearning(c1, &sel, expert, dir, false, cb);
  ASSERT_EQ(first.completed, 1);
  // the term the expert has and the learner lacks: bshin (s3), appended to the selection's three
  ASSERT_EQ(first.model.numTerms(), 4);
  EXPECT_EQ(first.model.termExpr(3), "s3");
  for (int k = 0; k < 3; ++k) EXPECT_EQ(first.model.termExpr(k), sel.model.termExpr(k));
  // it took the iteration's reward step: the expert has more s3, so its weight is positive
  EXPECT_GT(first.model.weights()[3], 0.0);
  ASSERT_EQ(served.size(), 1u);
  EXPECT_EQ(served[0].numTerms(), 4);
  EXPECT_EQ(served[0].termExpr(3), "s3");
  bool logged = false;
  for (const auto& l : lines) logged = logged || l.find("induction added s3: gap +") != std::string::npos;
  EXPECT_TRUE(logged) << "no 'induction added s3' line";
  // recorded: reward.yaml, induction.yaml, metrics.csv
  EXPECT_EQ(io::loadRewardModelYaml(dir + "/reward.yaml").numTerms(), 4);
  const YAML::Node ind = YAML::LoadFile(dir + "/induction.yaml");
  ASSERT_EQ(ind["induced"].size(), 1u);
  EXPECT_EQ(ind["induced"][0]["term"].as<std::string>(), "s3");
  EXPECT_EQ(ind["induced"][0]["iteration"].as<int>(), 1);
  EXPECT_GT(ind["induced"][0]["gap"].as<double>(), 3.0);
  {
    std::ifstream m(dir + "/metrics.csv");
    std::string header, row;
    std::getline(m, header);
    std::getline(m, row);
    EXPECT_NE(header.find(",terms,induced"), std::string::npos) << header;
    EXPECT_NE(row.find(",4,s3"), std::string::npos) << row;
  }
  // Resume: the induced term, its mu_e and weight come back, and the run continues with them.
  served.clear();
  const learn::LearningOutcome second = learn::runLearning(c, &sel, expert, dir, true, cb);
  EXPECT_EQ(second.resumed_from, 1);
  EXPECT_EQ(second.completed, 2);
  ASSERT_GE(second.model.numTerms(), 4);
  EXPECT_EQ(second.model.termExpr(3), "s3");
  ASSERT_FALSE(served.empty());
  EXPECT_EQ(served.back().termExpr(3), "s3");
  learn::IrlLearner again(c, learn::irlInputsFromSelection(sel, expert), dir);
  ASSERT_EQ(again.resume(), 2);
  EXPECT_EQ(again.model().numTerms(), second.model.numTerms());
  EXPECT_EQ(again.model().weights(), second.model.weights());
  ASSERT_EQ(again.muE().size(), again.model().numTerms());
  const core::FeatureEvaluator s3({core::Monomial::fromFactors({3})}, 17);
  EXPECT_NEAR(again.muE()[3], core::meanFeatureExpectation(s3, sel.model.normalizer(), expert, sel.expectation)[0],
              1e-9);
  EXPECT_EQ(again.trainer().buffer().featureDim(), again.model().numTerms());
  ASSERT_FALSE(again.induced().empty());
  EXPECT_EQ(again.induced()[0].term, "s3");
  std::filesystem::remove_all(dir);
}

TEST(IrlLearner, InductionNeedsTheExpertTrajectoriesAndRespectsTheBudget) {
  learn::RunConfig c = tinyConfig();
  c.induction.every = 1;
  c.induction.start = 1;
  learn::IrlInputs bare = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  try {
    learn::IrlLearner l(c, bare, tempDir("induction_bare"));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("induction.every"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--bag"), std::string::npos) << e.what();
  }
  // the term budget: max_terms 4 on a 3-term model allows one term whatever per_step says
  c.iterations = 1;
  c.induction.per_step = 5;
  c.induction.max_terms = 4;
  c.induction.min_gap = 0.0;
  io::SelectionRecord sel;
  sel.model = cheetahModel();
  sel.expectation = c.expectation;
  const std::vector<StateTrajectory> expert = bshinExpert();
  sel.mu_e = core::meanFeatureExpectation(sel.model.features(), sel.model.normalizer(), expert, sel.expectation);
  sel.expert_mean_length = 60;
  sel.scores.assign(3, 1.0);
  const std::string dir = tempDir("induction_budget");
  const learn::LearningOutcome out = learn::runLearning(c, &sel, expert, dir, false);
  EXPECT_EQ(out.model.numTerms(), 4);
  // the buffer's relabelled rewards use the new term's features: theta . phi for every slot
  learn::IrlLearner l(c, learn::irlInputsFromSelection(sel, expert), dir);
  ASSERT_EQ(l.resume(), 1);
  const auto& buf = l.trainer().buffer();
  ASSERT_EQ(buf.featureDim(), 4);
  const core::RewardModel& m = l.model();
  for (std::size_t i = 0; i < buf.size(); i += 53) {
    const float* next = buf.nextObsAt(i);
    std::vector<double> s(next, next + 17), phi(4);
    m.featuresOf(s.data(), phi.data());
    EXPECT_NEAR(buf.phiAt(i)[3], phi[3], 1e-4 * (1 + std::abs(phi[3])));
    EXPECT_NEAR(buf.rewardAt(i), m.weights().dot(Eigen::Map<Eigen::VectorXd>(phi.data(), 4)),
                1e-3 * (1 + std::abs(buf.rewardAt(i))));
  }
  std::filesystem::remove_all(dir);
}

TEST(Learner, CheckpointHistoryHasNamedColumnsAndUnnamedOnesAreRefused) {
  const std::string dir = tempDir("named_columns");
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  {
    learn::IrlLearner l(tinyConfig(), in, dir);
    l.runIteration();
  }
  const YAML::Node st = YAML::LoadFile(dir + "/checkpoint/state.yaml");
  EXPECT_EQ(st["kind"].as<std::string>(), "irl");
  const auto cols = st["history_columns"].as<std::vector<std::string>>();
  ASSERT_FALSE(cols.empty());
  EXPECT_EQ(cols.front(), "iteration");
  EXPECT_NE(std::find(cols.begin(), cols.end(), "return_gt_mean"), cols.end());
  EXPECT_NE(std::find(cols.begin(), cols.end(), "terms"), cols.end());  // IRL's own column
  ASSERT_EQ(st["history"].size(), 1u);
  EXPECT_EQ(st["history"][0].size(), cols.size());
  // progress.yaml: the last iteration, for scripts
  const YAML::Node p = YAML::LoadFile(dir + "/progress.yaml");
  EXPECT_EQ(p["iteration"].as<int>(), 1);
  EXPECT_EQ(p["iterations"].as<int>(), 2);
  EXPECT_EQ(p["learner"].as<std::string>(), "irl");
  // a checkpoint of a version before the columns were named is refused, naming the way out
  YAML::Node old = YAML::Clone(st);
  old.remove("history_columns");
  std::ofstream(dir + "/checkpoint/state.yaml") << old << "\n";
  {
    learn::IrlLearner l3(tinyConfig(), in, dir);
    try {
      l3.resume();
      FAIL() << "a checkpoint without history_columns was resumed";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("without history_columns"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--overwrite"), std::string::npos) << e.what();
    }
  }
  // a checkpoint of another learner kind is refused naming both
  YAML::Node other = YAML::Clone(st);
  other["kind"] = "gail";
  std::ofstream(dir + "/checkpoint/state.yaml") << other << "\n";
  try {
    learn::checkResume(dir, tinyConfig(), nullptr);
    FAIL() << "a gail checkpoint was accepted for an IRL run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("of a gail run, this run is irl"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// A robot whose task file takes its URDF from a parameter (robot.model: param:<name>): the run
// directory keeps that URDF, so that evaluate and resume need no parameter server.
TEST(IrlLearner, ARunOfARobotFromAParameterKeepsItsUrdf) {
  const std::string dir = tempDir("robot_description");
  const std::string src = std::string(TREWARD_TEST_DIR) + "/../examples/robots/strider/";
  const std::string urdf = io::readFile(src + "strider.urdf");
  io::writeFileAtomic(dir + "_described.urdf", urdf);
  std::string yaml = io::readFile(src + "strider.yaml");
  const std::string line = "  model: strider.urdf";
  ASSERT_NE(yaml.find(line), std::string::npos);
  yaml.replace(yaml.find(line), line.size(), "  model: param:/gtest_irl_robot_description");
  io::writeFileAtomic(dir + "_robot.yaml", yaml);
  sim::setRobotDescription("/gtest_irl_robot_description", dir + "_described.urdf");
  learn::RunConfig cfg = tinyConfig();
  cfg.train.task = dir + "_robot.yaml";
  std::vector<core::Monomial> m = {core::Monomial::fromFactors({6})};  // rootx_vel
  learn::IrlInputs in = irlInputs(
      core::RewardModel("strider", {}, core::Normalizer::identity(13), m, Eigen::VectorXd::Ones(1)),
      Eigen::VectorXd::Constant(1, 1.0), 100.0);
  learn::IrlLearner l(cfg, in, dir);
  EXPECT_EQ(l.resume(), 0);
  EXPECT_EQ(io::readFile(dir + "/" + learn::run_files::kRobotDescription), urdf);
  std::filesystem::remove_all(dir);
}

// The shipped induction (InductionConfig's defaults: the Della Pietra gain, each term as simple
// as the states allow, only while the verdict fails) adds the degree-1 term a learner lacks:
// the demos hold bshin (s3) at 3 rad, where the learner never is. Ranked by the gain alone, its
// square and cube (nearly s3 itself on these states) come first; the run adds s3.
TEST(IrlLearner, TheDefaultInductionAddsTheDegreeOneTermTheLearnerLacks) {
  const learn::InductionConfig defaults;
  ASSERT_TRUE(defaults.enabled());
  EXPECT_EQ(defaults.gap, core::InductionGap::Gain);
  EXPECT_TRUE(defaults.only_while_failing);
  learn::RunConfig c = tinyConfig();
  c.induction = defaults;
  c.induction.start = 1;  // the tiny run has one iteration; the schedule is all that differs
  c.induction.every = 1;
  c.iterations = 1;
  const std::vector<StateTrajectory> expert = bshinExpert();
  const io::SelectionRecord sel = tinySelection(c, expert);
  const std::string dir = tempDir("induction_default");
  const learn::LearningOutcome out = learn::runLearning(c, &sel, expert, dir, false);
  ASSERT_GE(out.model.numTerms(), 4);
  EXPECT_EQ(out.model.termExpr(3), "s3");
  EXPECT_EQ(out.model.monomials()[3].degree(), 1);
  EXPECT_GT(out.model.weights()[3], 0.0);  // the expert has more of it
  const YAML::Node ind = YAML::LoadFile(dir + "/induction.yaml");
  EXPECT_EQ(ind["gap"].as<std::string>(), "gain");
  ASSERT_GE(ind["induced"].size(), 1u);
  EXPECT_EQ(ind["induced"][0]["term"].as<std::string>(), "s3");
  for (const auto& t : ind["induced"]) {  // no near-copy of s3 beside it
    const std::string term = t["term"].as<std::string>();
    EXPECT_TRUE(term != "s3^2" && term != "s3^3") << term;
  }
  std::filesystem::remove_all(dir);
}
