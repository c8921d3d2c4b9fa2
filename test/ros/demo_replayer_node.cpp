// rostest of the bag reader and the demo_replayer: bags are written here with the rosbag C++
// API (JointState with time gaps, treward/State with episodes, Odometry, Float64MultiArray with
// an episode topic), read back, sent through select_features, and every bad-input error checked.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64MultiArray.h>
#include <treward/EpisodeReturn.h>
#include <treward/FeatureSelection.h>
#include <treward/State.h>

#include "treward/io/selection_config.h"
#include "treward/io/selection_run.h"
#include "treward/io/selection_run.h"
#include "treward/io/task_file.h"
#include "treward/io/task_file.h"
#include "treward/ros/bag_reader.h"
#include "treward/ros/conversions.h"
#include "treward/ros/demo_replayer_node.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/ros/selection_pipeline.h"

namespace {

using treward::rosio::BagReadOptions;
using treward::rosio::InputType;
using treward::rosio::readTrajectories;

std::string tmpPath(const std::string& name) {
  return "/tmp/treward_replayer_test_" + std::to_string(::getpid()) + "_" + name;
}

// Expected joint values of episode e, step k (hip, knee, ankle; velocities = derivative).
double jointPos(int e, int k, int j) { return std::sin(0.1 * k * (j + 1) + e) + 0.3 * e * (j - 1); }
double jointVel(int e, int k, int j) { return 0.1 * (j + 1) * std::cos(0.1 * k * (j + 1) + e); }

/// 5 episodes of 40 JointState messages at 100 Hz separated by 1 s, joints hip, knee, ankle
/// (the message order changes every other message), plus /other Float64MultiArray messages.
std::string writeJointStateBag(const std::string& name, int episodes = 5, int steps = 40) {
  const std::string path = tmpPath(name);
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  double t = 10.0;
  const std::vector<std::string> names = {"hip", "knee", "ankle"};
  for (int e = 0; e < episodes; ++e) {
    for (int k = 0; k < steps; ++k) {
      sensor_msgs::JointState m;
      m.header.stamp = ros::Time(t);
      std::vector<int> order = k % 2 ? std::vector<int>{2, 0, 1} : std::vector<int>{0, 1, 2};
      for (int j : order) {
        m.name.push_back(names[j]);
        m.position.push_back(jointPos(e, k, j));
        m.velocity.push_back(jointVel(e, k, j));
      }
      bag.write("/joint_states", ros::Time(t), m);
      if (k == 0) {
        std_msgs::Float64MultiArray o;
        o.data = {1.0, 2.0};
        bag.write("/other", ros::Time(t), o);
      }
      t += 0.01;
    }
    t += 1.0;
  }
  bag.close();
  return path;
}

// State value of episode e, step k, dimension j.
double stateVal(int e, int k, int j, double shift) {
  return std::cos(0.05 * k * (j + 1) + 0.7 * e) + shift * j;
}

/// /toy/state: `episodes` episodes of `steps` states (3 dims) with the episode field; the
/// last expert episode restarts at step 0 half-way without changing its episode number.
/// /toy/non_expert_state: 2 episodes; /toy/episode_return: one per expert episode.
std::string writeStateBag(const std::string& name, int episodes = 4, int steps = 30) {
  const std::string path = tmpPath(name);
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  double t = 1.0;
  for (int e = 0; e < episodes; ++e) {
    for (int k = 0; k < steps; ++k) {
      treward::State s;
      s.header.stamp = ros::Time(t);
      s.episode = static_cast<uint32_t>(e);
      s.step = static_cast<uint32_t>(e == episodes - 1 && k >= steps / 2 ? k - steps / 2 : k);
      for (int j = 0; j < 3; ++j) s.data.push_back(stateVal(e, k, j, 0.0));
      bag.write("/toy/state", s.header.stamp, s);
      t += 0.05;  // no time gaps: splitting must come from episode / step
    }
    treward::EpisodeReturn r;
    r.header.stamp = ros::Time(t);
    r.episode = static_cast<uint32_t>(e);
    r.steps = static_cast<uint32_t>(steps);
    r.ground_truth_return = 100.0 + e;
    bag.write("/toy/episode_return", r.header.stamp, r);
  }
  for (int e = 0; e < 2; ++e)
    for (int k = 0; k < steps; ++k) {
      treward::State s;
      s.header.stamp = ros::Time(t);
      s.episode = static_cast<uint32_t>(e);
      s.step = static_cast<uint32_t>(k);
      for (int j = 0; j < 3; ++j) s.data.push_back(stateVal(e, k, j, 2.0));
      bag.write("/toy/non_expert_state", s.header.stamp, s);
      t += 0.05;
    }
  bag.close();
  return path;
}

/// Throws, and the message contains every one of @p parts.
template <class F>
void expectError(F f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << parts.front();
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

// ---- bag reader ------------------------------------------------------------------------------

TEST(BagReader, JointStateSplitsOnTimeGapsInConfiguredOrder) {
  const std::string bag = writeJointStateBag("js.bag");
  BagReadOptions o;
  o.topic = "/joint_states";
  o.joints = {"knee", "hip"};
  const auto set = readTrajectories(bag, o);
  EXPECT_EQ(set.type, InputType::JointState);
  EXPECT_EQ(set.stamp_source, treward::rosio::StampSource::Header);
  EXPECT_EQ(set.state_names, (std::vector<std::string>{"knee", "hip", "knee_vel", "hip_vel"}));
  ASSERT_EQ(set.trajectories.size(), 5u);
  EXPECT_EQ(set.messages_read, 200u);
  for (int e = 0; e < 5; ++e) {
    const auto& tr = set.trajectories[e];
    ASSERT_EQ(tr.rows(), 40);
    ASSERT_EQ(tr.cols(), 4);
    for (int k = 0; k < 40; ++k) {
      EXPECT_DOUBLE_EQ(tr(k, 0), jointPos(e, k, 1));
      EXPECT_DOUBLE_EQ(tr(k, 1), jointPos(e, k, 0));
      EXPECT_DOUBLE_EQ(tr(k, 2), jointVel(e, k, 1));
      EXPECT_DOUBLE_EQ(tr(k, 3), jointVel(e, k, 0));
    }
    EXPECT_NEAR(set.start_times[e], 10.0 + e * 1.4, 1e-6);
  }
  // Default joints: the first message's names, in its order; positions only.
  o.joints.clear();
  o.joint_velocities = false;
  const auto all = readTrajectories(bag, o);
  EXPECT_EQ(all.state_names, (std::vector<std::string>{"hip", "knee", "ankle"}));
  ASSERT_EQ(all.trajectories.size(), 5u);
  EXPECT_DOUBLE_EQ(all.trajectories[2](3, 2), jointPos(2, 3, 2));  // reordered message
  // A larger gap threshold merges everything; max_trajectories keeps the first ones.
  o.time_gap = 5.0;
  EXPECT_EQ(readTrajectories(bag, o).trajectories.size(), 1u);
  o.time_gap = 0.5;
  o.max_trajectories = 3;
  const auto three = readTrajectories(bag, o);
  ASSERT_EQ(three.trajectories.size(), 3u);
  EXPECT_EQ(three.messages_read, 120u);
  // Receipt times give the same split here.
  o.max_trajectories = 0;
  o.stamp_source = treward::rosio::StampSource::Receipt;
  EXPECT_EQ(readTrajectories(bag, o).trajectories.size(), 5u);
  std::remove(bag.c_str());
}

TEST(BagReader, StateSplitsOnEpisodeAndStepReset) {
  const std::string bag = writeStateBag("state.bag");
  BagReadOptions o;
  o.topic = "/toy/state";
  const auto set = readTrajectories(bag, o);
  EXPECT_EQ(set.type, InputType::State);
  EXPECT_TRUE(set.state_names.empty());
  ASSERT_EQ(set.trajectories.size(), 5u);  // 4 episodes, the last one split at its step reset
  EXPECT_EQ(set.episode_ids, (std::vector<int64_t>{0, 1, 2, 3, 3}));
  EXPECT_EQ(set.trajectories[0].rows(), 30);
  EXPECT_EQ(set.trajectories[3].rows(), 15);
  EXPECT_EQ(set.trajectories[4].rows(), 15);
  EXPECT_DOUBLE_EQ(set.trajectories[1](4, 2), stateVal(1, 4, 2, 0.0));
  EXPECT_DOUBLE_EQ(set.trajectories[4](0, 0), stateVal(3, 15, 0, 0.0));
  const auto returns = treward::rosio::readEpisodeReturns(bag, "/toy/episode_return");
  ASSERT_EQ(returns.size(), 4u);
  EXPECT_EQ(returns[2].episode, 2u);
  EXPECT_EQ(returns[2].steps, 30u);
  EXPECT_DOUBLE_EQ(returns[2].ground_truth_return, 102.0);
  EXPECT_TRUE(treward::rosio::readEpisodeReturns(bag, "/absent").empty());
  expectError([&] { treward::rosio::readEpisodeReturns(bag, "/toy/state"); },
              {"/toy/state", "EpisodeReturn"});
  std::remove(bag.c_str());
}

TEST(BagReader, OdometryFieldsAndFloat64MultiArrayWithEpisodeTopic) {
  const std::string path = tmpPath("odom.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 12; ++i) {
      nav_msgs::Odometry m;
      m.header.stamp = ros::Time(5.0 + 0.1 * i + (i >= 6 ? 2.0 : 0.0));  // gap before i = 6
      m.pose.pose.position.z = 0.1 * i;
      m.pose.pose.orientation.w = 1.0 - 0.01 * i;
      m.pose.pose.orientation.x = 0.02 * i;
      m.twist.twist.linear.x = 2.0 * i;
      m.twist.twist.angular.z = -1.0 * i;
      bag.write("/odom", m.header.stamp, m);
      std_msgs::Float64MultiArray a;
      a.layout.data_offset = 1;
      a.data = {99.0, 1.0 * i, 2.0 * i};
      bag.write("/array", ros::Time(20.0 + 0.01 * i), a);  // no gaps: split on /new_episode
      if (i % 4 == 3)
        bag.write("/new_episode", ros::Time(20.0 + 0.01 * i + 0.001), std_msgs::Empty());
    }
  }
  BagReadOptions o;
  o.topic = "/odom";
  o.odom_fields = {"position.z", "orientation", "twist.linear.x", "angular.z"};
  const auto odom = readTrajectories(path, o);
  EXPECT_EQ(odom.state_names,
            (std::vector<std::string>{"position.z", "orientation.x", "orientation.y",
                                      "orientation.z", "orientation.w", "linear.x", "angular.z"}));
  ASSERT_EQ(odom.trajectories.size(), 2u);
  ASSERT_EQ(odom.trajectories[1].rows(), 6);
  const int i = 8;
  const auto row = odom.trajectories[1].row(i - 6);
  EXPECT_DOUBLE_EQ(row[0], 0.1 * i);
  EXPECT_DOUBLE_EQ(row[1], 0.02 * i);
  EXPECT_DOUBLE_EQ(row[4], 1.0 - 0.01 * i);
  EXPECT_DOUBLE_EQ(row[5], 2.0 * i);
  EXPECT_DOUBLE_EQ(row[6], -1.0 * i);
  expectError([&] { treward::rosio::parseOdometryField("twist.position.x"); },
              {"twist.position.x"});
  expectError([&] { treward::rosio::parseOdometryField("orientation.q"); },
              {"orientation.q", "accepted"});

  BagReadOptions a;
  a.topic = "/array";
  a.episode_topic = "/new_episode";
  const auto arr = readTrajectories(path, a);
  ASSERT_EQ(arr.trajectories.size(), 3u);
  EXPECT_EQ(arr.trajectories[0].rows(), 4);
  EXPECT_EQ(arr.trajectories[2].rows(), 4);
  EXPECT_EQ(arr.trajectories[1].cols(), 2);  // data_offset skips the first value
  EXPECT_DOUBLE_EQ(arr.trajectories[1](1, 1), 2.0 * 5);
  a.episode_topic.clear();
  EXPECT_EQ(readTrajectories(path, a).trajectories.size(), 1u);
  std::remove(path.c_str());
}

TEST(BagReader, BadInputErrors) {
  const std::string js = writeJointStateBag("errors.bag", 2);
  BagReadOptions o;
  // Unknown topic: the message lists the bag's topics with their types.
  o.topic = "/nope";
  expectError([&] { readTrajectories(js, o); }, {"/nope", "/joint_states", "sensor_msgs/JointState",
                                                 "/other", "std_msgs/Float64MultiArray"});
  // Wrong configured type.
  o.topic = "/joint_states";
  o.type = InputType::Odometry;
  expectError([&] { readTrajectories(js, o); },
              {"/joint_states", "sensor_msgs/JointState", "nav_msgs/Odometry"});
  o.type = InputType::Auto;
  // A missing joint.
  o.joints = {"hip", "elbow"};
  expectError([&] { readTrajectories(js, o); }, {"elbow", "hip, knee, ankle"});
  o.joints.clear();
  // Too few trajectories (2 episodes).
  o.min_trajectories = 3;
  expectError([&] { readTrajectories(js, o); }, {"2 trajectories", "3"});
  // Nonexistent file, non-bag file, empty bag.
  expectError([&] { readTrajectories("/nonexistent/x.bag", o); }, {"/nonexistent/x.bag"});
  const std::string empty = tmpPath("empty.bag");
  { rosbag::Bag b(empty, rosbag::bagmode::Write); }
  expectError([&] { readTrajectories(empty, o); }, {empty, "empty"});
  treward::rosio::DemoSource empty_source;
  empty_source.bag = empty;
  empty_source.task = "toy";
  expectError([&] { treward::rosio::loadDemos(empty_source); }, {"empty"});
  // Ragged dimensions and NaN, named by trajectory and step.
  const std::string bad = tmpPath("bad.bag");
  {
    rosbag::Bag b(bad, rosbag::bagmode::Write);
    for (int e = 0; e < 3; ++e)
      for (int k = 0; k < 10; ++k) {
        treward::State s;
        s.header.stamp = ros::Time(1.0 + e * 10 + k * 0.1);
        s.episode = e;
        s.step = k;
        s.data = {1.0 * k, 2.0 * e, 3.0};
        if (e == 1 && k == 4) s.data.push_back(4.0);
        b.write("/ragged", s.header.stamp, s);
        if (e == 2 && k == 6) s.data[1] = std::numeric_limits<double>::quiet_NaN();
        if (e == 1 && k == 4) s.data.pop_back();
        b.write("/nan", s.header.stamp, s);
      }
    std_msgs::Float64MultiArray arr;
    arr.data = {1.0};
    b.write("/array", ros::Time(1.0), arr);
  }
  o.topic = "/ragged";
  expectError([&] { readTrajectories(bad, o); },
              {"trajectory 1", "step 4", "4 values", "3", "ragged"});
  o.topic = "/nan";
  expectError([&] { readTrajectories(bad, o); }, {"trajectory 2", "step 6", "dimension 1", "nan"});
  // Configured type that does not match.
  o.topic = "/array";
  o.type = InputType::State;
  expectError([&] { readTrajectories(bad, o); },
              {"/array", "std_msgs/Float64MultiArray", "treward/State"});
  // Odometry field typo fails before the bag is read.
  o.type = InputType::Auto;
  o.odom_fields = {"positon.x"};
  expectError([&] { readTrajectories(bad, o); }, {"positon.x"});
  for (const auto& p : {js, empty, bad}) std::remove(p.c_str());
}

// ---- pipeline + replayer node ------------------------------------------------------------------

class ReplayerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sub_ = nh_.subscribe<treward::FeatureSelection>(
        "feature_selection", 5, [this](const treward::FeatureSelection::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mu_);
          selections_.push_back(*m);
        });
  }
  /// Wait for a feature_selection with these term exprs.
  bool published(const treward::SelectFeatures::Response& r, double timeout = 10.0) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < end) {
      {
        std::lock_guard<std::mutex> l(mu_);
        for (const auto& s : selections_) {
          if (s.model.terms.size() != r.model.terms.size() || s.scores != r.scores) continue;
          bool same = true;
          for (std::size_t k = 0; k < s.model.terms.size(); ++k)
            same = same && s.model.terms[k].expr == r.model.terms[k].expr;
          if (same) return true;
        }
      }
      ros::WallDuration(0.02).sleep();
    }
    return false;
  }
  ros::NodeHandle nh_;
  ros::Subscriber sub_;
  std::mutex mu_;
  std::vector<treward::FeatureSelection> selections_;
};

