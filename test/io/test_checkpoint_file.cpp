// A learner run's checkpoint/state.yaml and progress.yaml (io/checkpoint_file.h): the plain
// structs to YAML and back, a kind's keys of every form, .nan in the history, the errors.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "treward/io/checkpoint_file.h"
#include "treward/io/files.h"

using namespace treward;

namespace {

std::string tempFile(const std::string& name) {
  const std::string d = ::testing::TempDir() + "treward_ckpt_" + std::to_string(::getpid());
  io::makeDirectories(d);
  return d + "/" + name;
}

io::CheckpointState sample() {
  io::CheckpointState s;
  s.completed_iterations = 2;
  s.kind = "irl";
  s.trainer = "trainer_002";
  s.with_buffer = false;
  s.wall_s_total = 12.5;
  s.own.keys.emplace_back("theta", io::CheckpointValue::ofNumbers({0.25, -1e-7}));
  s.own.keys.emplace_back("terms", io::CheckpointValue::ofTexts({"z0", "z1^2"}));
  s.own.keys.emplace_back("induced", io::CheckpointValue::ofRecords(
                                         {{{{"iteration", 2L}, {"term", std::string("z0*z1")}, {"gap", 0.5}}}}));
  s.own.keys.emplace_back("rng", io::CheckpointValue::ofText("1 2 3"));
  s.config = {{"irl.iterations", "3"}, {"task", "half_cheetah"}};
  s.history_columns = {"iteration", "wasserstein", "terms"};
  s.history = {{1, std::nan(""), 2}, {2, 0.125, 3}};
  return s;
}

}  // namespace

TEST(CheckpointFile, RoundTripsTheLoopsKeysAndAKindsKeysOfEveryForm) {
  const std::string path = tempFile("state.yaml");
  io::writeFileAtomic(path, io::checkpointStateText(sample()));
  const std::optional<io::CheckpointState> r = io::readCheckpointStateFile(path);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->completed_iterations, 2);
  EXPECT_EQ(r->kind, "irl");
  EXPECT_EQ(r->trainer, "trainer_002");
  EXPECT_EQ(r->with_buffer, false);
  EXPECT_EQ(r->wall_s_total, 12.5);
  EXPECT_EQ(r->own.numbers("theta"), (std::vector<double>{0.25, -1e-7}));
  EXPECT_EQ(r->own.texts("terms"), (std::vector<std::string>{"z0", "z1^2"}));
  const auto induced = r->own.records("induced");
  ASSERT_EQ(induced.size(), 1u);
  EXPECT_EQ(induced[0].integer("iteration", "induced[0]"), 2);
  EXPECT_EQ(induced[0].text("term", "induced[0]"), "z0*z1");
  EXPECT_EQ(induced[0].number("gap", "induced[0]"), 0.5);
  EXPECT_EQ(r->own.text("rng"), "1 2 3");
  EXPECT_FALSE(r->own.has("adam_m"));
  EXPECT_TRUE(r->own.records("absent").empty());
  EXPECT_THROW(r->own.numbers("absent"), std::invalid_argument);
  EXPECT_TRUE(r->has_config);
  EXPECT_EQ(r->config, sample().config);
  EXPECT_TRUE(r->has_history_columns);
  EXPECT_EQ(r->history_columns, sample().history_columns);
  ASSERT_EQ(r->history.size(), 2u);
  EXPECT_TRUE(std::isnan(r->history[0][1]));  // .nan: not measured
  EXPECT_EQ(r->value(1, "wasserstein"), 0.125);
  EXPECT_FALSE(r->value(1, "no_such_column"));
  // the text is the checkpoint's form: flow lists of numbers, block lists, flow records
  const std::string text = io::readFile(path);
  EXPECT_NE(text.find("theta: [0.25, -9.9999999999999995e-08]"), std::string::npos) << text;
  EXPECT_NE(text.find("terms:\n  - z0\n  - z1^2"), std::string::npos) << text;
  EXPECT_NE(text.find("- {iteration: 2, term: z0*z1, gap: 0.5}"), std::string::npos) << text;
  EXPECT_NE(text.find("irl.iterations: \"3\""), std::string::npos) << text;
  EXPECT_NE(text.find("- [1, .nan, 2]"), std::string::npos) << text;
  std::filesystem::remove(path);
}

TEST(CheckpointFile, NoFileIsNoCheckpointAndABrokenOneIsNamed) {
  EXPECT_FALSE(io::readCheckpointStateFile(tempFile("none.yaml")));
  const std::string path = tempFile("broken.yaml");
  io::writeFileAtomic(path, "completed_iterations: [1\n");
  try {
    io::readCheckpointStateFile(path);
    FAIL() << "an unparsable checkpoint was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unreadable checkpoint"), std::string::npos) << e.what();
  }
  io::writeFileAtomic(path, "kind: irl\n");
  try {
    io::readCheckpointStateFile(path);
    FAIL() << "a checkpoint without completed_iterations was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": unreadable checkpoint: completed_iterations"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(CheckpointFile, ProgressNamesTheLastIteration) {
  io::ProgressRecord p;
  p.learner = "gail";
  p.iteration = 2;
  p.iterations = 3;
  p.return_gt_mean = 1.5;
  p.env_steps_total = 4000;
  const std::string t = io::progressText(p);
  EXPECT_EQ(t.rfind("# treward run progress", 0), 0u) << t;
  EXPECT_NE(t.find("learner: gail\niteration: 2\niterations: 3\nreturn_gt_mean: 1.5\n"), std::string::npos) << t;
  EXPECT_NE(t.find("env_steps_total: 4000"), std::string::npos) << t;
}
