// Tests of learn::RunConfig: profiles, their base chain, the task file's layer, ranges and the levers.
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

// Defaults (the recipe) < profile (with its base chain) < task file < the profile's tasks.<task>.
TEST(RunConfig, LayersOfProfileBaseAndTaskFile) {
  const std::string base = writeTemp("base_profile.yaml", "irl: {iterations: 5, learning_rate: 0.3}\nsac: {lr: 0.001}\n");
  const std::string derived = writeTemp(
      "derived_profile.yaml",
      "base: treward_base_profile.yaml\nirl: {iterations: 7}\ntasks: {hopper: {irl: {rollouts: 9}}}\n");
  const std::string task = writeTemp("task.yaml", "irl: {learning_rate: 0.35, rollouts: 3}\nsac: {terminate_when_unhealthy: true}\n");
  const learn::RunConfig c = learn::RunConfig::fromFile(derived, "hopper", io::TaskFile::load(task).get());
  EXPECT_EQ(c.iterations, 7);                     // the derived profile over its base
  EXPECT_DOUBLE_EQ(c.train.sac.lr, 0.001);        // from the base
  EXPECT_DOUBLE_EQ(c.learning_rate, 0.35);        // the task file over the profiles
  EXPECT_EQ(c.rollouts, 9);                       // the profile's tasks.hopper over the task file
  EXPECT_TRUE(c.train.terminate_when_unhealthy);  // the task file
  EXPECT_EQ(c.train.buffer_capacity, 400000u);    // the recipe's default
  // the merged profile alone (what a sweep sends its runs): the base's keys under the derived
  // file's, no base: key
  const YAML::Node m = learn::RunConfig::mergedProfile(derived);
  EXPECT_FALSE(m["base"]);
  EXPECT_EQ(m["irl"]["iterations"].as<int>(), 7);
  EXPECT_DOUBLE_EQ(m["irl"]["learning_rate"].as<double>(), 0.3);
  EXPECT_DOUBLE_EQ(m["sac"]["lr"].as<double>(), 0.001);
  EXPECT_EQ(m["tasks"]["hopper"]["irl"]["rollouts"].as<int>(), 9);
  EXPECT_EQ(learn::RunConfig::fromYaml(m, "hopper", io::TaskFile::load(task).get()).settings(), c.settings());
  // the recipe is the default: the shipped standard profile adds nothing to it
  const std::string root = std::string(TREWARD_TEST_DIR) + "/../config/";
  EXPECT_EQ(learn::RunConfig::fromFile(root + "profiles/standard.yaml", "half_cheetah").settings(),
            [] {
              learn::RunConfig d;
              d.train.task = "half_cheetah";
              return d.settings();
            }());
  // a task file's bad key names that file; a base cycle is refused
  const std::string bad_task = writeTemp("bad_task.yaml", "sac: {lr: fast}\n");
  try {
    learn::RunConfig::fromFile(base, "hopper", io::TaskFile::load(bad_task).get());
    ADD_FAILURE() << "a bad task-file value was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(bad_task + ": sac.lr: expects a number"), std::string::npos) << e.what();
  }
  const std::string a = writeTemp("cycle_a.yaml", "base: treward_cycle_b.yaml\n");
  writeTemp("cycle_b.yaml", "base: treward_cycle_a.yaml\n");
  EXPECT_THROW(learn::RunConfig::fromFile(a, "hopper"), std::invalid_argument);
  // irl.expectation is the selection's, not a run setting: refused, naming the key
  try {
    learn::RunConfig::fromYaml(YAML::Load("irl: {expectation: mean}"), "hopper");
    ADD_FAILURE() << "irl.expectation was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("irl.expectation: is not a run setting"), std::string::npos) << e.what();
  }
  // the IRL's expectation is the selection's
  io::SelectionRecord sel;
  sel.expectation.kind = core::ExpectationKind::Mean;
  EXPECT_EQ(learn::configForSelection(learn::RunConfig::fromYaml(YAML::Load("{}"), "hopper"), sel).expectation.kind,
            core::ExpectationKind::Mean);
}

