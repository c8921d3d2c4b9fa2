// A robot defined by files: the robot: section of a task file (sim/robot.h), on the shipped
// example robot (a URDF) copied outside the package, and every kind of task-file error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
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
  const treward::sim::ResolvedTask own = treward::sim::resolveTask("half_cheetah", hopper);
  EXPECT_EQ(own.name, "hopper");  // its robot: wins
  EXPECT_EQ(own.file, hopper);
  EXPECT_EQ(own.robot->name, "hopper");
  EXPECT_EQ(own.settings->state_names.size(), 11u);
  const treward::sim::ResolvedTask walker = treward::sim::resolveTask("walker2d", "");
  EXPECT_EQ(walker.name, "walker2d");
  EXPECT_EQ(walker.file, treward::io::findTaskFile("walker2d"));
  // a task file without robot: changes the settings of the task it is given with
  const std::string settings_only = (std::filesystem::temp_directory_path() / "treward_settings_only.yaml").string();
  { std::ofstream(settings_only) << "selection: {num_features: 5}\n"; }
  const treward::sim::ResolvedTask tuned = treward::sim::resolveTask("walker2d", settings_only);
  EXPECT_EQ(tuned.name, "walker2d");
  EXPECT_EQ(tuned.file, settings_only);
  EXPECT_EQ(tuned.settings->selection.num_features, 5);
  EXPECT_EQ(tuned.robot->name, "walker2d");
  // no task at all (a selection from a bag alone): the defaults, no robot
  const treward::sim::ResolvedTask none = treward::sim::resolveTask("", "", treward::sim::RobotNeed::IfAny);
  EXPECT_EQ(none.file, "");
  EXPECT_EQ(none.robot, nullptr);
  EXPECT_EQ(treward::sim::resolveTask("toy", "", treward::sim::RobotNeed::IfAny).robot, nullptr);
  EXPECT_THROW(treward::sim::resolveTask("no_such_task", ""), std::invalid_argument);
  EXPECT_EQ(treward::sim::taskDisplayName(kStrider + "strider.yaml"), "strider");
}

// ---- a robot as a ROS team has it: a description package, package:// meshes, a floating base

