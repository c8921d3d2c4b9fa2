// The adversarial baselines (learn/adversarial.h): expert pairs, the reward of a discriminator
// (one code path for SAC and evaluate), its file, and the learner's run directory and resume.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "treward/io/files.h"
#include "treward/learn/adversarial.h"
#include "treward/learn/ground_truth.h"
#include "treward/rl/discriminator.h"

#include "learn_test_util.h"

using namespace treward;

namespace {

std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "treward_adv_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  io::makeDirectories(d);
  return d;
}

// The IRL tests' tiny budget (learn_test::tinyConfig()) with the recipe's rollouts and resets and
// a small discriminator.
learn::RunConfig tinyConfig(learn::LearnerKind kind) {
  learn::RunConfig c = learn_test::tinyConfig();
  const learn::RunConfig recipe;
  c.learning_rate = recipe.learning_rate;  // (the IRL's step; not used by these learners)
  c.lr_decay = recipe.lr_decay;
  c.deterministic_rollouts = recipe.deterministic_rollouts;
  c.precondition = recipe.precondition;
  c.learner = kind;
  c.adversarial.hidden = {8};
  c.adversarial.warmup = 100;
  c.adversarial.update_every = 100;
  c.adversarial.updates = 3;
  c.adversarial.batch_size = 16;
  c.expert_reset_prob = 0.5;
  c.wasserstein_states = 50;
  return c;
}

std::vector<StateTrajectory> expertTrajectories(int n, int length) {
  std::vector<StateTrajectory> t;
  for (int i = 0; i < n; ++i) t.push_back(StateTrajectory::Random(length, 17) * 0.3);
  return t;
}

Eigen::VectorXd standardise(const Eigen::VectorXd& s, const rl::DiscriminatorFile& f) {
  return ((s - f.input_mean).array() / f.input_scale.array()).cwiseMax(-10.0).cwiseMin(10.0).matrix();
}

int rows(const std::string& csv) {
  std::ifstream is(csv);
  int n = 0;
  for (std::string l; std::getline(is, l);) ++n;
  return n;
}

}  // namespace

TEST(ExpertTransitions, ConsecutivePairsAndTheTerminalOfAnEarlyEnd) {
  std::vector<StateTrajectory> t = {StateTrajectory::Random(5, 3), StateTrajectory::Random(1, 3),
                                    StateTrajectory::Random(4, 3)};
  const learn::ExpertTransitions e = learn::ExpertTransitions::of(t, 5);
  ASSERT_EQ(e.size(), 4 + 0 + 3);
  EXPECT_EQ(e.s.row(0), t[0].row(0));
  EXPECT_EQ(e.s_next.row(3), t[0].row(4));
  EXPECT_EQ(e.s.row(4), t[2].row(0));
  EXPECT_EQ(e.s_next.row(6), t[2].row(3));
  // the 5-state trajectory reached the limit; the 4-state one ended early
  EXPECT_EQ(e.terminal.sum(), 1.0);
  EXPECT_EQ(e.terminal[6], 1.0);
  EXPECT_THROW(learn::ExpertTransitions::of({StateTrajectory::Random(1, 3)}, 5), std::invalid_argument);
  EXPECT_THROW(learn::ExpertTransitions::of({StateTrajectory::Random(3, 3), StateTrajectory::Random(3, 2)}, 5),
               std::invalid_argument);
}

