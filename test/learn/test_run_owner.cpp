// Tests of the run owner: learn::runLearning() writes a run directory's status.yaml for every
// front end (learn::RunOwner): running, then done, stopped (between iterations or inside one,
// with the resume command), failed (an abort reason, or a learner error, which is thrown on);
// a resume refused by its checks leaves the file byte-identical.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/feature_expectations.h"
#include "treward/io/files.h"
#include "treward/learn/learning_job.h"
#include "treward/learn/run_dir.h"
#include "treward/learn/run_owner.h"

#include "learn_test_util.h"

using namespace treward;
using namespace treward::learn_test;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

learn::RunOwnerOptions cliOptions() {
  learn::RunOwnerOptions o;
  o.run_id = "test@host:1";
  o.resume = "treward learn --out R --resume";
  return o;
}

}  // namespace

TEST(RunOwner, WritesEachStateWithItsMessage) {
  const std::string dir = tempDir("run_owner_states");
  const learn::RunOwner owner(dir, 12, cliOptions());
  owner.running(3);
  learn::RunStatus s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "running");
  EXPECT_EQ(s.message, "learning");
  EXPECT_EQ(s.completed_iterations, 3);
  EXPECT_EQ(s.iterations, 12);
  EXPECT_EQ(s.run_id, "test@host:1");
  owner.stopped(4, /*in_iteration=*/false);
  s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "stopped");
  EXPECT_EQ(s.message, "stopped after iteration 4 of 12; treward learn --out R --resume continues it");
  owner.stopped(4, /*in_iteration=*/true);
  s = learn::readRunStatus(dir);
  EXPECT_TRUE(contains(s.message, "stopped during iteration 5")) << s.message;
  EXPECT_TRUE(contains(s.message, "checkpoint of iteration 4 is complete")) << s.message;
  EXPECT_TRUE(contains(s.message, "treward learn --out R --resume continues from it")) << s.message;
  EXPECT_TRUE(contains(owner.stoppedMessage(0, true), "no iteration was complete")) << owner.stoppedMessage(0, true);
  owner.failed(4, "IRL failed: bad");
  s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "failed");
  EXPECT_EQ(s.message, "IRL failed: bad");
  owner.done(12, "R/reward.yaml");
  s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "done");
  EXPECT_EQ(s.completed_iterations, 12);
  // a directory that cannot hold the file: the error names it
  const learn::RunOwner nowhere(dir + "/no/such/dir", 1);
  try {
    nowhere.running(0);
    FAIL() << "no error for a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "status.yaml")) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(RunOwner, RunLearningRecordsRunningAfterEachIterationThenDone) {
  const std::string dir = tempDir("run_owner_done");
  const learn::RunConfig c = tinyConfig();
  const std::vector<StateTrajectory> expert = bshinExpert();
  const io::SelectionRecord sel = tinySelection(c, expert);
  learn::LearningCallbacks cb;
  std::vector<learn::RunStatus> seen;  // status.yaml as a callback sees it
  cb.started = [&](const learn::Learner&, int) { seen.push_back(learn::readRunStatus(dir)); };
  cb.iteration = [&](const learn::IterationRecord&, const learn::Learner&) { seen.push_back(learn::readRunStatus(dir)); };
  const learn::LearningOutcome out = learn::runLearning(c, &sel, expert, dir, false, cb, cliOptions());
  ASSERT_EQ(seen.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(seen[i].state, "running");
    EXPECT_EQ(seen[i].completed_iterations, i);
    EXPECT_EQ(seen[i].iterations, 2);
  }
  EXPECT_TRUE(out.finished);
  EXPECT_EQ(out.state, "done");
  const learn::RunStatus s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "done");
  EXPECT_EQ(s.message, out.result);
  EXPECT_EQ(s.completed_iterations, 2);
  EXPECT_EQ(s.run_id, "test@host:1");
  std::filesystem::remove_all(dir);
}