namespace {

// A binary STL (what MuJoCo reads) of an axis-aligned box of half sizes @p h, 12 triangles.
void writeBoxStl(const std::string& path, float hx, float hy, float hz) {
  const float v[8][3] = {{-hx, -hy, -hz}, {hx, -hy, -hz}, {hx, hy, -hz}, {-hx, hy, -hz},
                         {-hx, -hy, hz},  {hx, -hy, hz},  {hx, hy, hz},  {-hx, hy, hz}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const uint32_t n = 12;
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : f) {
    const float normal[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (int k = 0; k < 3; ++k) out.write(reinterpret_cast<const char*>(v[t[k]]), 12);
    const uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

// A quadruped-like URDF with no joint to the world: a base_link (collision: @p base_mesh) and
// two legs; its visuals are COLLADA meshes MuJoCo cannot read.
std::string floatingUrdf(const std::string& base_mesh) {
  std::string legs;
  for (const char* side : {"front", "back"}) {
    const std::string s = side, x = s == "front" ? "0.2" : "-0.2";
    legs += "  <link name=\"" + s + "_leg\">\n"
            "    <inertial><origin xyz=\"0 0 -0.1\"/><mass value=\"0.3\"/>"
            "<inertia ixx=\"0.002\" iyy=\"0.002\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"
            "    <visual><geometry><mesh filename=\"package://test_description/meshes/leg.dae\"/></geometry></visual>\n"
            "    <collision><origin xyz=\"0 0 -0.1\"/><geometry><cylinder radius=\"0.02\" length=\"0.2\"/></geometry></collision>\n"
            "  </link>\n"
            "  <joint name=\"" + s + "_hip\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"" + s +
            "_leg\"/><origin xyz=\"" + x + " 0 0\"/><axis xyz=\"0 1 0\"/>"
            "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"10\"/></joint>\n";
  }
  return "<?xml version=\"1.0\"?>\n<!-- a <visual> and a <mesh> named in a comment are not elements -->\n"
         "<robot name=\"test_bot\">\n"
         "  <link name=\"base_link\">\n"
         "    <inertial><mass value=\"3\"/><inertia ixx=\"0.02\" iyy=\"0.05\" izz=\"0.05\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"
         "    <visual><geometry><mesh filename=\"package://test_description/meshes/base.dae\"/></geometry></visual>\n"
         "    <collision><geometry><mesh filename=\"" + base_mesh + "\"/></geometry></collision>\n"
         "  </link>\n" + legs +
         // a sensor on a fixed joint, with an inertia MuJoCo refuses unless balanced (as published
         // descriptions often have): fused into base_link
         "  <link name=\"camera\"><inertial><mass value=\"0.01\"/>"
         "<inertia ixx=\"1e-6\" iyy=\"1e-6\" izz=\"1e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
         "  <joint name=\"camera_mount\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"camera\"/>"
         "<origin xyz=\"0.25 0 0.05\"/></joint>\n"
         "</robot>\n";
}

const char* kFloatingTask = R"(robot:
  model: package://test_description/urdf/test_bot.urdf
  urdf:
    base: floating
    base_height: 0.5
    actuators:
      - {joint: front_hip, gear: 5}
      - {joint: back_hip, gear: 5}
)";

/// A description package in a temporary directory on ROS_PACKAGE_PATH.
class DescriptionPackage : public RobotDir {
 protected:
  void SetUp() override {
    RobotDir::SetUp();
    pkg_ = dir_ + "/src/test_description";
    ASSERT_EQ(std::system(("mkdir -p '" + pkg_ + "/urdf' '" + pkg_ + "/meshes'").c_str()), 0);
    std::ofstream(pkg_ + "/package.xml") << "<?xml version=\"1.0\"?>\n<package format=\"2\"><name>test_description</name>"
                                            "<version>0.0.1</version><description>test</description>"
                                            "<maintainer email=\"a@b.c\">a</maintainer><license>BSD</license>"
                                            "<buildtool_depend>catkin</buildtool_depend></package>\n";
    writeBoxStl(pkg_ + "/meshes/base.stl", 0.25f, 0.1f, 0.05f);
    std::ofstream(pkg_ + "/meshes/base.dae") << "<?xml version=\"1.0\"?><COLLADA/>\n";
    std::ofstream(pkg_ + "/meshes/leg.dae") << "<?xml version=\"1.0\"?><COLLADA/>\n";
    const char* old = std::getenv("ROS_PACKAGE_PATH");
    old_rpp_ = old ? old : "";
    had_rpp_ = old != nullptr;
    ::setenv("ROS_PACKAGE_PATH", (dir_ + "/src").c_str(), 1);
  }
  void TearDown() override {
    if (had_rpp_) ::setenv("ROS_PACKAGE_PATH", old_rpp_.c_str(), 1);
    else ::unsetenv("ROS_PACKAGE_PATH");
    RobotDir::TearDown();
  }
  void urdf(const std::string& text) { std::ofstream(pkg_ + "/urdf/test_bot.urdf") << text; }
  std::string pkg_, old_rpp_;
  bool had_rpp_ = false;
};

}  // namespace

TEST_F(DescriptionPackage, PackageMeshesAndAFloatingBaseCompile) {
  urdf(floatingUrdf("package://test_description/meshes/base.stl"));
  auto t = Task::make(write("bot.yaml", kFloatingTask));
  const mjModel* m = t->model();
  // the root link is a body of its own with a free joint named after it; its collision is the STL
  ASSERT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_STREQ(mj_id2name(m, mjOBJ_JOINT, 0), "base_link");
  EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, t->baseBody()), "base_link");
  EXPECT_EQ(m->nbody, 4);  // world, base_link (the camera fused into it), two legs
  EXPECT_EQ(m->nmesh, 1);  // the COLLADA visuals were left out
  int mesh_geoms = 0;
  for (int g = 0; g < m->ngeom; ++g) mesh_geoms += m->geom_type[g] == mjGEOM_MESH;
  EXPECT_EQ(mesh_geoms, 1);
  // the free base's pose and twist are named by its body; its travel is world vx, vy
  const auto& n = t->stateNames();
  EXPECT_EQ(n.front(), "base_link_z");  // a free joint's x, y are not observed by default
  ASSERT_EQ(t->baseTravelStates().size(), 2u);
  EXPECT_EQ(n[static_cast<std::size_t>(t->baseTravelStates()[0])], "base_link_vx");
  EXPECT_EQ(n[static_cast<std::size_t>(t->baseTravelStates()[1])], "base_link_vy");
  // it starts at base_height and falls onto the floor
  std::vector<double> obs(t->obsDim()), act(t->actDim(), 0.0);
  t->reset(1, obs.data());
  EXPECT_NEAR(obs[0], 0.5, 1e-9);
  for (int i = 0; i < 300; ++i) t->step(act.data(), obs.data());
  EXPECT_LT(obs[0], 0.3);
  EXPECT_GT(obs[0], 0.0);  // on the floor, not through it
}

