/// @file test_models.cpp
/// @brief The MJCF models compile to the facts of tasks.md (sizes, masses, joints, actuators)
///        and reproduce the section-7 sanity rollouts; loading errors name the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "treward/sim/model.h"
#include "treward/sim/task.h"

using treward::sim::findModelFile;
using treward::sim::loadModel;
using treward::sim::ModelPtr;
using treward::sim::StepInfo;
using treward::sim::Task;
using treward::sim::EnvOptions;

namespace {

constexpr double kDeg = M_PI / 180.0;

ModelPtr load(const std::string& file) { return loadModel(findModelFile(file)); }

double totalMass(const mjModel* m) {
  double s = 0;
  for (int b = 0; b < m->nbody; ++b) s += m->body_mass[b];
  return s;
}

double bodyMass(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name);
  EXPECT_GE(id, 0) << "no body " << name;
  return id >= 0 ? m->body_mass[id] : NAN;
}

int jointId(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name);
  EXPECT_GE(id, 0) << "no joint " << name;
  return id;
}

void expectRange(const mjModel* m, const char* joint, double lo, double hi) {
  const int j = jointId(m, joint);
  if (j < 0) return;
  EXPECT_TRUE(m->jnt_limited[j]) << joint;
  EXPECT_NEAR(m->jnt_range[2 * j], lo, 1e-6) << joint;
  EXPECT_NEAR(m->jnt_range[2 * j + 1], hi, 1e-6) << joint;
}

/// Actuator a drives joint @p joint with @p gear and ctrlrange [-1, 1].
void expectActuator(const mjModel* m, int a, const char* joint, double gear) {
  ASSERT_LT(a, m->nu);
  EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
  EXPECT_EQ(m->actuator_trnid[2 * a], jointId(m, joint)) << "actuator " << a;
  EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], gear) << "actuator " << a;
  EXPECT_TRUE(m->actuator_ctrllimited[a]);
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -1.0);
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], 1.0);
}

}  // namespace

TEST(SimModels, EveryModelLoadsWithoutMuJoCoWarnings) {
  for (const char* f : {"hopper.xml", "walker2d.xml", "half_cheetah.xml", "ant.xml"}) {
    const std::string path = findModelFile(f);
    // Independently of loadModel: the raw parser leaves its error/warning buffer empty ...
    char err[1000] = "";
    mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
    ASSERT_NE(m, nullptr) << path << ": " << err;
    EXPECT_STREQ(err, "") << path;
    // ... and a forward pass at qpos0 raises no runtime warning.
    mjData* d = mj_makeData(m);
    mj_forward(m, d);
    for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << path << " w" << w;
    EXPECT_EQ(d->ncon, 0) << path << ": no contact at qpos0";
    mj_deleteData(d);
    mj_deleteModel(m);
    EXPECT_NO_THROW(loadModel(path));
  }
}

TEST(SimModels, HopperFacts) {
  auto mp = load("hopper.xml");
  const mjModel* m = mp.get();
  EXPECT_EQ(m->nq, 6);
  EXPECT_EQ(m->nv, 6);
  EXPECT_EQ(m->nu, 3);
  EXPECT_EQ(m->na, 0);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_DOUBLE_EQ(m->opt.gravity[2], -9.81);
  EXPECT_NEAR(totalMass(m), 15.820, 1e-3);
  EXPECT_NEAR(bodyMass(m, "torso"), 3.6652, 1e-4);
  EXPECT_NEAR(bodyMass(m, "thigh"), 4.0579, 1e-4);
  EXPECT_NEAR(bodyMass(m, "leg"), 2.7814, 1e-4);
  EXPECT_NEAR(bodyMass(m, "foot"), 5.3156, 1e-4);
  EXPECT_DOUBLE_EQ(m->qpos0[1], 1.25);  // rootz ref
  expectRange(m, "thigh_joint", -150 * kDeg, 0);
  expectRange(m, "leg_joint", -150 * kDeg, 0);
  expectRange(m, "foot_joint", -45 * kDeg, 45 * kDeg);
  const int thigh = jointId(m, "thigh_joint");
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[thigh]], 1.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[thigh]], 1.0);
  EXPECT_DOUBLE_EQ(m->jnt_axis[3 * thigh + 1], -1.0);
  const int rootx = jointId(m, "rootx");
  EXPECT_FALSE(m->jnt_limited[rootx]);
  EXPECT_DOUBLE_EQ(m->dof_damping[rootx], 0.0);
  expectActuator(m, 0, "thigh_joint", 200);
  expectActuator(m, 1, "leg_joint", 200);
  expectActuator(m, 2, "foot_joint", 200);
  const int foot = mj_name2id(m, mjOBJ_GEOM, "foot_geom");
  ASSERT_GE(foot, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * foot], 2.0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * foot + 1], 0.005);
  EXPECT_EQ(m->geom_condim[foot], 1);
  EXPECT_EQ(m->geom_conaffinity[foot], 1);  // self-collision allowed
  EXPECT_DOUBLE_EQ(m->geom_margin[foot], 0.001);
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m->geom_condim[floor], 3);
}

