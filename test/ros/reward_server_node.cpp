// rostest of the reward_server node: /reward values, amendment, bad calls, model replacement.
#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <treward/AmendWeights.h>
#include <treward/GetRewardModel.h>
#include <treward/RewardModel.h>
#include <treward/RewardStamped.h>
#include <treward/SaveRewardModel.h>
#include <treward/State.h>

#include "treward/core/reward_model.h"

namespace {

// Independent computation of the fixture's reward with weights w.
double toyReward(const std::vector<double>& s, const std::vector<double>& w) {
  const double z0 = (s[0] - 1.0) / 2.0, z1 = s[1], z2 = (s[2] + 1.0) / 0.5;
  return w[0] * z0 + w[1] * z1 * z2 * z2 + w[2] * z0 * z0;
}

class RewardServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    state_pub_ = nh_.advertise<treward::State>("state", 100);
    model_pub_ = nh_.advertise<treward::RewardModel>("reward_model", 1, true);
    reward_sub_ = nh_.subscribe("reward", 1000, &RewardServerTest::onReward, this);
    model_sub_ = nh_.subscribe("reward_server/reward_model", 10, &RewardServerTest::onModel, this);
    ASSERT_TRUE(ros::service::waitForService("reward_server/amend_weights", ros::Duration(30)));
    amend_ = nh_.serviceClient<treward::AmendWeights>("reward_server/amend_weights");
    get_ = nh_.serviceClient<treward::GetRewardModel>("reward_server/get_reward_model");
    save_ = nh_.serviceClient<treward::SaveRewardModel>("reward_server/save_reward_model");
    const ros::Time end = ros::Time::now() + ros::Duration(10);
    while ((state_pub_.getNumSubscribers() == 0 || reward_sub_.getNumPublishers() == 0) &&
           ros::Time::now() < end) {
      ros::Duration(0.05).sleep();
    }
  }

  void onReward(const treward::RewardStamped::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mu_);
    rewards_.push_back(*m);
  }
  void onModel(const treward::RewardModel::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mu_);
    served_.push_back(*m);
  }

  /// Publish one state and wait for its reward (matched by step); false on timeout.
  bool rewardOf(const std::vector<double>& s, uint32_t step, treward::RewardStamped& out,
                double timeout = 3.0) {
    treward::State st;
    st.header.stamp = ros::Time(100.0 + step);
    st.step = step;
    st.data = s;
    state_pub_.publish(st);
    const ros::Time end = ros::Time::now() + ros::Duration(timeout);
    while (ros::Time::now() < end) {
      {
        std::lock_guard<std::mutex> l(mu_);
        for (const auto& r : rewards_)
          if (r.header.stamp == st.header.stamp) {
            out = r;
            return true;
          }
      }
      ros::Duration(0.01).sleep();
    }
    return false;
  }

  std::vector<double> weights() {
    treward::GetRewardModel g;
    EXPECT_TRUE(get_.call(g));
    std::vector<double> w;
    for (const auto& t : g.response.model.terms) w.push_back(t.weight);
    return w;
  }

  ros::NodeHandle nh_;
  ros::Publisher state_pub_, model_pub_;
  ros::Subscriber reward_sub_, model_sub_;
  ros::ServiceClient amend_, get_, save_;
  std::mutex mu_;
  std::vector<treward::RewardStamped> rewards_;
  std::vector<treward::RewardModel> served_;
};

TEST_F(RewardServerTest, PublishesRewardOfEachState) {
  const std::vector<double> w = weights();
  ASSERT_EQ(w.size(), 3u);
  for (uint32_t i = 0; i < 20; ++i) {
    const std::vector<double> s = {0.3 * i - 2.0, std::sin(i), 0.1 * i};
    treward::RewardStamped r;
    ASSERT_TRUE(rewardOf(s, 1000 + i, r)) << "no reward for state " << i;
    EXPECT_NEAR(r.reward, toyReward(s, w), 1e-9);
    ASSERT_EQ(r.term_values.size(), 3u);
    EXPECT_NEAR(r.term_values[0] + r.term_values[1] + r.term_values[2], r.reward, 1e-9);
  }
}

TEST_F(RewardServerTest, AmendChangesRewardAndRevision) {
  treward::GetRewardModel g0;
  ASSERT_TRUE(get_.call(g0));
  const uint32_t rev0 = g0.response.model.revision;
  treward::AmendWeights a;
  a.request.expr = {"theta^2*vx"};
  a.request.scale = {2.0};
  ASSERT_TRUE(amend_.call(a));
  ASSERT_TRUE(a.response.success) << a.response.message;
  EXPECT_EQ(a.response.model.revision, rev0 + 1);
  std::vector<double> w = weights();
  EXPECT_DOUBLE_EQ(w[1], 2.0 * g0.response.model.terms[1].weight);

  treward::AmendWeights b;
  b.request.index = {0};
  b.request.weight = {-3.0};
  ASSERT_TRUE(amend_.call(b));
  ASSERT_TRUE(b.response.success) << b.response.message;
  w = weights();
  EXPECT_DOUBLE_EQ(w[0], -3.0);
  const std::vector<double> s = {2.0, 1.0, 0.0};
  treward::RewardStamped r;
  ASSERT_TRUE(rewardOf(s, 2000, r));
  EXPECT_NEAR(r.reward, toyReward(s, w), 1e-9);
  EXPECT_EQ(r.model_revision, rev0 + 2);
}