TEST_F(DescriptionPackage, RelativeMeshPathsAndAPlanarBase) {
  urdf(floatingUrdf("../meshes/base.stl"));  // relative to the URDF
  std::string yaml = kFloatingTask;
  yaml.replace(yaml.find("base: floating"), 14, "base: planar");
  auto t = Task::make(write("planar.yaml", yaml));
  const mjModel* m = t->model();
  ASSERT_GE(m->njnt, 3);
  EXPECT_STREQ(mj_id2name(m, mjOBJ_JOINT, 0), "rootx");
  EXPECT_EQ(m->jnt_type[0], mjJNT_SLIDE);
  EXPECT_EQ(m->jnt_type[2], mjJNT_HINGE);
  ASSERT_EQ(t->baseTravelStates().size(), 1u);  // rootx, not the vertical rootz
  EXPECT_EQ(t->stateNames()[static_cast<std::size_t>(t->baseTravelStates()[0])], "rootx_vel");
}

TEST_F(DescriptionPackage, ACollisionMeshMuJoCoCannotReadIsRefusedWithTheFix) {
  urdf(floatingUrdf("package://test_description/meshes/base.dae"));
  const std::string e = error(write("bot.yaml", kFloatingTask));
  EXPECT_NE(e.find("test_bot.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("collision mesh 'package://test_description/meshes/base.dae' is COLLADA (.dae)"), std::string::npos) << e;
  EXPECT_NE(e.find("assimp export"), std::string::npos) << e;
  // a missing mesh and an unknown package are named
  urdf(floatingUrdf("package://test_description/meshes/nothere.stl"));
  EXPECT_NE(error(write("bot.yaml", kFloatingTask)).find("nothere.stl' not found"), std::string::npos);
  urdf(floatingUrdf("package://no_such_description/meshes/base.stl"));
  const std::string p = error(write("bot.yaml", kFloatingTask));
  EXPECT_NE(p.find("package 'no_such_description' not found"), std::string::npos) << p;
}

TEST_F(DescriptionPackage, BaseIsFixedFloatingOrPlanarAndOnlyForAUrdf) {
  urdf(floatingUrdf("package://test_description/meshes/base.stl"));
  std::string yaml = kFloatingTask;
  yaml.replace(yaml.find("base: floating"), 14, "base: flying");
  EXPECT_NE(error(write("bad.yaml", yaml)).find("robot.urdf.base"), std::string::npos);
  // an MJCF states its own joints
  const std::string mjcf = error(write("mjcf.yaml", "robot:\n  model: hopper.xml\n  urdf: {base: floating}\n"));
  EXPECT_NE(mjcf.find("robot.urdf.base"), std::string::npos) << mjcf;
  EXPECT_NE(mjcf.find("URDF only"), std::string::npos) << mjcf;
  // fixed (the default): the root link stays welded to the world, as MuJoCo makes it
  yaml = kFloatingTask;
  const std::string base_lines = "    base: floating\n    base_height: 0.5\n";
  yaml.replace(yaml.find(base_lines), base_lines.size(), "");
  auto t = Task::make(write("fixed.yaml", yaml));
  EXPECT_EQ(t->model()->jnt_type[0], mjJNT_HINGE);
  EXPECT_TRUE(t->baseTravelStates().empty());
}

TEST_F(RobotDir, ModelFromAParameterNeedsTheRegisteredFile) {
  std::string yaml = readText(kStrider + "strider.yaml");
  const std::string line = "  model: strider.urdf";
  ASSERT_NE(yaml.find(line), std::string::npos);
  yaml.replace(yaml.find(line), line.size(), "  model: param:/gtest_robot_description");
  const std::string path = write("from_param.yaml", yaml);
  const std::string e = error(path);
  EXPECT_NE(e.find("robot.model"), std::string::npos) << e;
  EXPECT_NE(e.find("'/gtest_robot_description'"), std::string::npos) << e;
  EXPECT_NE(e.find("--robot-description FILE"), std::string::npos) << e;
  // the nodes (or --robot-description) register the file the parameter's URDF was written to
  treward::sim::setRobotDescription("/gtest_robot_description", dir_ + "/strider.urdf");
  auto t = Task::make(path);
  EXPECT_EQ(t->spec().description_param, "/gtest_robot_description");
  EXPECT_EQ(t->spec().model_path, dir_ + "/strider.urdf");
  EXPECT_TRUE(t->spec().urdf);
  EXPECT_EQ(t->obsDim(), 13);
  EXPECT_EQ(treward::sim::robotDescriptionPath("/another"), "");  // no "*" registered here
}
