// A robot defined by files: the robot: section of a task file (sim/robot.h), on the shipped
// example robot (a URDF) copied outside the package, and every kind of task-file error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "treward/io/task_file.h"
#include "treward/sim/robot.h"
#include "treward/sim/task.h"

using treward::sim::Task;
using treward::sim::loadRobot;

namespace {

const std::string kStrider = std::string(TREWARD_TEST_DIR) + "/../examples/robots/strider/";

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// A temporary directory holding a copy of the strider's URDF and the task file @p yaml.
class RobotDir : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/treward_robot_test_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    std::ofstream(dir_ + "/strider.urdf") << readText(kStrider + "strider.urdf");
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::string write(const std::string& name, const std::string& yaml) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << yaml;
    return path;
  }
  /// The message of the exception Task::make(@p path) throws ("" if none).
  static std::string error(const std::string& path) {
    try {
      Task::make(path);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_;
};

const char* kActuators = R"(  urdf:
    timestep: 0.01
    actuators:
      - {joint: back_hip, gear: 60}
      - {joint: back_knee, gear: 40}
      - {joint: front_hip, gear: 60}
      - {joint: front_knee, gear: 40}
)";

}  // namespace

TEST_F(RobotDir, ShippedExampleRobotRunsFromAnotherDirectory) {
  std::ofstream(dir_ + "/strider.yaml") << readText(kStrider + "strider.yaml");
  auto t = Task::make(dir_ + "/strider.yaml");
  EXPECT_EQ(t->name(), "strider");
  EXPECT_EQ(t->spec().model_path, dir_ + "/strider.urdf");  // beside the task file
  EXPECT_EQ(t->actDim(), 4);
  EXPECT_EQ(t->frameSkip(), 5);  // control_rate 20 Hz over the 0.01 s timestep
  EXPECT_NEAR(t->dt(), 0.05, 1e-12);
  ASSERT_EQ(t->obsDim(), 13);  // every joint but rootx: 6 positions + 7 velocities
  EXPECT_EQ(t->stateNames().front(), "rootz");
  EXPECT_EQ(t->stateNames()[6], "rootx_vel");
  EXPECT_EQ(t->actionNames()[1], "back_knee");
  EXPECT_GE(mj_name2id(t->model(), mjOBJ_GEOM, "floor"), 0);  // the task file's floor
  EXPECT_NEAR(t->model()->dof_armature[3], 0.05, 1e-12);     // urdf.joint_armature
  // The base is the planar chain rootx, rootz, rooty up to the torso; /joint_states holds the rest.
  ASSERT_EQ(t->baseJoints().size(), 3u);
  ASSERT_EQ(t->jointStateJoints().size(), 4u);
  EXPECT_STREQ(mj_id2name(t->model(), mjOBJ_JOINT, t->jointStateJoints()[0]), "back_hip");
  EXPECT_STREQ(mj_id2name(t->model(), mjOBJ_BODY, t->baseBody()), "torso");
  // The base's horizontal velocity (the verdict's travel): rootx's, not rootz's (vertical).
  EXPECT_EQ(t->baseTravelStates(), std::vector<int>{6});

  // Ground truth: forward velocity of rootx - 0.1 |a|^2 - 0.5 rooty^2 on the post-step state.
  ASSERT_TRUE(t->hasGroundTruth());
  std::vector<double> obs(t->obsDim()), act = {0.5, -0.5, 0.25, 0.0};
  t->reset(3, obs.data());
  double before = t->xPosition();
  const auto info = t->step(act.data(), obs.data());
  EXPECT_NEAR(info.x_velocity, (t->xPosition() - before) / t->dt(), 1e-9);
  EXPECT_NEAR(info.ctrl_cost, 0.1 * (0.25 + 0.25 + 0.0625), 1e-12);
  EXPECT_NEAR(info.terms_reward, -0.5 * obs[1] * obs[1], 1e-12);  // obs[1] = rooty
  EXPECT_NEAR(info.reward, info.forward_reward - info.ctrl_cost + info.terms_reward, 1e-12);
  EXPECT_FALSE(info.terminated);  // no health rule
}

