// Tests of learn::RunDir: a fresh run, overwrite and resume of a run directory.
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

TEST(RunDir, FreshRefusesAPreviousRunOverwriteRemovesOnlyItsOutputs) {
  const std::string dir = tempDir("rundir");
  EXPECT_NO_THROW(learn::prepareRunDir(dir + "/new", learn::RunDirPolicy::Fresh, "--resume", "--overwrite"));
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/new"));
  for (const char* f : {"/reward.yaml", "/reward_iter_001.yaml", "/reward_iter_002.yaml", "/metrics.csv", "/demo.log",
                        "/notes.txt"})
    std::ofstream(dir + f) << "x\n";
  io::makeDirectories(dir + "/checkpoint");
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
  learn::writeRunStatus(dir, {"failed", "IRL failed: \"x\": bad\nvalue", 3, 12, ""});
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

// A resume that trains a run on leaves its evaluation files behind the policy: the warning names
// them, both iterations and the command; none when the resume trains no further or there are none.
TEST(RunDir, AResumeThatTrainsOnWarnsOfTheEvaluationsItLeavesBehind) {
  const std::string dir = tempDir("rundir_stale");
  std::ofstream(dir + "/reward.yaml") << "x\n";
  EXPECT_EQ(learn::staleEvaluationWarning(dir, 75, 195), "");  // nothing evaluated yet
  std::ofstream(dir + "/evaluation.yaml") << "x\n";
  std::ofstream(dir + "/evaluation_paper.yaml") << "x\n";
  EXPECT_EQ(learn::staleEvaluationWarning(dir, 75, 75), "");   // finished at this budget: current
  EXPECT_EQ(learn::staleEvaluationWarning(dir, 80, 75), "");
  const std::string w = learn::staleEvaluationWarning(dir, 75, 195);
  for (const std::string& want : {dir + "/evaluation.yaml, " + dir + "/evaluation_paper.yaml evaluate",
                                 std::string("policy of iteration 75"), std::string("to iteration 195"),
                                 "treward evaluate --run " + dir})
    EXPECT_NE(w.find(want), std::string::npos) << want << " in: " << w;
  EXPECT_TRUE(std::filesystem::exists(dir + "/evaluation.yaml"));  // kept
  std::filesystem::remove_all(dir);
}