TEST(RunOwner, AStopBetweenIterationsAndOneInsideAnIterationAreRecordedStoppedAndResumeContinues) {
  const std::string dir = tempDir("run_owner_stopped");
  learn::RunConfig c = tinyConfig();
  c.iterations = 3;
  c.sac_steps_per_iteration = 100000000;  // iteration 2 would take hours: only a stop ends it
  const std::vector<StateTrajectory> expert = bshinExpert();
  const io::SelectionRecord sel = tinySelection(c, expert);
  // 1. should_stop after iteration 1: stopped after iteration 1, with the resume command
  learn::LearningCallbacks cb;
  int iterations = 0;
  cb.iteration = [&](const learn::IterationRecord&, const learn::Learner&) { ++iterations; };
  cb.should_stop = [&] { return iterations >= 1; };
  learn::LearningOutcome out = learn::runLearning(c, &sel, expert, dir, false, cb, cliOptions());
  EXPECT_FALSE(out.finished);
  EXPECT_EQ(out.state, "stopped");
  learn::RunStatus s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "stopped");
  EXPECT_EQ(s.completed_iterations, 1);
  EXPECT_EQ(s.message, "stopped after iteration 1 of 3; treward learn --out R --resume continues it");
  EXPECT_EQ(out.message, s.message);
  // 2. resumed; the stop flag raised 0.3 s into iteration 2's SAC: it ends inside the iteration
  //    (learn::TrainingStopped) within a second, nothing of iteration 2 is written, stopped
  std::atomic<bool> stop{false};
  std::thread raiser;
  learn::LearningCallbacks cb2;
  cb2.stop_flag = &stop;
  cb2.started = [&](const learn::Learner&, int done) {
    EXPECT_EQ(done, 1);
    EXPECT_EQ(learn::readRunStatus(dir).state, "running");
    raiser = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      stop = true;
    });
  };
  const auto t0 = std::chrono::steady_clock::now();
  out = learn::runLearning(c, &sel, expert, dir, true, cb2, cliOptions());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(raiser.joinable());
  raiser.join();
  EXPECT_LT(took, 5.0) << "the stop flag did not end the iteration promptly";
  EXPECT_FALSE(out.finished);
  EXPECT_EQ(out.state, "stopped");
  s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "stopped");
  EXPECT_EQ(s.completed_iterations, 1);
  EXPECT_TRUE(contains(s.message, "stopped during iteration 2")) << s.message;
  EXPECT_TRUE(contains(s.message, "treward learn --out R --resume continues from it")) << s.message;
  EXPECT_FALSE(std::filesystem::exists(dir + "/" + learn::run_files::rewardIter(2)));
  // 3. resumed with irl.iterations 1 (it may change on a resume): the checkpoint of iteration 1
  //    is the whole run, done
  learn::RunConfig one = c;
  one.iterations = 1;
  out = learn::runLearning(one, &sel, expert, dir, true, {}, cliOptions());
  EXPECT_TRUE(out.finished);
  EXPECT_EQ(out.resumed_from, 1);
  s = learn::readRunStatus(dir);
  EXPECT_EQ(s.state, "done");
  EXPECT_EQ(s.completed_iterations, 1);
  EXPECT_EQ(s.iterations, 1);
  std::filesystem::remove_all(dir);
}

TEST(RunOwner, AnAbortReasonIsRecordedFailedAndALearnerErrorIsRecordedAndThrown) {
  const learn::RunConfig c = tinyConfig();
  const std::vector<StateTrajectory> expert = bshinExpert();
  const io::SelectionRecord sel = tinySelection(c, expert);
  {  // irl_learner's ~abort_run while IRL runs: the stop is a failure with the caller's reason
    const std::string dir = tempDir("run_owner_abort");
    learn::LearningCallbacks cb;
    bool stop = false;
    cb.iteration = [&](const learn::IterationRecord&, const learn::Learner&) { stop = true; };
    cb.should_stop = [&] { return stop; };
    cb.abort_reason = [&] { return std::string(stop ? "demo_replayer: the bag is gone" : ""); };
    const learn::LearningOutcome out = learn::runLearning(c, &sel, expert, dir, false, cb, cliOptions());
    EXPECT_EQ(out.state, "failed");
    const learn::RunStatus s = learn::readRunStatus(dir);
    EXPECT_EQ(s.state, "failed");
    EXPECT_EQ(s.completed_iterations, 1);
    EXPECT_TRUE(contains(s.message, "demo_replayer: the bag is gone (stopped after iteration 1;")) << s.message;
    EXPECT_TRUE(contains(s.message, "--resume continues from the last checkpoint")) << s.message;
    std::filesystem::remove_all(dir);
  }
  {  // a learner that refuses its settings once the run is accepted: failed with its error, thrown
    const std::string dir = tempDir("run_owner_error");
    learn::RunConfig bad = c;
    bad.induction.every = 1;  // induction needs the expert's trajectories
    bad.induction.start = 1;
    try {
      learn::runLearning(bad, &sel, {}, dir, false, {}, cliOptions());
      FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
      const learn::RunStatus s = learn::readRunStatus(dir);
      EXPECT_EQ(s.state, "failed");
      EXPECT_EQ(s.message, e.what());
      EXPECT_EQ(s.completed_iterations, 0);
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(RunOwner, ARefusedResumeLeavesTheStatusByteIdentical) {
  const std::string dir = tempDir("run_owner_refused");
  learn::RunConfig c = tinyConfig();
  c.iterations = 1;
  const std::vector<StateTrajectory> expert = bshinExpert();
  const io::SelectionRecord sel = tinySelection(c, expert);
  learn::runLearning(c, &sel, expert, dir, false, {}, cliOptions());
  const std::string before = io::readFile(dir + "/" + learn::run_files::kStatus);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a rewrite would carry a later time
  learn::RunConfig other = c;
  other.iterations = 2;
  other.learning_rate = 0.07;  // another setting: checkResume() refuses it
  EXPECT_THROW(learn::runLearning(other, &sel, expert, dir, true, {}, cliOptions()), std::exception);
  EXPECT_EQ(io::readFile(dir + "/" + learn::run_files::kStatus), before);
  std::filesystem::remove_all(dir);
}