TEST(RunConfig, RobotEpisodeLengthAndDemoResetsAreTheTaskFilesDefaults) {
  const YAML::Node profile = YAML::Load("irl: {expert_reset_prob: 0.5}\nsac: {max_episode_steps: 1000}");
  const YAML::Node robot = YAML::Load("robot: {model: x.urdf, episode_steps: 120, reset: {demos: 0.25}}");
  const io::TaskFile robot_file = io::TaskFile::fromYaml(robot, "");
  learn::RunConfig c = learn::RunConfig::fromYaml(profile, "my_robot", &robot_file);
  EXPECT_EQ(c.train.max_episode_steps, 120);  // the robot's episode over the profile's
  EXPECT_DOUBLE_EQ(c.expert_reset_prob, 0.25);
  const YAML::Node both =
      YAML::Load("robot: {episode_steps: 120, reset: {demos: 0.25}}\nirl: {expert_reset_prob: 0.1}");
  const io::TaskFile both_file = io::TaskFile::fromYaml(both, "");
  EXPECT_DOUBLE_EQ(learn::RunConfig::fromYaml(profile, "my_robot", &both_file).expert_reset_prob, 0.1);  // irl: wins
  EXPECT_DOUBLE_EQ(learn::RunConfig::fromYaml(profile, "my_robot").expert_reset_prob, 0.5);       // no robot
  const io::TaskFile bad = io::TaskFile::fromYaml(YAML::Load("robot: {reset: {demos: 2}}"), "");
  EXPECT_THROW(learn::RunConfig::fromYaml(profile, "r", &bad), std::invalid_argument);
}

