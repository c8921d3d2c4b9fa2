// rostest of rosio::readRobotTrajectories(): the example robot is simulated here, its
// /joint_states and /tf written into bags with the rosbag C++ API as a robot driver and
// robot_state_publisher would, and read back onto the model by name: positions exact, base
// velocities the differences of the base poses, a slower bag resampled with a warning, and
// every mapping error named before anything is read.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>

#include "treward/ros/body_transforms.h"
#include "treward/ros/robot_bag.h"
#include "treward/sim/task.h"

namespace {

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// The task's joint states as a robot driver publishes them (hinge and slide joints by name,
/// positions and velocities), without @p drop_joint.
sensor_msgs::JointState jointStates(const treward::sim::Task& t, const ros::Time& stamp,
                                    const std::string& drop_joint = "") {
  const mjModel* m = t.model();
  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  for (int j : t.jointStateJoints()) {
    const std::string name = mj_id2name(m, mjOBJ_JOINT, j);
    if (name == drop_joint) continue;
    js.name.push_back(name);
    js.position.push_back(t.data()->qpos[m->jnt_qposadr[j]]);
    js.velocity.push_back(t.data()->qvel[m->jnt_dofadr[j]]);
  }
  return js;
}

struct Recording {
  std::vector<std::vector<std::vector<double>>> obs;  // episode, step, observation
};

/// The example robot in a temporary directory (a robot given only by files outside the package).
class RobotBag : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/treward_robot_bag_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    const std::string src = std::string(TREWARD_SOURCE_DIR) + "/examples/robots/strider/";
    std::ofstream(dir_ + "/strider.urdf") << readText(src + "strider.urdf");
    std::ofstream(dir_ + "/strider.yaml") << readText(src + "strider.yaml");
    task_ = dir_ + "/strider.yaml";
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  /// @p episodes episodes of @p steps steps with fixed sinusoidal actions; every @p every-th
  /// state goes into the bag; @p extra_joint / @p drop_joint alter the joint names; @p tf off
  /// leaves /tf out.
  Recording record(const std::string& path, int episodes, int steps, int every = 1,
                   const std::string& extra_joint = "", const std::string& drop_joint = "", bool with_tf = true,
                   int lost_tf_step = -1) {
    Recording rec;
    auto t = treward::sim::Task::make(task_);
    const mjModel* m = t->model();
    const std::vector<std::string> frames = treward::rosio::bodyFrameNames(m, "world");
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    double clock = 100.0;
    std::vector<double> obs(t->obsDim()), act(t->actDim());
    for (int e = 0; e < episodes; ++e) {
      rec.obs.emplace_back();
      t->reset(static_cast<uint64_t>(e), obs.data());
      for (int k = 0; k <= steps; ++k) {
        if (k > 0) {
          for (int a = 0; a < t->actDim(); ++a) act[a] = std::sin(0.3 * k + a + e);
          t->step(act.data(), obs.data());
          clock += t->dt();
        }
        rec.obs.back().push_back(obs);
        if (k % every) continue;
        const ros::Time stamp(clock);
        sensor_msgs::JointState js = jointStates(*t, stamp, drop_joint);
        if (!extra_joint.empty()) {
          js.name.push_back(extra_joint);
          js.position.push_back(0.0);
          js.velocity.push_back(0.0);
        }
        bag.write("/joint_states", stamp, js);
        // lost_tf_step: the /tf message of that step lost in recording; -2: tf only at the start
        if (!with_tf || k == lost_tf_step || (lost_tf_step == -2 && k > 0)) continue;
        tf2_msgs::TFMessage tf;  // world -> every body at this state's pose, as the sim node sends it
        treward::rosio::bodyTransforms(m, t->kinematics(), frames, stamp, tf.transforms);
        bag.write("/tf", stamp, tf);
      }
      clock += 2.0;  // a gap between episodes
    }
    bag.close();
    return rec;
  }
  std::string bagPath(const std::string& name) const { return dir_ + "/" + name + ".bag"; }
  /// The std::runtime_error reading bag @p name throws ("" when it reads).
  std::string readError(const std::string& name) const {
    try {
      treward::rosio::readRobotTrajectories(bagPath(name), task_);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  std::string dir_, task_;
};

}  // namespace

TEST_F(RobotBag, JointStatesAndTfMapOntoTheModel) {
  const Recording rec = record(bagPath("full"), 3, 40);
  std::string warning = "unset";
  const auto set = treward::rosio::readRobotTrajectories(bagPath("full"), task_, {}, &warning);
  EXPECT_EQ(warning, "");  // recorded at the control rate
  ASSERT_EQ(set.trajectories.size(), 3u);  // split on the 2 s gaps
  auto t = treward::sim::Task::make(task_);
  EXPECT_EQ(set.state_names, t->stateNames());
  const double dt = t->dt();
  for (std::size_t e = 0; e < 3; ++e) {
    const auto& traj = set.trajectories[e];
    ASSERT_EQ(traj.rows(), 41);
    for (int k = 0; k <= 40; ++k) {
      const auto& truth = rec.obs[e][k];
      // positions (rootz, rooty from tf; the legs from /joint_states): exact
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(traj(k, i), truth[i], 1e-9) << set.state_names[i] << " step " << k;
      // leg velocities from /joint_states: exact
      for (int i = 10; i < 13; ++i) EXPECT_NEAR(traj(k, i), truth[i], 1e-9) << set.state_names[i] << " step " << k;
      // base velocities: differences of the base poses (backward; forward on the first state)
      const int a = k > 0 ? k - 1 : 0, b = k > 0 ? k : 1;
      EXPECT_NEAR(traj(k, 7), (rec.obs[e][b][0] - rec.obs[e][a][0]) / dt, 1e-6) << "rootz_vel step " << k;
      EXPECT_NEAR(traj(k, 8), (rec.obs[e][b][1] - rec.obs[e][a][1]) / dt, 1e-6) << "rooty_vel step " << k;
    }
  }
}

TEST_F(RobotBag, AJointStateWithoutItsTransformIsLeftOutWithAWarning) {
  record(bagPath("lost"), 3, 40, 1, "", "", true, /*lost_tf_step=*/40);  // the last state of each episode
  std::string warning;
  const auto set = treward::rosio::readRobotTrajectories(bagPath("lost"), task_, {}, &warning);
  EXPECT_NE(warning.find("3 of 123 joint-state messages had no base transform"), std::string::npos) << warning;
  ASSERT_EQ(set.trajectories.size(), 3u);
  EXPECT_EQ(set.trajectories[0].rows(), 40);
  // With most transforms lost the bag is refused, naming tf2's reason.
  record(bagPath("tf_at_start"), 3, 40, 1, "", "", true, /*lost_tf_step=*/-2);
  const std::string msg = readError("tf_at_start");
  ASSERT_FALSE(msg.empty()) << "expected an error";
  EXPECT_NE(msg.find("120 of 123 joint-state messages have no base transform"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no transform world -> torso within 0.1 s after it"), std::string::npos) << msg;
}

TEST_F(RobotBag, SlowerBagIsResampledWithAWarningNamingBothRates) {
  record(bagPath("slow"), 3, 40, /*every=*/2);  // 10 Hz of a 20 Hz robot
  std::string warning;
  const auto set = treward::rosio::readRobotTrajectories(bagPath("slow"), task_, {}, &warning);
  EXPECT_NE(warning.find("10 Hz"), std::string::npos) << warning;
  EXPECT_NE(warning.find("20 Hz"), std::string::npos) << warning;
  ASSERT_EQ(set.trajectories.size(), 3u);
  EXPECT_EQ(set.trajectories[0].rows(), 41);  // 21 messages over 2 s -> 41 states at 20 Hz
}

TEST_F(RobotBag, EveryNameThatDoesNotMapIsNamedAtOnce) {
  record(bagPath("names"), 3, 10, 1, /*extra=*/"gripper", /*drop=*/"front_knee");
  const std::string msg = readError("names");
  ASSERT_FALSE(msg.empty()) << "expected an error";
  EXPECT_NE(msg.find("gripper"), std::string::npos) << msg;  // named, for context
  EXPECT_NE(msg.find("lack: front_knee"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/joint_states"), std::string::npos) << msg;
}

TEST_F(RobotBag, ADriversExtraJointIsIgnoredWithOneWarning) {
  const Recording rec = record(bagPath("extra"), 2, 10, 1, /*extra=*/"gripper");
  std::string warning;
  const auto set = treward::rosio::readRobotTrajectories(bagPath("extra"), task_, {}, &warning);
  ASSERT_EQ(set.trajectories.size(), 2u);
  EXPECT_NE(warning.find("are ignored: gripper"), std::string::npos) << warning;
  EXPECT_NE(warning.find("robot.bag.ignore_joints"), std::string::npos) << warning;
  EXPECT_NEAR(set.trajectories[1](4, 2), rec.obs[1][4][2], 1e-9);  // the robot's joints as recorded
  // listed in ignore_joints: no warning
  std::string yaml = readText(task_);
  const std::string line = "    joint_states: /joint_states";
  ASSERT_NE(yaml.find(line), std::string::npos);
  yaml.replace(yaml.find(line), line.size(), line + "\n    ignore_joints: [gripper]");
  std::ofstream(dir_ + "/strider_ignore.yaml") << yaml;
  treward::rosio::readRobotTrajectories(bagPath("extra"), dir_ + "/strider_ignore.yaml", {}, &warning);
  EXPECT_EQ(warning.find("gripper"), std::string::npos) << warning;
}

// A bag written to look like a real driver's: stamps with jitter, a second episode recorded at
// half the rate, an extra joint, the base's tf through a static frame (/tf_static world -> odom,
// /tf odom -> bodies) and a 0.3 s stretch of lost messages that is not an episode end.
TEST_F(RobotBag, ARealDriversBagIsRead) {
  auto t = treward::sim::Task::make(task_);
  const mjModel* m = t->model();
  const std::vector<std::string> frames = treward::rosio::bodyFrameNames(m, "odom");
  const std::string path = bagPath("driver");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    tf2_msgs::TFMessage stat;
    geometry_msgs::TransformStamped w;
    w.header.stamp = ros::Time(100.0);
    w.header.frame_id = "world";
    w.child_frame_id = "odom";
    w.transform.rotation.w = 1.0;
    stat.transforms.push_back(w);
    bag.write("/tf_static", ros::Time(100.0), stat);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);  // of a control period
    double clock = 100.0;
    std::vector<double> obs(t->obsDim()), act(t->actDim());
    for (int e = 0; e < 2; ++e) {
      const int every = e == 0 ? 1 : 2;  // episode 1 at 10 Hz
      t->reset(static_cast<uint64_t>(e), obs.data());
      for (int k = 0; k <= 80; ++k) {
        if (k > 0) {
          for (int a = 0; a < t->actDim(); ++a) act[a] = std::sin(0.3 * k + a + e);
          t->step(act.data(), obs.data());
          clock += t->dt();
        }
        if (k % every) continue;
        if (e == 0 && k >= 40 && k < 46) continue;  // 0.3 s lost
        const ros::Time stamp(clock + jitter(rng) * t->dt());
        sensor_msgs::JointState js = jointStates(*t, stamp);
        js.name.insert(js.name.begin(), "camera_pan");  // the driver's own joint, first
        js.position.insert(js.position.begin(), 0.1);
        js.velocity.insert(js.velocity.begin(), 0.0);
        bag.write("/joint_states", stamp, js);
        tf2_msgs::TFMessage tf;
        treward::rosio::bodyTransforms(m, t->kinematics(), frames, stamp, tf.transforms);
        bag.write("/tf", stamp, tf);
      }
      clock += 2.0;
    }
    bag.close();
  }
  std::string warning;
  const auto set = treward::rosio::readRobotTrajectories(path, task_, {}, &warning);
  ASSERT_EQ(set.trajectories.size(), 2u) << warning;  // the lost stretch is no episode end
  EXPECT_EQ(set.trajectories[0].rows(), 81 - 6);        // jitter: the 20 Hz episode as recorded
  EXPECT_EQ(set.trajectories[1].rows(), 81);            // 41 messages at 10 Hz resampled to 20 Hz
  EXPECT_NE(warning.find("camera_pan"), std::string::npos) << warning;
  EXPECT_NE(warning.find("10 Hz (trajectory 1)"), std::string::npos) << warning;
  EXPECT_EQ(warning.find("trajectory 0"), std::string::npos) << warning;
  for (Eigen::Index r = 0; r < set.trajectories[0].rows(); ++r)
    EXPECT_TRUE(set.trajectories[0].row(r).allFinite()) << r;
  // with the lost stretch taken as an episode end (time_gap below it): three trajectories
  treward::rosio::RobotBagOptions split;
  split.time_gap = 0.2;
  EXPECT_EQ(treward::rosio::readRobotTrajectories(path, task_, split).trajectories.size(), 3u);
}

// The base from motion capture (robot.bag.base_pose): a PoseStamped, or a TransformStamped, of
// the torso in the world frame instead of tf.
TEST_F(RobotBag, ABasePoseFromMotionCaptureMapsLikeTf) {
  std::string yaml = readText(task_);
  const std::string line = "    base_frames: {parent: world, child: torso}";
  ASSERT_NE(yaml.find(line), std::string::npos);
  for (const std::string type : {"pose", "transform"}) {
    std::string y = yaml;
    y.replace(y.find(line), line.size(), "    base_pose: {topic: /mocap/torso, body: torso}");
    const std::string task = dir_ + "/strider_mocap_" + type + ".yaml";
    std::ofstream(task) << y;
    auto t = treward::sim::Task::make(task_);
    const mjModel* m = t->model();
    const int torso = mj_name2id(m, mjOBJ_BODY, "torso");
    const std::string path = bagPath("mocap_" + type);
    std::vector<std::vector<double>> recorded;
    {
      rosbag::Bag bag(path, rosbag::bagmode::Write);
      std::vector<double> obs(t->obsDim()), act(t->actDim());
      double clock = 100.0;
      for (int e = 0; e < 2; ++e) {
        t->reset(static_cast<uint64_t>(e), obs.data());
        for (int k = 0; k <= 30; ++k) {
          if (k > 0) {
            for (int a = 0; a < t->actDim(); ++a) act[a] = std::sin(0.3 * k + a + e);
            t->step(act.data(), obs.data());
            clock += t->dt();
          }
          if (e == 0) recorded.push_back(obs);
          const ros::Time stamp(clock);
          bag.write("/joint_states", stamp, jointStates(*t, stamp));
          const mjData* d = t->kinematics();
          const double* p = d->xpos + 3 * torso;
          const double* q = d->xquat + 4 * torso;
          if (type == "pose") {
            geometry_msgs::PoseStamped ps;
            ps.header.stamp = stamp;
            ps.header.frame_id = "world";
            ps.pose.position.x = p[0], ps.pose.position.y = p[1], ps.pose.position.z = p[2];
            ps.pose.orientation.w = q[0], ps.pose.orientation.x = q[1], ps.pose.orientation.y = q[2], ps.pose.orientation.z = q[3];
            bag.write("/mocap/torso", stamp, ps);
          } else {
            geometry_msgs::TransformStamped ts;
            ts.header.stamp = stamp;
            ts.header.frame_id = "world";
            ts.child_frame_id = "torso";
            ts.transform.translation.x = p[0], ts.transform.translation.y = p[1], ts.transform.translation.z = p[2];
            ts.transform.rotation.w = q[0], ts.transform.rotation.x = q[1], ts.transform.rotation.y = q[2], ts.transform.rotation.z = q[3];
            bag.write("/mocap/torso", stamp, ts);
          }
        }
        clock += 2.0;
      }
      bag.close();
    }
    const auto set = treward::rosio::readRobotTrajectories(path, task);
    ASSERT_EQ(set.trajectories.size(), 2u) << type;
    ASSERT_EQ(set.trajectories[0].rows(), 31) << type;
    for (int r = 0; r < 31; ++r) {
      EXPECT_NEAR(set.trajectories[0](r, 0), recorded[static_cast<std::size_t>(r)][0], 1e-6) << type << " rootz " << r;
      EXPECT_NEAR(set.trajectories[0](r, 1), recorded[static_cast<std::size_t>(r)][1], 1e-6) << type << " rooty " << r;
      EXPECT_NEAR(set.trajectories[0](r, 2), recorded[static_cast<std::size_t>(r)][2], 1e-9) << type << " a joint " << r;
    }
  }
  // no such topic: named, with the bag's topics
  std::string y = yaml;
  y.replace(y.find(line), line.size(), "    base_pose: {topic: /vicon/torso, body: torso}");
  std::ofstream(dir_ + "/strider_vicon.yaml") << y;
  try {
    treward::rosio::readRobotTrajectories(bagPath("mocap_pose"), dir_ + "/strider_vicon.yaml");
    FAIL() << "a missing pose topic was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no topic /vicon/torso (robot.bag.base_pose"), std::string::npos) << e.what();
  }
}

TEST_F(RobotBag, MissingTfIsNamed) {
  record(bagPath("notf"), 3, 10, 1, "", "", /*with_tf=*/false);
  const std::string msg = readError("notf");
  ASSERT_FALSE(msg.empty()) << "expected an error";
  EXPECT_NE(msg.find("no /tf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("world -> torso"), std::string::npos) << msg;
}

TEST_F(RobotBag, ABagItsRecorderDidNotCloseIsRefusedWithTheReindexCommand) {
  // a recorder killed mid-bag leaves NAME.bag.active: the chunks written so far, no index
  record(bagPath("whole"), 2, 40);
  const std::string whole = readText(bagPath("whole"));
  const std::string active = dir_ + "/crashed.bag.active";
  std::ofstream(active, std::ios::binary) << whole.substr(0, whole.size() / 2);
  std::string msg;
  try {
    treward::rosio::readRobotTrajectories(active, task_);
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  ASSERT_FALSE(msg.empty()) << "an unindexed bag was read";
  EXPECT_NE(msg.find(active + ": cannot open as a rosbag"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rosbag reindex " + active), std::string::npos) << msg;
  // a file that is no bag at all gets no reindex advice
  std::ofstream(dir_ + "/text.bag") << "not a bag\n";
  try {
    treward::rosio::readRobotTrajectories(dir_ + "/text.bag", task_);
    FAIL() << "a text file was read as a bag";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find("reindex"), std::string::npos) << e.what();
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
