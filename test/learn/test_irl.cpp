// Tests of the learn layer: IRL update rule, feature-matching gradient, relabelled replay in
// the trainer, run directory and resume.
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
#include "treward/core/io.h"
#include "treward/learn/irl.h"
#include "treward/learn/learning_job.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_dir.h"
#include "treward/learn/sac_trainer.h"

using namespace treward;

namespace {

std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "treward_learn_" + name + "_" + std::to_string(::getpid());
  core::makeDirectories(d);
  return d;
}

// A 3-term reward on HalfCheetah's 17-dim state (rootx_vel, rootz_vel^2, rooty*bthigh).
core::RewardModel cheetahModel() {
  std::vector<core::Monomial> m = {core::Monomial::fromFactors({8}), core::Monomial::fromFactors({9, 9}),
                                   core::Monomial::fromFactors({1, 2})};
  Eigen::VectorXd w(3);
  w << 0.5, -0.2, 0.1;
  return core::RewardModel("half_cheetah", {}, core::Normalizer::identity(17), m, w);
}

learn::IrlConfig tinyConfig() {
  learn::IrlConfig c;  // the paper's IRL settings (the recipe's defaults need expert states)
  c.learning_rate = 0.05;
  c.lr_decay = 0.985;
  c.deterministic_rollouts = true;
  c.precondition = false;
  c.expert_reset_prob = 0.0;
  c.iterations = 2;
  c.rollouts = 2;
  c.sac_steps_first = 400;
  c.sac_steps_per_iteration = 200;
  c.train.task = "half_cheetah";
  c.train.num_envs = 2;
  c.train.learning_starts = 100;
  c.train.updates_per_transition = 0.25;
  c.train.buffer_capacity = 5000;
  c.train.max_episode_steps = 100;
  c.train.sac.hidden = {16, 16};
  c.train.sac.batch_size = 32;
  return c;
}

}  // namespace

TEST(IrlUpdate, GradientAscentWithDecay) {
  learn::IrlConfig c;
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
  learn::IrlConfig c;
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
  learn::IrlConfig c;
  const Eigen::VectorXd g = learn::irlGradient(mu_e, mu_a, c, 60.0);
  EXPECT_EQ(g.norm(), 0.0);
  learn::IrlUpdateState st;
  EXPECT_EQ(learn::irlUpdate(m.weights(), g, c, 1, st), m.weights());
  // Per-state scaling divides the summed gradient by the expert length.
  const Eigen::VectorXd g2 = learn::irlGradient(mu_e, Eigen::VectorXd::Zero(3), c, 60.0);
  EXPECT_NEAR((g2 * 60.0 - mu_e).norm(), 0.0, 1e-12);
  // Mean and discounted expectations are per-state already: never divided again.
  for (const auto kind : {core::ExpectationKind::Mean, core::ExpectationKind::Discounted}) {
    learn::IrlConfig cm;
    cm.expectation.kind = kind;
    const Eigen::VectorXd g3 = learn::irlGradient(mu_e, Eigen::VectorXd::Zero(3), cm, 60.0);
    EXPECT_NEAR((g3 - mu_e).norm(), 0.0, 1e-12) << core::toString(kind);
  }
}

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(testing::TempDir()) + "/treward_" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