TEST_F(ReplayerTest, JointStateBagThroughTheService) {
  const std::string bag = writeJointStateBag("replay_js.bag");
  ros::NodeHandle pnh("~js");
  pnh.setParam("bag", bag);
  pnh.setParam("topic", "/joint_states");
  pnh.setParam("type", "joint_state");
  pnh.setParam("joints", std::vector<std::string>{"hip", "knee"});
  pnh.setParam("wait_timeout", 30.0);
  treward::rosio::DemoReplayerNode node(nh_, pnh);
  const auto& demos = node.readDemos();
  ASSERT_EQ(demos.expert.trajectories.size(), 5u);
  EXPECT_TRUE(demos.non_expert.trajectories.empty());
  EXPECT_DOUBLE_EQ(demos.expert.trajectories[4](39, 3), jointVel(4, 39, 1));
  const auto req = node.makeRequest();
  ASSERT_EQ(req.expert.size(), 5u);
  EXPECT_EQ(req.expert[0].dim, 4u);
  EXPECT_EQ(req.expert[0].data.size(), 160u);
  ASSERT_TRUE(node.run()) << node.response().message;
  const auto& r = node.response();
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.model.state_names, (std::vector<std::string>{"hip", "knee", "hip_vel", "knee_vel"}));
  EXPECT_EQ(r.model.terms.size(), 4u);     // the selector's config: k = 4
  EXPECT_EQ(r.candidates_evaluated, 14u);  // degree <= 2 on 4 dims
  for (std::size_t k = 1; k < r.scores.size(); ++k) EXPECT_GE(r.scores[k - 1], r.scores[k]);
  EXPECT_TRUE(published(r)) << "the selection was not published on feature_selection";

  // The offline pipeline on the same bag and config gives the same selection.
  treward::rosio::DemoSource src;
  src.bag = bag;
  src.topic = "/joint_states";
  src.read.joints = {"hip", "knee"};
  std::string config;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("config", config))
      << "~config (the selector's config) not set";
  const auto task = treward::io::loadTaskFile("", config);
  const auto d = treward::rosio::loadDemos(src);
  const auto names = treward::io::resolveStateNames(
      {}, d.expert.state_names, task->state_names, d.expert.dim(), task->path);
  const auto out =
      treward::io::runSelection(d.expert.trajectories, {}, names, "", task->selection);
  ASSERT_EQ(out.record.model.numTerms(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(out.record.model.termExpr(k), r.model.terms[k].expr);
    EXPECT_DOUBLE_EQ(out.record.scores[k], r.scores[k]);
  }
  // FeatureSelection <-> SelectionRecord.
  const treward::FeatureSelection msg = treward::rosio::toMsg(out.record);
  EXPECT_EQ(msg.expectation, "sum");
  EXPECT_DOUBLE_EQ(msg.expert_mean_length, 40.0);
  EXPECT_EQ(msg.candidates_evaluated, 14u);
  const treward::io::SelectionRecord back = treward::rosio::fromMsg(msg);
  ASSERT_EQ(back.model.numTerms(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(back.model.monomials()[k], out.record.model.monomials()[k]);
    EXPECT_DOUBLE_EQ(back.model.weights()[k], out.record.model.weights()[k]);
    EXPECT_DOUBLE_EQ(back.mu_e[k], out.record.mu_e[k]);
  }
  EXPECT_EQ(back.model.stateNames(), out.record.model.stateNames());
  // the bootstrap selection frequencies travel in the message
  ASSERT_EQ(out.record.selection_frequency.size(), 4u);
  EXPECT_EQ(back.selection_frequency, out.record.selection_frequency);
  treward::FeatureSelection bad = msg;
  bad.scores.pop_back();
  expectError([&] { treward::rosio::fromMsg(bad); }, {"FeatureSelection", "scores"});
  bad = msg;
  bad.expectation = "median";
  expectError([&] { treward::rosio::fromMsg(bad); }, {"expectation", "median"});
  std::remove(bag.c_str());
}

TEST_F(ReplayerTest, StateBagWithAutoTopicsNonExpertAndNames) {
  const std::string bag = writeStateBag("replay_state.bag", 5);
  ros::NodeHandle pnh("~state");
  pnh.setParam("bag", bag);
  pnh.setParam("task", "toy");  // -> /toy/state and /toy/non_expert_state
  pnh.setParam("state_names", "p, q, r");
  pnh.setParam("num_features", 3);
  treward::rosio::DemoReplayerNode node(nh_, pnh);
  const auto& demos = node.readDemos();
  EXPECT_EQ(demos.expert.topic, "/toy/state");
  EXPECT_EQ(demos.expert.trajectories.size(), 6u);
  EXPECT_EQ(demos.non_expert.topic, "/toy/non_expert_state");
  ASSERT_EQ(demos.non_expert.trajectories.size(), 2u);
  EXPECT_DOUBLE_EQ(demos.non_expert.trajectories[1](2, 2), stateVal(1, 2, 2, 2.0));
  ASSERT_TRUE(node.run()) << node.response().message;
  const auto& r = node.response();
  EXPECT_EQ(r.model.terms.size(), 3u);
  EXPECT_EQ(r.model.state_names, (std::vector<std::string>{"p", "q", "r"}));
  EXPECT_TRUE(published(r));
  // Without a task the single (non-"non_expert") treward/State topic is chosen.
  ros::NodeHandle pnh2("~state2");
  pnh2.setParam("bag", bag);
  pnh2.setParam("non_expert_topic", "none");
  treward::rosio::DemoReplayerNode node2(nh_, pnh2);
  EXPECT_EQ(node2.readDemos().expert.topic, "/toy/state");
  EXPECT_TRUE(node2.readDemos().non_expert.trajectories.empty());
  std::remove(bag.c_str());
}

TEST_F(ReplayerTest, BadParamsBagsAndServiceFailures) {
  // Missing ~bag; bad ~type.
  ros::NodeHandle p0("~nobag");
  expectError([&] { treward::rosio::DemoReplayerNode n(nh_, p0); }, {"bag"});
  ros::NodeHandle p1("~badtype");
  p1.setParam("bag", "/tmp/x.bag");
  p1.setParam("type", "pointcloud");
  expectError([&] { treward::rosio::DemoReplayerNode n(nh_, p1); }, {"pointcloud", "joint_state"});
  // Too few trajectories in the bag: run() throws before calling the service.
  const std::string two = writeJointStateBag("replay_two.bag", 2);
  ros::NodeHandle p2("~two");
  p2.setParam("bag", two);
  p2.setParam("topic", "/joint_states");
  treward::rosio::DemoReplayerNode n2(nh_, p2);
  expectError([&] { n2.run(); }, {"2 trajectories", "at least 3"});
  // Unknown topic lists the topics.
  ros::NodeHandle p3("~unknown");
  p3.setParam("bag", two);
  p3.setParam("topic", "/joint_state");
  treward::rosio::DemoReplayerNode n3(nh_, p3);
  expectError([&] { n3.run(); },
              {"/joint_state", "/joint_states (sensor_msgs/JointState, 80 messages)"});
  // The service refuses (max_degree 9 is out of range): run() returns false with the reason.
  const std::string ok = writeJointStateBag("replay_deg.bag", 4);
  ros::NodeHandle p4("~degree");
  p4.setParam("bag", ok);
  p4.setParam("topic", "/joint_states");
  p4.setParam("max_degree", 9);
  treward::rosio::DemoReplayerNode n4(nh_, p4);
  EXPECT_FALSE(n4.run());
  EXPECT_FALSE(n4.response().success);
  EXPECT_NE(n4.response().message.find("max_degree"), std::string::npos) << n4.response().message;
  // ~state_names of the wrong length.
  ros::NodeHandle p5("~names");
  p5.setParam("bag", ok);
  p5.setParam("topic", "/joint_states");
  p5.setParam("state_names", std::vector<std::string>{"a", "b"});
  treward::rosio::DemoReplayerNode n5(nh_, p5);
  expectError([&] { n5.makeRequest(); }, {"2 names", "6 dimensions"});
  // A service that never appears.
  ros::NodeHandle p6("~noservice");
  p6.setParam("bag", ok);
  p6.setParam("topic", "/joint_states");
  p6.setParam("service", "no_such_service");
  p6.setParam("wait_timeout", 1.0);
  treward::rosio::DemoReplayerNode n6(nh_, p6);
  EXPECT_FALSE(n6.run());
  EXPECT_NE(n6.response().message.find("no_such_service"), std::string::npos);
  for (const auto& p : {two, ok}) std::remove(p.c_str());
}

}  // namespace

