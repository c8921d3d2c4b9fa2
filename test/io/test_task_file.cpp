// io::TaskFile: a task file is read and checked in one place, each section handed on as is.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "treward/io/selection_config.h"
#include "treward/io/task_file.h"

using namespace treward;
using namespace treward::core;
using namespace treward::io;

namespace {

std::string writeTask(const std::string& name, const std::string& text) {
  const std::string path = std::string(testing::TempDir()) + "/treward_task_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    TaskFile::load(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TaskFile, SectionsGoToTheirOwnersAsWritten) {
  const std::string path = writeTask("sections",
                                     "state_names: [a, b]\n"
                                     "selection: {num_features: 3}\n"
                                     "robot: {model: x.xml, episode_steps: 50}\n"
                                     "irl: {iterations: 4}\n"
                                     "sac: {lr: 0.01}\n");
  const auto t = TaskFile::load(path);
  EXPECT_EQ(t->path, path);
  EXPECT_EQ(t->state_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t->selection.num_features, 3);
  ASSERT_TRUE(t->hasRobot());
  EXPECT_EQ(t->robot["episode_steps"].as<int>(), 50);
  // only the run-setting sections, only those present
  EXPECT_EQ(t->settings.size(), 2u);
  EXPECT_EQ(t->settings["irl"]["iterations"].as<int>(), 4);
  EXPECT_DOUBLE_EQ(t->settings["sac"]["lr"].as<double>(), 0.01);
  EXPECT_FALSE(t->settings["adversarial"]);
  std::remove(path.c_str());
}

TEST(TaskFile, AnEmptyFileIsTheDefaults) {
  const std::string path = writeTask("empty", "");
  const auto t = TaskFile::load(path);
  EXPECT_TRUE(t->state_names.empty());
  EXPECT_FALSE(t->hasRobot());
  EXPECT_EQ(t->settings.size(), 0u);
  EXPECT_EQ(io::selectionConfigToYaml(t->selection), io::selectionConfigToYaml(SelectionConfig{}));
  std::remove(path.c_str());
}

TEST(TaskFile, ErrorsNameTheFileAndTheKey) {
  const std::string unknown = writeTask("unknown_key", "selection: {}\nsellection: {num_features: 3}\n");
  EXPECT_NE(errorOf(unknown).find(unknown + ": the top level.sellection: unknown key"), std::string::npos)
      << errorOf(unknown);
  const std::string names = writeTask("bad_names", "state_names: [a, '']\n");
  EXPECT_NE(errorOf(names).find(names + ": state_names[1]: expected a non-empty string"), std::string::npos)
      << errorOf(names);
  const std::string names_map = writeTask("names_map", "state_names: {a: 1}\n");
  EXPECT_NE(errorOf(names_map).find("state_names: expected a list"), std::string::npos) << errorOf(names_map);
  const std::string sel = writeTask("bad_selection", "selection: {num_features: 0}\n");
  EXPECT_NE(errorOf(sel).find(sel + ": "), std::string::npos) << errorOf(sel);
  EXPECT_NE(errorOf(sel).find("num_features"), std::string::npos) << errorOf(sel);
  const std::string list = writeTask("a_list", "[1, 2]\n");
  EXPECT_NE(errorOf(list).find("expected a mapping"), std::string::npos) << errorOf(list);
  const std::string missing = std::string(testing::TempDir()) + "/treward_task_no_such_file.yaml";
  EXPECT_NE(errorOf(missing).find(missing + ": cannot read the task file"), std::string::npos) << errorOf(missing);
  const std::string dir = std::string(testing::TempDir());
  EXPECT_NE(errorOf(dir).find("cannot read the task file (not a regular file)"), std::string::npos) << errorOf(dir);
  for (const auto& p : {unknown, names, names_map, sel, list}) std::remove(p.c_str());
}

// Read once per process while unchanged; a changed file is read again.
TEST(TaskFile, LoadReadsTheFileAsItIsNow) {
  const std::string path = writeTask("reread", "selection: {num_features: 3}\n");
  const auto a = TaskFile::load(path);
  { std::ofstream(path) << "selection: {num_features: 5}\n"; }
  const auto b = TaskFile::load(path);
  EXPECT_EQ(b->selection.num_features, 5);
  EXPECT_EQ(a->selection.num_features, 3);  // an earlier reader's copy stays as it was
  std::remove(path.c_str());
}

TEST(TaskFile, FindingATasksFile) {
  const std::string hopper = findTaskFile("hopper");
  EXPECT_NE(hopper.find("config/tasks/hopper.yaml"), std::string::npos) << hopper;
  EXPECT_EQ(taskFilePath("hopper"), hopper);
  EXPECT_EQ(loadTaskFile("hopper")->path, hopper);
  EXPECT_EQ(loadTaskFile("hopper")->state_names.size(), 11u);
  // an unknown name: findTaskFile() names the shipped tasks; taskFilePath() and loadTaskFile()
  // give none (the built-in defaults)
  try {
    findTaskFile("no_such_robot");
    ADD_FAILURE() << "an unknown task was found";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shipped tasks: ant, half_cheetah, hopper, walker2d"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(taskFilePath("no_such_robot"), "");
  EXPECT_EQ(taskFilePath(""), "");
  EXPECT_EQ(loadTaskFile("no_such_robot")->path, "");
  EXPECT_EQ(io::selectionConfigToYaml(loadTaskFile("no_such_robot")->selection), io::selectionConfigToYaml(SelectionConfig{}));
  // a path is its own task file; a given path wins over the task's
  const std::string own = writeTask("own", "selection: {num_features: 7}\n");
  EXPECT_EQ(taskFilePath(own), own);
  EXPECT_EQ(loadTaskFile("hopper", own)->selection.num_features, 7);
  EXPECT_THROW(findTaskFile(own + ".missing.yaml"), std::invalid_argument);
  EXPECT_EQ(shippedTaskNames(), (std::vector<std::string>{"ant", "half_cheetah", "hopper", "walker2d"}));
  std::remove(own.c_str());
}