// Defaults (the recipe) < profile (with its base chain) < task file < the profile's tasks.<task>.
TEST(IrlConfig, LayersOfProfileBaseAndTaskFile) {
  const std::string base = writeTemp("base_profile.yaml", "irl: {iterations: 5, learning_rate: 0.3}\nsac: {lr: 0.001}\n");
  const std::string derived = writeTemp(
      "derived_profile.yaml",
      "base: treward_base_profile.yaml\nirl: {iterations: 7}\ntasks: {hopper: {irl: {rollouts: 9}}}\n");
  const std::string task = writeTemp("task.yaml", "irl: {learning_rate: 0.35, rollouts: 3}\nsac: {terminate_when_unhealthy: true}\n");
  const learn::IrlConfig c = learn::IrlConfig::fromFile(derived, "hopper", task);
  EXPECT_EQ(c.iterations, 7);                     // the derived profile over its base
  EXPECT_DOUBLE_EQ(c.train.sac.lr, 0.001);        // from the base
  EXPECT_DOUBLE_EQ(c.learning_rate, 0.35);        // the task file over the profiles
  EXPECT_EQ(c.rollouts, 9);                       // the profile's tasks.hopper over the task file
  EXPECT_TRUE(c.train.terminate_when_unhealthy);  // the task file
  EXPECT_EQ(c.train.buffer_capacity, 400000u);    // the recipe's default
  // the merged profile alone (what a sweep sends its runs): the base's keys under the derived
  // file's, no base: key
  const YAML::Node m = learn::IrlConfig::mergedProfile(derived);
  EXPECT_FALSE(m["base"]);
  EXPECT_EQ(m["irl"]["iterations"].as<int>(), 7);
  EXPECT_DOUBLE_EQ(m["irl"]["learning_rate"].as<double>(), 0.3);
  EXPECT_DOUBLE_EQ(m["sac"]["lr"].as<double>(), 0.001);
  EXPECT_EQ(m["tasks"]["hopper"]["irl"]["rollouts"].as<int>(), 9);
  EXPECT_EQ(learn::IrlConfig::fromYaml(m, "hopper", core::TaskFile::load(task).get()).settings(), c.settings());
  // the recipe is the default: the shipped standard profile adds nothing to it
  const std::string root = std::string(TREWARD_TEST_DIR) + "/../config/";
  EXPECT_EQ(learn::IrlConfig::fromFile(root + "profiles/standard.yaml", "half_cheetah").settings(),
            [] {
              learn::IrlConfig d;
              d.train.task = "half_cheetah";
              return d.settings();
            }());
  // a task file's bad key names that file; a base cycle is refused
  const std::string bad_task = writeTemp("bad_task.yaml", "sac: {lr: fast}\n");
  try {
    learn::IrlConfig::fromFile(base, "hopper", bad_task);
    ADD_FAILURE() << "a bad task-file value was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(bad_task + ": sac.lr: expects a number"), std::string::npos) << e.what();
  }
  const std::string a = writeTemp("cycle_a.yaml", "base: treward_cycle_b.yaml\n");
  writeTemp("cycle_b.yaml", "base: treward_cycle_a.yaml\n");
  EXPECT_THROW(learn::IrlConfig::fromFile(a, "hopper"), std::invalid_argument);
  // an older profile's irl.expectation must agree with the selection's
  const learn::IrlConfig old = learn::IrlConfig::fromYaml(YAML::Load("irl: {expectation: mean}"), "hopper");
  core::SelectionRecord sel;
  sel.expectation.kind = core::ExpectationKind::Sum;
  EXPECT_THROW(learn::configForSelection(old, sel), std::invalid_argument);
  sel.expectation.kind = core::ExpectationKind::Mean;
  EXPECT_EQ(learn::configForSelection(old, sel).expectation.kind, core::ExpectationKind::Mean);
}

TEST(IrlConfig, RobotEpisodeLengthAndDemoResetsAreTheTaskFilesDefaults) {
  const YAML::Node profile = YAML::Load("irl: {expert_reset_prob: 0.5}\nsac: {max_episode_steps: 1000}");
  const YAML::Node robot = YAML::Load("robot: {model: x.urdf, episode_steps: 120, reset: {demos: 0.25}}");
  const core::TaskFile robot_file = core::TaskFile::fromYaml(robot, "");
  learn::IrlConfig c = learn::IrlConfig::fromYaml(profile, "my_robot", &robot_file);
  EXPECT_EQ(c.train.max_episode_steps, 120);  // the robot's episode over the profile's
  EXPECT_DOUBLE_EQ(c.expert_reset_prob, 0.25);
  const YAML::Node both =
      YAML::Load("robot: {episode_steps: 120, reset: {demos: 0.25}}\nirl: {expert_reset_prob: 0.1}");
  const core::TaskFile both_file = core::TaskFile::fromYaml(both, "");
  EXPECT_DOUBLE_EQ(learn::IrlConfig::fromYaml(profile, "my_robot", &both_file).expert_reset_prob, 0.1);  // irl: wins
  EXPECT_DOUBLE_EQ(learn::IrlConfig::fromYaml(profile, "my_robot").expert_reset_prob, 0.5);       // no robot
  const core::TaskFile bad = core::TaskFile::fromYaml(YAML::Load("robot: {reset: {demos: 2}}"), "");
  EXPECT_THROW(learn::IrlConfig::fromYaml(profile, "r", &bad), std::invalid_argument);
}