// A robot without a task file gets the shipped recipe, not the paper's text settings.
// robot.health.demos: drop leaves out the expert demos in which the robot becomes unhealthy
// (here Walker2d's rootz leaves (0.8, 2)), whatever front end reads the bag; keep reads them
// all.
TEST(LoadDemos, UnhealthyExpertDemosAreDroppedWhenTheTaskFileSaysSo) {
  auto write = [](const std::string& name, const std::vector<int>& fall_at) {
    const std::string path = tmpPath(name);
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    double t = 1.0;
    for (int e = 0; e < static_cast<int>(fall_at.size()); ++e)
      for (int k = 0; k < 20; ++k) {
        treward::State s;
        s.header.stamp = ros::Time(t);
        s.episode = static_cast<uint32_t>(e);
        s.step = static_cast<uint32_t>(k);
        s.data.assign(17, 0.0);
        s.data[0] = fall_at[e] >= 0 && k >= fall_at[e] ? 0.5 : 1.25;  // rootz
        s.data[8] = 1.0 + 0.01 * k;                                      // rootx_vel
        bag.write("/walker/state", s.header.stamp, s);
        t += 0.01;
      }
    bag.close();
    return path;
  };
  std::string text;
  {
    std::ifstream f(treward::io::findTaskFile("walker2d"));
    std::stringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  // the shipped file with its own demos: line (if any) replaced, once by drop and once by keep
  const std::size_t own = text.find("\n    demos:");
  if (own != std::string::npos) text.erase(own, text.find('\n', own + 1) - own);
  const std::string anchor = "  health:";
  ASSERT_NE(text.find(anchor), std::string::npos);
  const std::string drop_file = tmpPath("walker2d_drop.yaml"), keep_file = tmpPath("walker2d_keep.yaml");
  std::ofstream(drop_file) << std::string(text).insert(text.find(anchor) + anchor.size(), "\n    demos: drop");
  std::ofstream(keep_file) << std::string(text).insert(text.find(anchor) + anchor.size(), "\n    demos: keep");

  treward::rosio::DemoSource src;
  src.bag = write("falls.bag", {-1, -1, 7, -1, 19});
  src.task = drop_file;
  const treward::rosio::Demos d = treward::rosio::loadDemos(src);
  ASSERT_EQ(d.expert.trajectories.size(), 3u);
  EXPECT_EQ(d.expert.episode_ids, (std::vector<int64_t>{0, 1, 3}));
  EXPECT_EQ(d.expert.start_times.size(), 3u);
  EXPECT_DOUBLE_EQ(d.expert.trajectories[2](0, 8), 1.0);  // episode 3's own states
  EXPECT_EQ(d.expert.states(), 60u);          // the states held: the kept demos' (the logs count these)
  EXPECT_EQ(d.expert.messages_read, 100u);    // the messages read, the dropped demos' included
  EXPECT_NE(d.warning.find("dropped 2 of 5"), std::string::npos) << d.warning;
  EXPECT_NE(d.warning.find("episode 2 (step 7)"), std::string::npos) << d.warning;
  EXPECT_NE(d.warning.find("episode 4 (step 19)"), std::string::npos) << d.warning;

  src.task = keep_file;  // keep reads every demo
  const treward::rosio::Demos all = treward::rosio::loadDemos(src);
  EXPECT_EQ(all.expert.trajectories.size(), 5u);
  EXPECT_EQ(all.warning.find("dropped"), std::string::npos) << all.warning;

  src.task = drop_file;  // fewer than 3 healthy demos: an error that says what to do
  src.bag = write("mostly_falls.bag", {3, -1, 5, -1});
  expectError([&] { treward::rosio::loadDemos(src); }, {"only 2 of 4", "robot.health.demos: keep"});
  std::remove(drop_file.c_str());
  std::remove(keep_file.c_str());
}

TEST(TaskFile, NoTaskFileGivesTheRecipe) {
  const auto none = treward::io::loadTaskFile("robot_without_a_task_file", "");
  EXPECT_TRUE(none->path.empty());
  EXPECT_TRUE(none->state_names.empty());
  const treward::core::SelectionConfig& c = none->selection;
  EXPECT_EQ(c.normalizer, treward::core::NormalizerKind::Box);
  EXPECT_TRUE(c.box_symmetric);
  EXPECT_TRUE(c.ranking.heredity);
  EXPECT_EQ(c.label_mode, treward::core::LabelMode::Marginal);
  EXPECT_EQ(c.init_weights, treward::core::InitWeightsMode::Informed);
  EXPECT_EQ(treward::io::selectionConfigToYaml(c), treward::io::selectionConfigToYaml(treward::core::SelectionConfig::preset(treward::core::SelectionPreset::Recipe)));
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "demo_replayer_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