TEST_F(RobotDir, ObservationStateFromObservationRoundTrips) {
  std::ofstream(dir_ + "/strider.yaml") << readText(kStrider + "strider.yaml");
  auto a = Task::make(dir_ + "/strider.yaml");
  auto b = Task::make(dir_ + "/strider.yaml");
  std::vector<double> oa(a->obsDim()), ob(b->obsDim()), act(a->actDim(), 0.3);
  a->reset(1, oa.data());
  for (int k = 0; k < 5; ++k) a->step(act.data(), oa.data());
  b->reset(2, ob.data());
  b->setStateFromObservation(oa.data());
  b->observe(ob.data());
  for (int i = 0; i < a->obsDim(); ++i) EXPECT_DOUBLE_EQ(ob[i], oa[i]) << a->stateNames()[i];
}

TEST_F(RobotDir, UrdfWithoutActuatorsIsRefused) {
  const std::string e = error(write("r.yaml", "robot:\n  model: strider.urdf\n"));
  EXPECT_NE(e.find("r.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.urdf.actuators"), std::string::npos) << e;
  EXPECT_NE(e.find("declares no actuators"), std::string::npos) << e;
}

TEST_F(RobotDir, ActuatorOnAnUnknownJointIsNamed) {
  const std::string e = error(write("r.yaml", "robot:\n  model: strider.urdf\n  urdf:\n    actuators: [{joint: elbow}]\n"));
  EXPECT_NE(e.find("robot.urdf.actuators[0].joint"), std::string::npos) << e;
  EXPECT_NE(e.find("'elbow'"), std::string::npos) << e;
  EXPECT_NE(e.find("back_hip"), std::string::npos) << e;  // lists the model's joints
}