TEST(SimModels, Walker2dFacts) {
  auto mp = load("walker2d.xml");
  const mjModel* m = mp.get();
  EXPECT_EQ(m->nq, 9);
  EXPECT_EQ(m->nv, 9);
  EXPECT_EQ(m->nu, 6);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_NEAR(totalMass(m), 23.677, 1e-3);
  EXPECT_NEAR(bodyMass(m, "foot"), 3.1667, 1e-4);
  EXPECT_NEAR(bodyMass(m, "foot_left"), 3.1667, 1e-4);
  EXPECT_DOUBLE_EQ(m->qpos0[1], 1.25);
  expectRange(m, "foot_left_joint", -45 * kDeg, 45 * kDeg);
  const int j = jointId(m, "leg_left_joint");
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[j]], 0.1);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[j]], 0.01);
  const char* joints[] = {"thigh_joint",      "leg_joint",      "foot_joint",
                          "thigh_left_joint", "leg_left_joint", "foot_left_joint"};
  for (int a = 0; a < 6; ++a) expectActuator(m, a, joints[a], 100);
  const int fr = mj_name2id(m, mjOBJ_GEOM, "foot_geom");
  const int fl = mj_name2id(m, mjOBJ_GEOM, "foot_left_geom");
  ASSERT_GE(fr, 0);
  ASSERT_GE(fl, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * fr], 0.9);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * fl], 1.9);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * fl + 1], 0.1);
  EXPECT_EQ(m->geom_conaffinity[fl], 0);
}

TEST(SimModels, HalfCheetahFacts) {
  auto mp = load("half_cheetah.xml");
  const mjModel* m = mp.get();
  EXPECT_EQ(m->nq, 9);
  EXPECT_EQ(m->nv, 9);
  EXPECT_EQ(m->nu, 6);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.01);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_NEAR(totalMass(m), 14.0, 1e-9);
  EXPECT_NEAR(bodyMass(m, "torso"), 6.2502, 1e-4);
  EXPECT_NEAR(bodyMass(m, "bthigh"), 1.5435, 1e-4);
  EXPECT_NEAR(bodyMass(m, "ffoot"), 0.8845, 1e-4);
  struct J {
    const char* name;
    double lo, hi, stiff, damp, gear;
  };
  const J joints[] = {{"bthigh", -0.52, 1.05, 240, 6, 120}, {"bshin", -0.785, 0.785, 180, 4.5, 90},
                      {"bfoot", -0.4, 0.785, 120, 3, 60},   {"fthigh", -1.0, 0.7, 180, 4.5, 120},
                      {"fshin", -1.2, 0.87, 120, 3, 60},    {"ffoot", -0.5, 0.5, 60, 1.5, 30}};
  for (int a = 0; a < 6; ++a) {
    const J& jj = joints[a];
    expectRange(m, jj.name, jj.lo, jj.hi);
    const int j = jointId(m, jj.name);
    EXPECT_DOUBLE_EQ(m->jnt_stiffness[j], jj.stiff) << jj.name;
    EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[j]], jj.damp) << jj.name;
    EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[j]], 0.1) << jj.name;
    EXPECT_DOUBLE_EQ(m->jnt_axis[3 * j + 1], 1.0) << jj.name;
    expectActuator(m, a, jj.name, jj.gear);
  }
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[jointId(m, "rootz")], 0.0);
  const int head = mj_name2id(m, mjOBJ_GEOM, "head");
  ASSERT_GE(head, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * head], 0.4);
  EXPECT_EQ(m->geom_conaffinity[head], 0);
}

TEST(SimModels, AntFacts) {
  auto mp = load("ant.xml");
  const mjModel* m = mp.get();
  EXPECT_EQ(m->nq, 15);
  EXPECT_EQ(m->nv, 14);
  EXPECT_EQ(m->nu, 8);
  EXPECT_EQ(m->nbody, 14);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.01);
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_NEAR(totalMass(m), 0.9109, 1e-4);
  EXPECT_NEAR(bodyMass(m, "torso"), 0.32725, 1e-5);
  EXPECT_NEAR(bodyMass(m, "aux_1"), 0.039158, 1e-6);
  EXPECT_NEAR(m->body_mass[4], 0.067592, 1e-6);  // unnamed ankle body of leg 1
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_DOUBLE_EQ(m->qpos0[2], 0.75);
  EXPECT_DOUBLE_EQ(m->qpos0[3], 1.0);
  expectRange(m, "hip_1", -30 * kDeg, 30 * kDeg);
  expectRange(m, "ankle_1", 30 * kDeg, 70 * kDeg);
  expectRange(m, "ankle_2", -70 * kDeg, -30 * kDeg);
  expectRange(m, "ankle_3", -70 * kDeg, -30 * kDeg);
  expectRange(m, "ankle_4", 30 * kDeg, 70 * kDeg);
  const char* order[] = {"hip_4", "ankle_4", "hip_1", "ankle_1",
                         "hip_2", "ankle_2", "hip_3", "ankle_3"};
  for (int a = 0; a < 8; ++a) expectActuator(m, a, order[a], 150);
  const int torso = mj_name2id(m, mjOBJ_GEOM, "torso_geom");
  ASSERT_GE(torso, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * torso + 1], 0.5);
  EXPECT_DOUBLE_EQ(m->geom_margin[torso], 0.01);
  EXPECT_EQ(m->geom_conaffinity[torso], 0);
}