// A field's range is written once (rl::SacConfig's kTauRange ...): a profile and a config built
// in code refuse the same values with the same range.
TEST(IrlConfig, RangesAreWrittenOnceForProfilesAndCode) {
  auto profileError = [](const std::string& yaml) {
    try {
      learn::IrlConfig::fromYaml(YAML::Load(yaml), "hopper");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto codeError = [](const std::function<void(rl::SacConfig&)>& set) {
    rl::SacConfig c;
    c.obs_dim = 3;
    c.act_dim = 1;
    set(c);
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(profileError("sac: {tau: 0}").find("sac.tau: expects a number in (0, 1], got '0'"), std::string::npos)
      << profileError("sac: {tau: 0}");
  EXPECT_NE(codeError([](rl::SacConfig& c) { c.tau = 0; }).find("in (0, 1]"), std::string::npos);
  EXPECT_EQ(profileError("sac: {tau: 1}"), "");
  EXPECT_NE(profileError("sac: {lr: 0}").find("sac.lr: expects a number > 0"), std::string::npos)
      << profileError("sac: {lr: 0}");
  EXPECT_NE(codeError([](rl::SacConfig& c) { c.lr = 0; }).find("> 0"), std::string::npos);
  EXPECT_NE(profileError("sac: {init_alpha: 0}").find("sac.init_alpha: expects a number > 0"), std::string::npos);
  EXPECT_NE(codeError([](rl::SacConfig& c) { c.init_alpha = 0; }).find("> 0"), std::string::npos);
  EXPECT_NE(profileError("sac: {gamma: 1.5}").find("sac.gamma: expects a number in [0, 1]"), std::string::npos);
  EXPECT_NE(codeError([](rl::SacConfig& c) { c.gamma = 1.5; }).find("in [0, 1]"), std::string::npos);
  EXPECT_EQ(codeError([](rl::SacConfig&) {}), "");
  // the IRL's own: the key table alone
  EXPECT_NE(profileError("irl: {learning_rate: 0}").find("irl.learning_rate: expects a number > 0"), std::string::npos);
  EXPECT_NE(profileError("irl: {lr_decay: 0}").find("irl.lr_decay: expects a number in (0, 1]"), std::string::npos);
  EXPECT_EQ(profileError("irl: {lr_decay: 1}"), "");
  EXPECT_NE(profileError("irl: {iterations: 0}").find("irl.iterations: expects an integer in [1, "), std::string::npos);
}

TEST(IrlConfig, ProfileYamlAndErrors) {
  const YAML::Node p = YAML::Load(
      "irl: {iterations: 3, learning_rate: 0.1, update: adam}\n"
      "sac: {batch_size: 64, num_envs: 2}\n"
      "tasks: {hopper: {irl: {learning_rate: 0.2}}}\n");
  const learn::IrlConfig c = learn::IrlConfig::fromYaml(p, "hopper");
  EXPECT_EQ(c.iterations, 3);
  EXPECT_DOUBLE_EQ(c.learning_rate, 0.2);
  EXPECT_EQ(c.update, learn::IrlUpdate::Adam);
  EXPECT_EQ(c.train.sac.batch_size, 64);
  EXPECT_FALSE(c.train.terminate_when_unhealthy);
  EXPECT_THROW(learn::IrlConfig::fromYaml(YAML::Load("irl: {iteratons: 3}"), "hopper"), std::invalid_argument);
  EXPECT_THROW(learn::IrlConfig::fromYaml(YAML::Load("irl: {update: newton}"), "hopper"), std::invalid_argument);
  EXPECT_THROW(learn::IrlConfig::fromYaml(YAML::Load("irl: {iterations: 0}"), "hopper"), std::invalid_argument);
  const std::string root = std::string(TREWARD_TEST_DIR) + "/../config/";
  for (const char* f : {"quick.yaml", "paper.yaml", "standard.yaml", "long.yaml", "experiments/quick_adam_30x5k.yaml",
                        "experiments/standard_775k.yaml"})
    for (const char* t : {"half_cheetah", "hopper", "walker2d", "ant"})
      EXPECT_NO_THROW(learn::IrlConfig::fromFile(root + "profiles/" + f, t, root + "tasks/" + t + ".yaml"))
          << f << " " << t;
}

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

TEST(IrlLearner, RewardNormalizationDividesSacRewardByItsStdOnTheExpertStates) {
  EXPECT_EQ(learn::IrlConfig::fromYaml(YAML::Load("{}"), "ant").sac_reward_normalization,
            learn::SacRewardNormalization::None);
  EXPECT_EQ(learn::IrlConfig::fromYaml(YAML::Load("sac: {reward_normalization: expert_std}"), "ant")
                .sac_reward_normalization,
            learn::SacRewardNormalization::ExpertStd);
  EXPECT_THROW(learn::IrlConfig::fromYaml(YAML::Load("sac: {reward_normalization: median}"), "ant"),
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

  learn::IrlConfig c = tinyConfig();
  c.iterations = 2;
  c.sac_reward_normalization = learn::SacRewardNormalization::ExpertStd;
  const std::string dir = tempDir("reward_normalization");
  learn::IrlInputs in{m, Eigen::VectorXd::Constant(3, 5.0), 100.0, states};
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
  learn::IrlInputs bare{m, Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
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
  // Expert states only feed the Wasserstein column of metrics.csv.
  learn::IrlInputs in{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, RowMatrixXd::Random(40, 17)};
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
  const core::RewardModel after1 = core::loadRewardModelYaml(dir + "/reward_iter_001.yaml");
  learn::IrlLearner l2(tinyConfig(), in, dir);
  ASSERT_EQ(l2.resume(), 1);
  EXPECT_EQ(l2.model().weights(), after1.weights());
  const learn::IterationRecord r2 = l2.runIteration();
  EXPECT_EQ(r2.iteration, 2);
  EXPECT_TRUE(l2.finished());
  const core::RewardModel final_model = core::loadRewardModelYaml(dir + "/reward.yaml");
  EXPECT_EQ(final_model.revision(), 2u);
  EXPECT_EQ(final_model.numTerms(), 3);
  EXPECT_NO_THROW(core::loadRewardModelYaml(dir + "/reward_iter_002.yaml"));
  // sac.threads 0 (the default: auto) is recorded as the count the run used, never as 0
  ASSERT_EQ(tinyConfig().train.sac.threads, 0);
  const YAML::Node settings = YAML::LoadFile(dir + "/settings.yaml");
  EXPECT_EQ(settings["sac.threads"].as<int>(), rl::SacConfig::autoThreads());
  std::ifstream metrics(dir + "/metrics.csv");
  std::vector<std::string> mrows;
  for (std::string l; std::getline(metrics, l);) mrows.push_back(l);
  ASSERT_EQ(mrows.size(), 3u);  // header + 2 iterations
  EXPECT_NE(mrows[0].find(",wasserstein"), std::string::npos) << mrows[0];
  for (int i = 1; i <= 2; ++i) {  // iteration 1's value survives the resume
    const double w = std::stod(mrows[i].substr(mrows[i].rfind(',') + 1));
    EXPECT_TRUE(std::isfinite(w) && w > 0) << mrows[i];
  }
  std::ifstream fe(dir + "/feature_expectations.csv");
  std::vector<std::string> rows;
  for (std::string l; std::getline(fe, l);) rows.push_back(l);
  ASSERT_EQ(rows.size(), 4u);  // header, mu_e, and mu_a + theta of iteration 2 (1 was resumed)
  EXPECT_EQ(rows[0].rfind("iteration,quantity,s8,s9^2,s1*s2", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("0,mu_e,5,5,5", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("2,mu_a,", 0), 0u) << rows[2];
  // A different selection must not resume from this directory.
  learn::IrlInputs other{cheetahModel(), Eigen::VectorXd::Constant(3, 7.0), 100.0, {}};
  learn::IrlLearner l3(tinyConfig(), other, dir);
  EXPECT_THROW(l3.resume(), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(IrlLearner, ResumeRefusesAnotherConfigurationNamingTheKey) {
  const std::string dir = tempDir("resume_cfg");
  learn::IrlInputs in{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
  learn::IrlConfig c = tinyConfig();
  c.wasserstein_states = 0;
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
  }
  learn::IrlConfig lr = c;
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
  learn::IrlConfig env = c;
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
  learn::IrlInputs other{core::RewardModel("half_cheetah", {}, core::Normalizer::identity(17), mono, m.weights()),
                         in.mu_e, 100.0, {}};
  learn::IrlLearner l4(c, other, dir);
  try {
    l4.resume();
    FAIL() << "a checkpoint of another selection was resumed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("term 3"), std::string::npos) << e.what();
  }
  // More iterations (extending the run) and other thread counts resume.
  learn::IrlConfig longer = c;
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
  learn::IrlInputs in{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
  learn::IrlConfig c = tinyConfig();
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
  learn::IrlConfig other = c;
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
    if (e.is_regular_file()) out[e.path().string()] = core::readFile(e.path().string());
  return out;
}
}  // namespace

// Issue 28: learn::checkResume() is the whole resume check and writes nothing, so the CLI and
// irl_learner can refuse a resume before anything in the run directory changes.
TEST(IrlLearner, CheckResumeRefusesWithoutTouchingTheRunDirectory) {
  const std::string dir = tempDir("check_resume");
  learn::IrlInputs in{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
  learn::IrlConfig c = tinyConfig();
  c.wasserstein_states = 0;
  EXPECT_EQ(learn::checkResume(dir, c, &in), 0);  // nothing to resume yet
  {
    learn::IrlLearner l(c, in, dir);
    l.runIteration();
  }
  const auto before = treeOf(dir);
  EXPECT_EQ(learn::checkResume(dir, c, &in), 1);
  EXPECT_EQ(learn::checkResume(dir, c, nullptr), 1);
  learn::IrlConfig other = c;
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
  learn::IrlConfig penalty = c;
  penalty.train.action_penalty = 0.5;
  EXPECT_THROW(learn::checkResume(dir, penalty, &in), std::runtime_error);
  EXPECT_EQ(treeOf(dir), before);
  std::filesystem::remove_all(dir);
}

TEST(IrlLearner, StopFlagEndsAnIterationWithinASecondAndTheCheckpointResumes) {
  const std::string dir = tempDir("stop");
  learn::IrlInputs in{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
  learn::IrlConfig c = tinyConfig();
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

TEST(RunDir, FreshRefusesAPreviousRunOverwriteRemovesOnlyItsOutputs) {
  const std::string dir = tempDir("rundir");
  EXPECT_NO_THROW(learn::prepareRunDir(dir + "/new", learn::RunDirPolicy::Fresh, "--resume", "--overwrite"));
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/new"));
  for (const char* f : {"/reward.yaml", "/reward_iter_001.yaml", "/reward_iter_002.yaml", "/metrics.csv", "/demo.log",
                        "/notes.txt"})
    std::ofstream(dir + f) << "x\n";
  core::makeDirectories(dir + "/checkpoint");
  std::ofstream(dir + "/checkpoint/state.yaml") << "x\n";
  EXPECT_EQ(learn::previousRunOutputs(dir),
            (std::vector<std::string>{"checkpoint", "metrics.csv", "reward.yaml", "reward_iter_001.yaml",
                                      "reward_iter_002.yaml"}));
  try {
    learn::prepareRunDir(dir, learn::RunDirPolicy::Fresh, "--resume", "--overwrite");
    FAIL() << "a directory with a previous run was accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    for (const char* want : {"holds a previous run", "checkpoint/", "2 reward_iter_*.yaml", "--resume", "--overwrite"})
      EXPECT_NE(m.find(want), std::string::npos) << want << " in: " << m;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/reward.yaml"));  // refused: nothing removed
  learn::prepareRunDir(dir, learn::RunDirPolicy::Resume, "--resume", "--overwrite");
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint/state.yaml"));
  learn::prepareRunDir(dir, learn::RunDirPolicy::Overwrite, "--resume", "--overwrite");
  EXPECT_TRUE(learn::previousRunOutputs(dir).empty());
  EXPECT_TRUE(std::filesystem::exists(dir + "/demo.log"));  // not an IRL output: kept
  EXPECT_TRUE(std::filesystem::exists(dir + "/notes.txt"));
  // status.yaml round trip, with a message that needs quoting
  learn::writeRunStatus(dir, {"failed", "IRL failed: \"x\": bad\nvalue", 3, 12});
  const learn::RunStatus st = learn::readRunStatus(dir);
  EXPECT_EQ(st.state, "failed");
  EXPECT_EQ(st.message, "IRL failed: \"x\": bad\nvalue");
  EXPECT_EQ(st.completed_iterations, 3);
  EXPECT_EQ(st.iterations, 12);
  EXPECT_THROW(learn::readRunStatus(dir + "/new"), std::runtime_error);
  // every kind's files count as a run's: an earlier GAIL run's network, an IRL run's induced
  // terms, the progress file and any evaluation file; overwrite removes them all
  for (const char* f : {"/discriminator.bin", "/discriminator.yaml", "/discriminator.csv", "/induction.yaml",
                        "/progress.yaml", "/evaluation_paper.yaml"})
    std::ofstream(dir + f) << "x\n";
  EXPECT_EQ(learn::previousRunOutputs(dir).size(), 7u);  // the six and status.yaml
  learn::prepareRunDir(dir, learn::RunDirPolicy::Overwrite, "--resume", "--overwrite");
  EXPECT_TRUE(learn::previousRunOutputs(dir).empty());
  EXPECT_TRUE(std::filesystem::exists(dir + "/notes.txt"));
  EXPECT_EQ(learn::run_files::rewardIter(7), "reward_iter_007.yaml");
  std::filesystem::remove_all(dir);
}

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

TEST(IrlUpdate, PreconditionedStepAndWeightBound) {
  learn::IrlConfig c;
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

TEST(IrlConfig, NewLeversParseAndValidate) {
  const YAML::Node p = YAML::Load(
      "irl: {precondition: true, weight_bound: 3, expert_reset_prob: 0.5, sac_reset_every: 10, "
      "sac_reset_updates: 2000}\n");
  const learn::IrlConfig c = learn::IrlConfig::fromYaml(p, "half_cheetah");
  EXPECT_TRUE(c.precondition);
  EXPECT_DOUBLE_EQ(c.weight_bound, 3.0);
  EXPECT_DOUBLE_EQ(c.expert_reset_prob, 0.5);
  EXPECT_EQ(c.sac_reset_every, 10);
  EXPECT_EQ(c.sac_reset_updates, 2000);
  const learn::IrlConfig a = learn::IrlConfig::fromYaml(
      YAML::Load("sac: {terminate_when_unhealthy: true, absorbing_termination: true}"), "hopper");
  EXPECT_TRUE(a.train.terminate_when_unhealthy && a.train.absorbing_termination);
  const learn::IrlConfig s = learn::IrlConfig::fromYaml(
      YAML::Load("sac: {action_penalty: 0.5, target_entropy: -16, init_alpha: 0.1}"), "ant");
  EXPECT_DOUBLE_EQ(s.train.action_penalty, 0.5);
  EXPECT_DOUBLE_EQ(s.train.sac.target_entropy, -16.0);
  EXPECT_DOUBLE_EQ(s.train.sac.init_alpha, 0.1);
  EXPECT_TRUE(std::isnan(learn::IrlConfig::fromYaml(YAML::Load("{}"), "ant").train.sac.target_entropy));
  for (const char* bad : {"irl: {expert_reset_prob: 1.5}", "irl: {weight_bound: -1}", "irl: {sac_reset_every: -2}",
                          "sac: {absorbing_termination: true}", "sac: {action_penalty: -0.1}",
                          "sac: {init_alpha: 0}", "sac: {target_entropy: .inf}"})
    EXPECT_THROW(learn::IrlConfig::fromYaml(YAML::Load(bad), "half_cheetah"), std::invalid_argument) << bad;
  // resets need the expert states
  learn::IrlConfig r = tinyConfig();
  r.expert_reset_prob = 0.5;
  learn::IrlInputs in{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
  try {
    learn::IrlLearner l(r, in, tempDir("noexpert"));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--bag"), std::string::npos) << e.what();
  }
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
    for (int j = 0; j < 17; ++j)
      if (j != 8) EXPECT_NEAR(o[j], is0 ? expert(0, j) : expert(1, j), 1e-5) << i << "," << j;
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

namespace {
// Expert trajectories on HalfCheetah's 17-dim state that hold bshin (s3) at 3 rad, beyond its
// joint range, with a small spread: a learner cannot be there, so s3's gap is the largest.
std::vector<StateTrajectory> bshinExpert() {
  std::vector<StateTrajectory> t;
  for (int e = 0; e < 3; ++e) {
    StateTrajectory s = 0.3 * StateTrajectory::Random(60, 17);
    s.col(3) = Eigen::VectorXd::Constant(60, 3.0) + 0.05 * Eigen::VectorXd::Random(60);
    t.push_back(s);
  }
  return t;
}
}  // namespace

TEST(IrlConfig, InductionSectionParsesAndValidates) {
  const learn::IrlConfig off = learn::IrlConfig::fromYaml(YAML::Load("{}"), "ant");
  EXPECT_FALSE(off.induction.enabled());
  const learn::IrlConfig on = learn::IrlConfig::fromYaml(
      YAML::Load("induction: {every: 5, start: 3, per_step: 1, min_gap: 2.5, max_added: 4, max_terms: 24, "
                 "gap: pooled_std}"),
      "ant");
  EXPECT_TRUE(on.induction.enabled());
  EXPECT_EQ(on.induction.every, 5);
  EXPECT_EQ(on.induction.start, 3);
  EXPECT_EQ(on.induction.per_step, 1);
  EXPECT_DOUBLE_EQ(on.induction.min_gap, 2.5);
  EXPECT_EQ(on.induction.max_added, 4);
  EXPECT_EQ(on.induction.max_terms, 24);
  EXPECT_EQ(on.induction.gap, core::InductionGap::PooledStd);
  // the task file and the profile's tasks.<task> block may set it too
  const learn::IrlConfig task = learn::IrlConfig::fromYaml(YAML::Load("tasks: {ant: {induction: {every: 2}}}"), "ant");
  EXPECT_EQ(task.induction.every, 2);
  for (const char* bad : {"induction: {every: -1}", "induction: {per_step: 0}", "induction: {gap: median}",
                          "induction: {often: 3}"}) {
    try {
      learn::IrlConfig::fromYaml(YAML::Load(bad), "ant");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("induction."), std::string::npos) << bad << ": " << e.what();
    }
  }
  // recorded with the other settings (what a checkpoint compares on resume)
  bool found = false;
  for (const auto& [k, v] : on.settings())
    if (k == "induction.every") found = (v == "5");
  EXPECT_TRUE(found);
}

TEST(IrlLearner, InductionAddsTheTermTheLearnerLacksServesItAndResumeRestoresIt) {
  const std::string dir = tempDir("induction");
  learn::IrlConfig c = tinyConfig();
  c.iterations = 2;
  c.induction.every = 1;
  c.induction.start = 1;
  c.induction.per_step = 1;
  c.induction.min_gap = 3.0;
  const std::vector<StateTrajectory> expert = bshinExpert();
  core::SelectionRecord sel;
  sel.model = cheetahModel();
  sel.expectation = c.expectation;
  sel.mu_e = core::meanFeatureExpectation(sel.model.features(), sel.model.normalizer(), expert, sel.expectation);
  sel.expert_mean_length = 60;
  sel.scores.assign(3, 1.0);
  sel.feature_scale = Eigen::VectorXd::Ones(3);
  learn::IrlConfig c1 = c;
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
  EXPECT_EQ(core::loadRewardModelYaml(dir + "/reward.yaml").numTerms(), 4);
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
  learn::IrlConfig c = tinyConfig();
  c.induction.every = 1;
  c.induction.start = 1;
  learn::IrlInputs bare{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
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
  core::SelectionRecord sel;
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

TEST(Learner, CheckpointHistoryHasNamedColumnsAndOlderPositionalCheckpointsResume) {
  const std::string dir = tempDir("named_columns");
  learn::IrlInputs in{cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0, {}};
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
  // a checkpoint of an older version (history rows by position, -1 = not measured) resumes
  YAML::Node old = YAML::Clone(st);
  old.remove("history_columns");
  old.remove("kind");
  old["history"][0][10] = -1.0;  // the Wasserstein column, not measured
  std::ofstream(dir + "/checkpoint/state.yaml") << old << "\n";
  {
    learn::IrlLearner l2(tinyConfig(), in, dir);
    ASSERT_EQ(l2.resume(), 1);
    EXPECT_EQ(l2.history()[0].iteration, 1);
    EXPECT_EQ(l2.history()[0].terms, 3);
    EXPECT_TRUE(std::isnan(l2.history()[0].wasserstein));
    EXPECT_DOUBLE_EQ(l2.history()[0].return_gt_mean, st["history"][0][3].as<double>());
  }
  // ... but rows of a length no version wrote are refused, naming the way out
  YAML::Node odd = YAML::Clone(old);
  odd["history"][0].push_back(1.0);
  odd["history"][0].push_back(2.0);
  std::ofstream(dir + "/checkpoint/state.yaml") << odd << "\n";
  learn::IrlLearner l3(tinyConfig(), in, dir);
  try {
    l3.resume();
    FAIL() << "a checkpoint with 14-value rows was resumed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("14 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("start a new run"), std::string::npos) << e.what();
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