TEST_F(RobotDir, UnknownObservedJointIsNamed) {
  const std::string e = error(write(
      "r.yaml", std::string("robot:\n  model: strider.urdf\n") + kActuators +
                    "  observation: {positions: [rootz, middle_knee]}\n"));
  EXPECT_NE(e.find("observation.positions[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("'middle_knee'"), std::string::npos) << e;
  EXPECT_NE(e.find("front_knee_vel"), std::string::npos) << e;  // lists the model's entries
}

TEST_F(RobotDir, HealthBoundOnAnUnknownNameIsNamed) {
  const std::string e = error(write(
      "r.yaml", std::string("robot:\n  model: strider.urdf\n") + kActuators +
                    "  health:\n    bounds:\n      - {entries: [torso_height], low: 0.3}\n"));
  EXPECT_NE(e.find("health.bounds[0].entries[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("'torso_height'"), std::string::npos) << e;
}

TEST_F(RobotDir, ControlRateThatDoesNotDivideTheTimestepNamesBoth) {
  const std::string e = error(write(
      "r.yaml", std::string("robot:\n  model: strider.urdf\n") + kActuators + "  control_rate: 30\n"));
  EXPECT_NE(e.find("robot.control_rate"), std::string::npos) << e;
  EXPECT_NE(e.find("30 Hz"), std::string::npos) << e;
  EXPECT_NE(e.find("0.01 s"), std::string::npos) << e;
}

TEST_F(RobotDir, HealthBoundsTerminate) {
  auto t = Task::make(write("r.yaml", std::string("robot:\n  model: strider.urdf\n") + kActuators +
                                          "  control_rate: 20\n  health:\n    bounds:\n"
                                          "      - {entries: [\"*_vel\"], low: -1, high: 1}\n"));
  std::vector<double> obs(t->obsDim()), act(t->actDim(), 1.0);
  t->resetWithoutNoise(obs.data());
  EXPECT_TRUE(t->isHealthy());
  bool terminated = false;
  for (int k = 0; k < 400 && !terminated; ++k) terminated = t->step(act.data(), obs.data()).terminated;
  EXPECT_TRUE(terminated);  // full torque on every joint: some velocity leaves (-1, 1) rad/s
  EXPECT_FALSE(t->hasGroundTruth());
  EXPECT_EQ(t->step(act.data(), obs.data()).reward, 0.0);  // no ground truth: no reward
}

TEST_F(RobotDir, HealthOfAnObservationFollowsTheBoundsAndLeavesTheStateAlone) {
  auto t = Task::make("walker2d");  // healthy: 0.8 < rootz < 2, -1 < rooty < 1
  ASSERT_EQ(t->stateNames()[0], "rootz");
  ASSERT_EQ(t->stateNames()[1], "rooty");
  std::vector<double> obs(t->obsDim()), now(t->obsDim());
  t->resetWithoutNoise(obs.data());
  EXPECT_TRUE(t->isHealthyObservation(obs.data()));
  std::vector<double> fallen = obs, pitched = obs, high = obs;
  fallen[0] = 0.5;
  pitched[1] = -1.2;
  high[0] = 2.0;  // the bounds are strict
  EXPECT_FALSE(t->isHealthyObservation(fallen.data()));
  EXPECT_FALSE(t->isHealthyObservation(pitched.data()));
  EXPECT_FALSE(t->isHealthyObservation(high.data()));
  EXPECT_TRUE(t->isHealthy());  // the simulation's own state is untouched
  t->observe(now.data());
  EXPECT_EQ(now, obs);

  // a bound on an entry the observation leaves out cannot be checked on a demo's states
  auto u = Task::make(write("r.yaml", std::string("robot:\n  model: strider.urdf\n") + kActuators +
                                          "  observation: {exclude: [rootx]}\n  health:\n    bounds:\n"
                                          "      - {entries: [rootx], low: -5, high: 5}\n"));
  std::vector<double> o(u->obsDim());
  u->resetWithoutNoise(o.data());
  EXPECT_TRUE(u->isHealthy());
  try {
    u->isHealthyObservation(o.data());
    ADD_FAILURE() << "a bound on an unobserved entry was checked";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'rootx'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("robot.health.demos: keep"), std::string::npos) << e.what();
  }
}

TEST_F(RobotDir, HealthDemosIsKeepOrDrop) {
  const std::string base = std::string("robot:\n  model: strider.urdf\n") + kActuators + "  health:\n";
  EXPECT_FALSE(loadRobot(write("keep.yaml", base + "    terminate: true\n"))->drop_unhealthy_demos);
  EXPECT_TRUE(loadRobot(write("drop.yaml", base + "    demos: drop\n"))->drop_unhealthy_demos);
  const std::string e = error(write("bad.yaml", base + "    demos: discard\n"));
  EXPECT_NE(e.find("robot.health.demos"), std::string::npos) << e;
  EXPECT_NE(e.find("'discard'"), std::string::npos) << e;
}

TEST_F(RobotDir, MissingModelAndMissingRobotSectionAreNamed) {
  std::string e = error(write("r.yaml", "robot:\n  model: nowhere.urdf\n"));
  EXPECT_NE(e.find("robot.model"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.urdf"), std::string::npos) << e;
  e = error(write("s.yaml", "selection:\n  num_features: 4\n"));
  EXPECT_NE(e.find("no robot: section"), std::string::npos) << e;
  e = error("no_such_task");
  EXPECT_NE(e.find("unknown task 'no_such_task'"), std::string::npos) << e;
  EXPECT_NE(e.find("half_cheetah"), std::string::npos) << e;  // the shipped names
}

TEST_F(RobotDir, TaskTemplateRobotSectionIsAcceptedAsWritten) {
  // config/task_template.yaml lists every robot: key at its default; only the model is the user's.
  std::string text = readText(std::string(TREWARD_TEST_DIR) + "/../config/task_template.yaml");
  const std::string model = "  model: \"\"";
  ASSERT_NE(text.find(model), std::string::npos);
  text.replace(text.find(model), model.size(), "  model: strider.urdf");
  const std::string acts = "    actuators: []";
  ASSERT_NE(text.find(acts), std::string::npos);
  text.replace(text.find(acts), acts.size(), "    actuators: [{joint: back_hip}, {joint: front_hip}]");
  auto t = Task::make(write("template.yaml", text));
  EXPECT_EQ(t->name(), "template");
  EXPECT_EQ(t->actDim(), 2);
  EXPECT_EQ(t->frameSkip(), 1);
  EXPECT_EQ(t->obsDim(), 7 + 7 - 0 /* no free joint: every entry */);
  EXPECT_TRUE(t->hasGroundTruth());  // ground_truth: is present (forward: {} = no forward term)
  EXPECT_EQ(t->options().max_episode_steps, 1000);
}

TEST(SimRobot, ShippedTaskFilesResolveToTheirNames) {
  const auto names = Task::names();
  for (const char* n : {"ant", "half_cheetah", "hopper", "walker2d"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  const std::string hopper = treward::io::findTaskFile("hopper");
  EXPECT_EQ(treward::sim::resolveTask("half_cheetah", hopper), "hopper");  // its robot: wins
  EXPECT_EQ(treward::sim::resolveTask("walker2d", ""), "walker2d");
  EXPECT_EQ(treward::sim::taskDisplayName(kStrider + "strider.yaml"), "strider");
}