TEST_F(RewardServerTest, BadCallsFailAndLeaveModelUnchanged) {
  treward::GetRewardModel g0;
  ASSERT_TRUE(get_.call(g0));
  const auto before = g0.response.model;
  std::vector<treward::AmendWeights> bad(6);
  bad[0].request.index = {7};  // unknown index
  bad[0].request.weight = {1.0};
  bad[1].request.expr = {"nope"};  // unknown expression
  bad[1].request.weight = {1.0};
  bad[2].request.index = {0};  // NaN weight
  bad[2].request.weight = {std::nan("")};
  bad[3].request.index = {0, 1};  // mismatched lengths
  bad[3].request.weight = {1.0};
  // bad[4]: empty request
  bad[5].request.index = {0, 9};  // second entry bad: first must not apply
  bad[5].request.scale = {5.0, 1.0};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    ASSERT_TRUE(amend_.call(bad[i])) << "call " << i;
    EXPECT_FALSE(bad[i].response.success) << "call " << i;
    EXPECT_FALSE(bad[i].response.message.empty()) << "call " << i;
  }
  treward::GetRewardModel g1;
  ASSERT_TRUE(get_.call(g1));
  EXPECT_EQ(g1.response.model.revision, before.revision);
  for (std::size_t k = 0; k < before.terms.size(); ++k)
    EXPECT_EQ(g1.response.model.terms[k].weight, before.terms[k].weight);
  treward::SaveRewardModel s;
  ASSERT_TRUE(save_.call(s));
  EXPECT_FALSE(s.response.success);  // empty path
}

TEST_F(RewardServerTest, DropsBadStatesAndStaysAlive) {
  treward::RewardStamped r;
  EXPECT_FALSE(rewardOf({1.0, 2.0}, 3000, r, 0.5));                   // wrong dimension
  EXPECT_FALSE(rewardOf({1.0, std::nan(""), 0.0}, 3001, r, 0.5));     // NaN
  EXPECT_FALSE(rewardOf({1.0, 0.0, INFINITY}, 3002, r, 0.5));         // Inf
  EXPECT_TRUE(rewardOf({1.0, 0.0, 0.0}, 3003, r));                    // still serving
}

TEST_F(RewardServerTest, SaveWritesLoadableModel) {
  const std::string path = "/tmp/treward_rostest_saved_" + std::to_string(::getpid()) + ".yaml";
  treward::SaveRewardModel s;
  s.request.path = path;
  ASSERT_TRUE(save_.call(s));
  ASSERT_TRUE(s.response.success) << s.response.message;
  const auto m = treward::core::loadRewardModelYaml(path);
  EXPECT_EQ(m.numTerms(), 3);
  const std::vector<double> w = weights();
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.weights()[k], w[k]);
  std::remove(path.c_str());
}

TEST_F(RewardServerTest, NewerLearnerModelReplacesServedModel) {
  treward::GetRewardModel g0;
  ASSERT_TRUE(get_.call(g0));
  treward::RewardModel m = g0.response.model;
  m.revision = 42;
  m.terms.resize(1);
  m.terms[0].index = {1};
  m.terms[0].power = {1};
  m.terms[0].weight = 0.25;
  model_pub_.publish(m);
  const ros::Time end = ros::Time::now() + ros::Duration(5);
  std::vector<double> w;
  while (ros::Time::now() < end) {
    w = weights();
    if (w.size() == 1) break;
    ros::Duration(0.05).sleep();
  }
  ASSERT_EQ(w.size(), 1u);
  treward::RewardStamped r;
  ASSERT_TRUE(rewardOf({0.0, 4.0, 0.0}, 4000, r));
  EXPECT_NEAR(r.reward, 1.0, 1e-12);  // 0.25 * z1, z1 = 4
  // An invalid model (index out of range) is rejected; the served model stays.
  treward::RewardModel bad = m;
  bad.revision = 43;
  bad.terms[0].index = {9};
  model_pub_.publish(bad);
  ros::Duration(0.5).sleep();
  ASSERT_TRUE(rewardOf({0.0, 4.0, 0.0}, 4001, r));
  EXPECT_NEAR(r.reward, 1.0, 1e-12);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "reward_server_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