TEST(AdversarialReward, GailRewardIsSoftplusOfTheLogitOnTheStandardisedPair) {
  learn::AdversarialConfig c;
  c.hidden = {6, 5};
  const Eigen::VectorXd mean = Eigen::VectorXd::LinSpaced(4, -1, 1), scale = Eigen::VectorXd::Constant(4, 2.0);
  const learn::AdversarialReward r(learn::LearnerKind::Gail, c, 0.99, mean, scale, 3);
  EXPECT_EQ(r.parameterCount(), 8 * 6 + 6 + 6 * 5 + 5 + 5 + 1);
  const rl::DiscriminatorFile f = r.toFile(false);
  rl::GailDiscriminator d(8, c.hidden, 1e-3, 0.0, 0);
  d.params() = f.params;
  const RowMatrixXd s = RowMatrixXd::Random(5, 4), sn = RowMatrixXd::Random(5, 4) * 30.0;  // some clipped
  const Eigen::VectorXd got = r.transitionReward(s, sn, Eigen::VectorXd::Zero(5));
  for (int i = 0; i < 5; ++i) {
    RowMatrixXd x(1, 8);
    x << standardise(s.row(i).transpose(), f).transpose(), standardise(sn.row(i).transpose(), f).transpose();
    EXPECT_NEAR(got[i], rl::softplus(d.logits(x)[0]), 1e-12) << i;
    EXPECT_GT(got[i], 0.0);
  }
  // a trajectory's return is the sum over its pairs; the last state gets 0
  const StateTrajectory t = RowMatrixXd::Random(6, 4);
  const Eigen::VectorXd per_state = r.stateRewards(t);
  EXPECT_EQ(per_state[5], 0.0);
  EXPECT_NEAR(r.trajectoryReturn(t),
              r.transitionReward(t.topRows(5), t.bottomRows(5), Eigen::VectorXd::Zero(5)).sum(), 1e-12);
  EXPECT_THROW(r.transitionReward(RowMatrixXd::Random(2, 3), RowMatrixXd::Random(2, 3), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
}

TEST(AdversarialReward, AirlRecoversGAndItsLearnerRewardIsF) {
  learn::AdversarialConfig c;
  c.hidden = {7};
  const Eigen::VectorXd mean = Eigen::VectorXd::Zero(3), scale = Eigen::VectorXd::Ones(3);
  const auto rp = std::make_shared<const learn::AdversarialReward>(learn::LearnerKind::Airl, c, 0.9, mean, scale, 5);
  const learn::AdversarialReward& r = *rp;
  const rl::DiscriminatorFile f = r.toFile(false);
  rl::AirlDiscriminator d(3, c.hidden, 0.9, 1e-3, 0.0, 0);
  d.params() = f.params;
  const StateTrajectory t = RowMatrixXd::Random(4, 3);
  EXPECT_NEAR(r.trajectoryReturn(t), d.g(t).sum(), 1e-12);  // the recovered reward g(s)
  const learn::TrajectoryReward tr = learn::trajectoryReward(rp, "hopper");
  EXPECT_NEAR(tr.trajectory_return(t), d.g(t).sum(), 1e-12);
  EXPECT_NE(tr.return_form.find("g(s)"), std::string::npos) << tr.return_form;  // named in evaluation.yaml
  const RowMatrixXd s = RowMatrixXd::Random(3, 3), sn = RowMatrixXd::Random(3, 3);
  Eigen::VectorXd term(3);
  term << 0, 1, 0;
  const rl::AirlBatch b{s, sn, term, Eigen::VectorXd::Zero(3)};
  const Eigen::VectorXd want = d.f(b);
  const Eigen::VectorXd got = r.transitionReward(s, sn, term);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-12);
  // at the terminal pair h(s') is dropped: f = g(s) - h(s) whatever s' is
  const rl::AirlBatch b2{s, RowMatrixXd::Random(3, 3), term, Eigen::VectorXd::Zero(3)};
  EXPECT_NEAR(d.f(b2)[1], got[1], 1e-12);
}

TEST(AdversarialReward, FileRoundTripGivesTheSameRewardAndBadFilesAreNamed) {
  learn::AdversarialConfig c;
  c.hidden = {5};
  learn::AdversarialReward r(learn::LearnerKind::Gail, c, 0.99, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2), 1);
  // one training step so that the optimiser has a state
  learn::ExpertTransitions e{RowMatrixXd::Random(8, 2), RowMatrixXd::Random(8, 2), Eigen::VectorXd::Zero(8)};
  learn::ExpertTransitions l{RowMatrixXd::Random(8, 2) + RowMatrixXd::Ones(8, 2),
                             RowMatrixXd::Random(8, 2), Eigen::VectorXd::Zero(8)};
  r.update(e, l, {}, {});
  const std::string dir = tempDir("file");
  r.toFile(true).save(dir + "/d.bin");
  const learn::AdversarialReward back = learn::AdversarialReward::load(dir + "/d.bin");
  EXPECT_EQ(back.kind(), learn::LearnerKind::Gail);
  EXPECT_EQ(back.transitionReward(e.s, e.s_next, e.terminal), r.transitionReward(e.s, e.s_next, e.terminal));
  const rl::DiscriminatorFile f = rl::DiscriminatorFile::load(dir + "/d.bin");
  EXPECT_EQ(f.adam_steps, 1);
  EXPECT_EQ(f.adam_m.size(), f.params.size());
  // restore() into a trainable reward keeps the optimiser state
  learn::AdversarialReward fresh(learn::LearnerKind::Gail, c, 0.99, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2), 9);
  fresh.restore(f);
  EXPECT_EQ(fresh.toFile(true).adam_m, f.adam_m);
  learn::AdversarialConfig other = c;
  other.hidden = {6};
  learn::AdversarialReward wrong(learn::LearnerKind::Gail, other, 0.99, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2), 9);
  EXPECT_THROW(wrong.restore(f), std::invalid_argument);
  // a truncated file: an error naming it
  const std::string data = io::readFile(dir + "/d.bin");
  io::writeFileAtomic(dir + "/cut.bin", data.substr(0, data.size() / 2));
  try {
    learn::AdversarialReward::load(dir + "/cut.bin");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& ex) {
    EXPECT_NE(std::string(ex.what()).find("cut.bin"), std::string::npos) << ex.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(AdversarialLearner, GailAndAirlWriteTheirRunDirectoryAndResume) {
  for (const auto kind : {learn::LearnerKind::Gail, learn::LearnerKind::Airl}) {
    const std::string name = learn::learnerKindNames().name(kind);
    SCOPED_TRACE(name);
    const std::string dir = tempDir("run_" + name);
    const auto expert = expertTrajectories(3, 60);
    {
      learn::AdversarialLearner l(tinyConfig(kind), expert, dir);
      EXPECT_EQ(l.resume(), 0);
      const learn::IterationRecord r = l.runIteration();
      EXPECT_EQ(r.iteration, 1);
      EXPECT_EQ(r.env_steps_iteration, 400);
      EXPECT_TRUE(std::isfinite(r.return_gt_mean));
      EXPECT_TRUE(std::isfinite(r.wasserstein) && r.wasserstein > 0);
      // rounds at 100, 200, 300 and 400 env steps, 3 steps each
      EXPECT_EQ(l.discriminatorHistory().back().steps, 12);
      EXPECT_TRUE(std::isfinite(r.grad_norm));  // the discriminator's loss
    }
    for (const char* f : {"policy.bin", "discriminator.bin", "discriminator.yaml", "discriminator.csv", "metrics.csv",
                          "settings.yaml", "checkpoint/state.yaml"})
      EXPECT_TRUE(io::fileExists(dir + "/" + f)) << f;
    const YAML::Node y = YAML::LoadFile(dir + "/discriminator.yaml");
    EXPECT_EQ(y["kind"].as<std::string>(), name);
    EXPECT_EQ(y["parameters"].as<int>(), learn::AdversarialReward::load(dir + "/discriminator.bin").parameterCount());
    EXPECT_EQ(YAML::LoadFile(dir + "/settings.yaml")["learner"].as<std::string>(), name);
    learn::AdversarialLearner l2(tinyConfig(kind), expert, dir);
    ASSERT_EQ(l2.resume(), 1);
    const learn::IterationRecord r2 = l2.runIteration();
    EXPECT_EQ(r2.iteration, 2);
    EXPECT_EQ(r2.env_steps_total, 600);
    EXPECT_TRUE(l2.finished());
    EXPECT_EQ(rows(dir + "/metrics.csv"), 3);        // header + 2 iterations, the first one kept
    EXPECT_EQ(rows(dir + "/discriminator.csv"), 3);
    EXPECT_EQ(l2.discriminatorHistory()[0].steps, 12);
    // another discriminator setting must not resume this run
    learn::RunConfig other = tinyConfig(kind);
    other.adversarial.lr = 1e-2;
    learn::AdversarialLearner l3(other, expert, dir);
    try {
      l3.resume();
      ADD_FAILURE() << "resumed with another adversarial.lr";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("adversarial.lr"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(AdversarialLearner, RefusesIrlKindAndExpertsOfAnotherTask) {
  const std::string dir = tempDir("bad");
  EXPECT_THROW(learn::AdversarialLearner(tinyConfig(learn::LearnerKind::Irl), expertTrajectories(2, 10), dir),
               std::invalid_argument);
  std::vector<StateTrajectory> wrong = {StateTrajectory::Random(10, 11)};
  EXPECT_THROW(learn::AdversarialLearner(tinyConfig(learn::LearnerKind::Gail), wrong, dir), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST(AdversarialConfig, ProfileSectionParsesAndIsRecorded) {
  const YAML::Node p = YAML::Load(
      "learner: airl\nirl: {iterations: 3}\nadversarial: {hidden: [32], updates: 7, lr: 0.001, airl_log_pi: false}\n"
      "tasks: {hopper: {adversarial: {updates: 9}}}\n");
  const learn::RunConfig c = learn::RunConfig::fromYaml(p, "half_cheetah");
  EXPECT_EQ(c.learner, learn::LearnerKind::Airl);
  EXPECT_EQ(c.adversarial.hidden, std::vector<int>{32});
  EXPECT_EQ(c.adversarial.updates, 7);
  EXPECT_FALSE(c.adversarial.airl_log_pi);
  EXPECT_TRUE(learn::RunConfig::fromYaml(YAML::Load("irl: {iterations: 3}"), "hopper").adversarial.airl_log_pi);
  EXPECT_EQ(learn::RunConfig::fromYaml(p, "hopper").adversarial.updates, 9);
  bool recorded = false;
  for (const auto& [k, v] : c.settings())
    if (k == "learner") recorded = v == "airl";
  EXPECT_TRUE(recorded);
  try {
    learn::RunConfig::fromYaml(YAML::Load("learner: gan"), "half_cheetah");
    ADD_FAILURE() << "accepted learner gan";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("learner"), std::string::npos) << e.what();
  }
  // the older name, adversarial.kind, still sets it (deprecated)
  EXPECT_EQ(learn::RunConfig::fromYaml(YAML::Load("adversarial: {kind: gail}"), "half_cheetah").learner,
            learn::LearnerKind::Gail);
  EXPECT_THROW(learn::RunConfig::fromYaml(YAML::Load("adversarial: {updates: -1}"), "half_cheetah"),
               std::invalid_argument);
  EXPECT_THROW(learn::RunConfig::fromYaml(YAML::Load("adversarial: {batch: 3}"), "half_cheetah"),
               std::invalid_argument);
}

// Rounds happen when the env-step count crosses a multiple of update_every, also when the
// vectorised envs step past it (3 envs, rounds every 100 steps: at 102, 201, 300 and 402).
TEST(AdversarialLearner, RoundsFollowTheEnvStepsWhateverTheEnvCount) {
  const std::string dir = tempDir("rounds");
  learn::RunConfig c = tinyConfig(learn::LearnerKind::Gail);
  c.train.num_envs = 3;
  c.iterations = 1;
  learn::AdversarialLearner l(c, expertTrajectories(2, 40), dir);
  const learn::IterationRecord r = l.runIteration();
  EXPECT_EQ(r.env_steps_iteration, 402);
  EXPECT_EQ(l.discriminatorHistory().back().steps, 4 * c.adversarial.updates);
  std::filesystem::remove_all(dir);
}

// The ground-truth reference (learn/ground_truth.h): the same loop, SAC on the task's reward, no network.
TEST(AdversarialLearner, GroundTruthReferenceRunsTheSameLoopWithoutANetwork) {
  const std::string dir = tempDir("gt");
  learn::RunConfig c = tinyConfig(learn::LearnerKind::GroundTruth);
  c.iterations = 1;
  learn::GroundTruthLearner l(c, expertTrajectories(2, 40), dir);
  EXPECT_EQ(l.rewardModel(), nullptr);
  const learn::IterationRecord r = l.runIteration();
  EXPECT_EQ(r.env_steps_iteration, 400);
  EXPECT_EQ(r.learning_rate, 0.0);  // no discriminator, no discriminator step
  EXPECT_TRUE(std::isnan(r.grad_norm));
  EXPECT_TRUE(std::isfinite(r.wasserstein));
  EXPECT_TRUE(io::fileExists(dir + "/policy.bin"));
  EXPECT_TRUE(io::fileExists(dir + "/metrics.csv"));
  EXPECT_FALSE(io::fileExists(dir + "/discriminator.bin"));
  EXPECT_EQ(YAML::LoadFile(dir + "/settings.yaml")["learner"].as<std::string>(), "ground_truth");
  // its checkpoint keeps the adversarial learners' form (older checkpoints resume, and it resumes
  // in an older treward): no discriminator, the discriminator's history columns at 0
  const YAML::Node st = YAML::LoadFile(dir + "/checkpoint/state.yaml");
  EXPECT_EQ(st["discriminator"].as<std::string>(), "none");
  EXPECT_TRUE(st["rng"].IsScalar());
  const auto cols = st["history_columns"].as<std::vector<std::string>>();
  ASSERT_EQ(cols.size(), st["history"][0].size());
  EXPECT_EQ(cols.back(), "discriminator_reward_learner");
  EXPECT_EQ(st["history"][0][cols.size() - 6].as<double>(), 0.0);
  EXPECT_EQ(learn::GroundTruthLearner(c, expertTrajectories(2, 40), dir).resume(), 1);
  // it is its own kind: the adversarial learner and the reference refuse each other's kind
  EXPECT_THROW(learn::AdversarialLearner(c, expertTrajectories(2, 40), dir), std::invalid_argument);
  EXPECT_THROW(learn::GroundTruthLearner(tinyConfig(learn::LearnerKind::Gail), expertTrajectories(2, 40), dir),
               std::invalid_argument);
  std::filesystem::remove_all(dir);
}

// AIRL with adversarial.airl_log_pi false: the logit is f(s, s') alone, so the discriminator's
// steps and its recorded settings differ from the AIRL form's, and the run still learns.
TEST(AdversarialLearner, AirlWithoutLogPiRunsOnFAloneAndIsRecorded) {
  const auto expert = expertTrajectories(3, 60);
  std::vector<double> losses;
  for (const bool log_pi : {true, false}) {
    const std::string dir = tempDir(log_pi ? "airl_logpi" : "airl_f_only");
    learn::RunConfig c = tinyConfig(learn::LearnerKind::Airl);
    c.iterations = 1;
    c.adversarial.airl_log_pi = log_pi;
    learn::AdversarialLearner l(c, expert, dir);
    const learn::IterationRecord r = l.runIteration();
    EXPECT_TRUE(std::isfinite(r.grad_norm));
    EXPECT_EQ(l.discriminatorHistory().back().steps, 12);
    losses.push_back(l.discriminatorHistory().back().loss);
    EXPECT_EQ(YAML::LoadFile(dir + "/settings.yaml")["adversarial.airl_log_pi"].as<bool>(), log_pi);
    std::filesystem::remove_all(dir);
  }
  EXPECT_NE(losses[0], losses[1]);  // the log pi term changes the discriminator's loss
}