// A field's range is written once (rl::SacConfig's kTauRange ...): a profile and a config built
// in code refuse the same values with the same range.
TEST(RunConfig, RangesAreWrittenOnceForProfilesAndCode) {
  auto profileError = [](const std::string& yaml) {
    try {
      learn::RunConfig::fromYaml(YAML::Load(yaml), "hopper");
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

TEST(RunConfig, ProfileYamlAndErrors) {
  const YAML::Node p = YAML::Load(
      "irl: {iterations: 3, learning_rate: 0.1, update: adam}\n"
      "sac: {batch_size: 64, num_envs: 2}\n"
      "tasks: {hopper: {irl: {learning_rate: 0.2}}}\n");
  const learn::RunConfig c = learn::RunConfig::fromYaml(p, "hopper");
  EXPECT_EQ(c.iterations, 3);
  EXPECT_DOUBLE_EQ(c.learning_rate, 0.2);
  EXPECT_EQ(c.update, learn::IrlUpdate::Adam);
  EXPECT_EQ(c.train.sac.batch_size, 64);
  EXPECT_FALSE(c.train.terminate_when_unhealthy);
  EXPECT_THROW(learn::RunConfig::fromYaml(YAML::Load("irl: {iteratons: 3}"), "hopper"), std::invalid_argument);
  EXPECT_THROW(learn::RunConfig::fromYaml(YAML::Load("irl: {update: newton}"), "hopper"), std::invalid_argument);
  EXPECT_THROW(learn::RunConfig::fromYaml(YAML::Load("irl: {iterations: 0}"), "hopper"), std::invalid_argument);
  const std::string root = std::string(TREWARD_TEST_DIR) + "/../config/";
  for (const char* f : {"quick.yaml", "paper.yaml", "standard.yaml", "long.yaml", "experiments/quick_adam_30x5k.yaml",
                        "experiments/standard_775k.yaml"})
    for (const char* t : {"half_cheetah", "hopper", "walker2d", "ant"})
      EXPECT_NO_THROW(learn::RunConfig::fromFile(root + "profiles/" + f, t, io::TaskFile::load(root + "tasks/" + t + ".yaml").get()))
          << f << " " << t;
}

TEST(RunConfig, TheKeepRuleAndThePolicyCheckParseAndThePaperKeepsTheLastIteration) {
  const learn::RunConfig dflt = learn::RunConfig::fromYaml(YAML::Load("{}"), "hopper");
  EXPECT_EQ(dflt.keep, learn::KeepRule::Verdict);  // the recipe (docs/irl.md, "The iteration a run keeps")
  EXPECT_EQ(dflt.check_episodes, 8);
  const learn::RunConfig last = learn::RunConfig::fromYaml(YAML::Load("irl: {keep: last, check_episodes: 0}"), "hopper");
  EXPECT_EQ(last.keep, learn::KeepRule::Last);
  EXPECT_EQ(last.check_episodes, 0);
  const auto settings = dflt.settings();
  const auto has = [&](const std::string& key, const std::string& value) {
    return std::find(settings.begin(), settings.end(), std::make_pair(key, value)) != settings.end();
  };
  EXPECT_TRUE(has("irl.keep", "verdict"));
  EXPECT_TRUE(has("irl.check_episodes", "8"));
  for (const char* bad : {"irl: {keep: best}", "irl: {check_episodes: -1}"}) {
    try {
      learn::RunConfig::fromYaml(YAML::Load(bad), "hopper");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(bad).find("keep") != std::string::npos ? "irl.keep" : "irl.check_episodes"),
                std::string::npos) << e.what();
    }
  }
  // a run made before the rule resumes under either: the keys may change on resume
  EXPECT_EQ(learn::RunConfig::resumeConflict("irl.keep", "verdict", "last"), "");
  EXPECT_EQ(learn::RunConfig::resumeConflict("irl.check_episodes", "8", "0"), "");
  const std::string root = std::string(TREWARD_TEST_DIR) + "/../config/";
  const learn::RunConfig paper = learn::RunConfig::fromFile(root + "profiles/paper.yaml", "hopper");
  EXPECT_EQ(paper.keep, learn::KeepRule::Last);
  EXPECT_EQ(paper.check_episodes, 0);
}

TEST(RunConfig, NewLeversParseAndValidate) {
  const YAML::Node p = YAML::Load(
      "irl: {precondition: true, weight_bound: 3, expert_reset_prob: 0.5, sac_reset_every: 10, "
      "sac_reset_updates: 2000}\n");
  const learn::RunConfig c = learn::RunConfig::fromYaml(p, "half_cheetah");
  EXPECT_TRUE(c.precondition);
  EXPECT_DOUBLE_EQ(c.weight_bound, 3.0);
  EXPECT_DOUBLE_EQ(c.expert_reset_prob, 0.5);
  EXPECT_EQ(c.sac_reset_every, 10);
  EXPECT_EQ(c.sac_reset_updates, 2000);
  const learn::RunConfig a = learn::RunConfig::fromYaml(
      YAML::Load("sac: {terminate_when_unhealthy: true, absorbing_termination: true}"), "hopper");
  EXPECT_TRUE(a.train.terminate_when_unhealthy && a.train.absorbing_termination);
  const learn::RunConfig s = learn::RunConfig::fromYaml(
      YAML::Load("sac: {action_penalty: 0.5, target_entropy: -16, init_alpha: 0.1}"), "ant");
  EXPECT_DOUBLE_EQ(s.train.action_penalty, 0.5);
  EXPECT_DOUBLE_EQ(s.train.sac.target_entropy, -16.0);
  EXPECT_DOUBLE_EQ(s.train.sac.init_alpha, 0.1);
  EXPECT_TRUE(std::isnan(learn::RunConfig::fromYaml(YAML::Load("{}"), "ant").train.sac.target_entropy));
  for (const char* bad : {"irl: {expert_reset_prob: 1.5}", "irl: {weight_bound: -1}", "irl: {sac_reset_every: -2}",
                          "sac: {absorbing_termination: true}", "sac: {action_penalty: -0.1}",
                          "sac: {init_alpha: 0}", "sac: {target_entropy: .inf}"})
    EXPECT_THROW(learn::RunConfig::fromYaml(YAML::Load(bad), "half_cheetah"), std::invalid_argument) << bad;
  // resets need the expert states
  learn::RunConfig r = tinyConfig();
  r.expert_reset_prob = 0.5;
  learn::IrlInputs in = irlInputs(cheetahModel(), Eigen::VectorXd::Constant(3, 5.0), 100.0);
  try {
    learn::IrlLearner l(r, in, tempDir("noexpert"));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--bag"), std::string::npos) << e.what();
  }
}

TEST(RunConfig, InductionSectionParsesAndValidates) {
  const learn::RunConfig dflt = learn::RunConfig::fromYaml(YAML::Load("{}"), "ant");
  EXPECT_TRUE(dflt.induction.enabled());  // on by default (docs/irl.md, "Feature induction")
  EXPECT_EQ(dflt.induction.gap, core::InductionGap::Gain);
  EXPECT_TRUE(dflt.induction.only_while_failing);
  EXPECT_FALSE(learn::RunConfig::fromYaml(YAML::Load("induction: {every: 0}"), "ant").induction.enabled());
  const learn::RunConfig on = learn::RunConfig::fromYaml(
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
  EXPECT_DOUBLE_EQ(on.induction.max_correlation, 0.95);  // the default
  EXPECT_TRUE(on.induction.only_while_failing);
  const learn::RunConfig ungated = learn::RunConfig::fromYaml(
      YAML::Load("induction: {every: 5, max_correlation: 0.9, only_while_failing: false}"), "ant");
  EXPECT_DOUBLE_EQ(ungated.induction.max_correlation, 0.9);
  EXPECT_FALSE(ungated.induction.only_while_failing);
  // the task file and the profile's tasks.<task> block may set it too
  const learn::RunConfig task = learn::RunConfig::fromYaml(YAML::Load("tasks: {ant: {induction: {every: 2}}}"), "ant");
  EXPECT_EQ(task.induction.every, 2);
  for (const char* bad : {"induction: {every: -1}", "induction: {per_step: 0}", "induction: {gap: median}",
                          "induction: {often: 3}", "induction: {max_correlation: 0}",
                          "induction: {max_correlation: 1.5}", "induction: {only_while_failing: sometimes}"}) {
    try {
      learn::RunConfig::fromYaml(YAML::Load(bad), "ant");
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

TEST(InductionConfig, DueOnTheScheduleAndWithTheGateOnlyWhileTheVerdictFails) {
  learn::InductionConfig ic;
  ic.every = 5;
  ic.start = 10;
  ic.only_while_failing = false;
  core::Verdict fails, does, none;
  fails.measured = does.measured = true;
  fails.matches = false;
  does.matches = true;
  for (int it : {1, 9, 11, 14, 16}) EXPECT_FALSE(ic.due(it, fails)) << it;
  for (int it : {10, 15, 20}) {
    EXPECT_TRUE(ic.due(it, fails)) << it;
    EXPECT_TRUE(ic.due(it, does)) << it;  // without the gate the verdict does not matter
  }
  ic.only_while_failing = true;
  EXPECT_TRUE(ic.due(15, fails));
  EXPECT_FALSE(ic.due(15, does));
  EXPECT_TRUE(ic.due(15, none));  // no verdict measured: the schedule alone
  EXPECT_FALSE(ic.due(16, fails));
  ic.every = 0;
  EXPECT_FALSE(ic.due(10, fails));
}

// config/task_template.yaml lists every induction key at its default: it cannot drift from the code.
TEST(RunConfig, TheTemplatesInductionSectionIsTheDefaults) {
  const YAML::Node tmpl = YAML::LoadFile(std::string(TREWARD_TEST_DIR) + "/../config/task_template.yaml");
  ASSERT_TRUE(tmpl["induction"] && tmpl["induction"].IsMap());
  YAML::Node profile;
  profile["induction"] = tmpl["induction"];
  const auto from_template = learn::RunConfig::fromYaml(profile, "ant").settings();
  const auto defaults = learn::RunConfig::fromYaml(YAML::Load("{}"), "ant").settings();
  EXPECT_EQ(from_template, defaults);
  int listed = 0;
  for (const auto& [key, value] : defaults)
    if (key.rfind("induction.", 0) == 0) {
      ++listed;
      EXPECT_TRUE(tmpl["induction"][key.substr(10)]) << "config/task_template.yaml lacks " << key;
    }
  EXPECT_GE(listed, 10);
}