// tasks.md section 7: reset to qpos0 without noise, constant action on every actuator.
TEST(SimModels, SanityRolloutsMatchReference) {
  struct Row {
    const char* task;
    double action;
    int steps;
    bool terminated;
    double ret, final_x;
  };
  const Row rows[] = {
      {"hopper", 0.0, 141, true, 133.890, -0.0569},
      {"hopper", 0.5, 27, true, 45.390, 0.1473},
      {"walker2d", 0.0, 131, true, 121.943, -0.0725},
      {"walker2d", 0.5, 314, true, 199.872, -0.9093},
      {"half_cheetah", 0.0, 1000, false, -0.2464, -0.0123},
      {"half_cheetah", 0.5, 1000, false, -139.512, 0.5244},
      {"ant", 0.0, 1000, false, 1000.000, 0.0},
      {"ant", 0.5, 1000, false, -0.7865, -0.0393},
  };
  for (const Row& r : rows) {
    auto task = Task::make(r.task);
    std::vector<double> act(task->actDim(), r.action), obs(task->obsDim());
    task->resetWithoutNoise(obs.data());
    double ret = 0;
    int steps = 0;
    StepInfo info;
    do {
      info = task->step(act.data(), obs.data());
      ret += info.reward;
      ++steps;
    } while (!info.terminated && !info.truncated && steps < 2000);
    SCOPED_TRACE(std::string(r.task) + " action " + std::to_string(r.action));
    EXPECT_EQ(steps, r.steps);
    EXPECT_EQ(info.terminated, r.terminated);
    EXPECT_NEAR(ret, r.ret, 2e-3 + 1e-4 * std::abs(r.ret));
    EXPECT_NEAR(info.x_position, r.final_x, 1e-3);
    if (std::string(r.task) == "ant" && r.action == 0.0) {
      // torso z settles at 0.3725, ankles at their +-30 deg bounds
      EXPECT_NEAR(task->data()->qpos[2], 0.3725, 1e-3);
      for (int q : {8, 10, 12, 14}) EXPECT_NEAR(std::abs(task->data()->qpos[q]), 0.5236, 2e-3);
    }
  }
}

TEST(SimModels, MissingModelFileErrorNamesTheFile) {
  EnvOptions opts;
  opts.model_dir = "/nonexistent/treward_models";
  try {
    Task::make("hopper", opts);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/treward_models/hopper.xml"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadModel("/nonexistent/x.xml"), std::runtime_error);
}

TEST(SimModels, InvalidModelFileErrorCarriesMuJoCoMessage) {
  char tmpl[] = "/tmp/treward_sim_test_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl, path = dir + "/hopper.xml";
  {
    std::ofstream f(path);
    f << "<mujoco><worldbody><body><geom type=\"sphere\" size=\"0.1\"/><joint type=\"bogus\"/>"
         "</body></worldbody></mujoco>\n";
  }
  EnvOptions opts;
  opts.model_dir = dir;
  try {
    Task::make("hopper", opts);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("bogus"), std::string::npos) << "MuJoCo's message missing: " << what;
  }
  std::remove(path.c_str());
  std::remove(dir.c_str());
}

TEST(SimModels, SearchPathHonoursEnvironment) {
  ::setenv("TREWARD_MODEL_DIR", "/some/where", 1);
  auto dirs = treward::sim::modelSearchPath();
  ::unsetenv("TREWARD_MODEL_DIR");
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(dirs.front(), "/some/where");
  // an explicit directory is the only entry
  auto one = treward::sim::modelSearchPath("/explicit");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], "/explicit");
  // an env dir without the file falls through to the compiled-in dirs
  ::setenv("TREWARD_MODEL_DIR", "/nonexistent/treward_env_dir", 1);
  EXPECT_NO_THROW(findModelFile("hopper.xml"));
  ::unsetenv("TREWARD_MODEL_DIR");
}
