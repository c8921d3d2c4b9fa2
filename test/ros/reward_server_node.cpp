// rostest of the reward_server node: /reward values, amendment, bad calls, model replacement,
// the update rule of the followed model topic (newest valid model by header stamp wins), and
// where ~save_reward_model may write (inside ~save_directory only).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <treward/AmendWeights.h>
#include <treward/GetRewardModel.h>
#include <treward/RewardModel.h>
#include <treward/RewardStamped.h>
#include <treward/SaveRewardModel.h>
#include <treward/State.h>

#include "treward/core/reward_model.h"
#include "treward/io/reward_model_file.h"
#include "treward/ros/paths.h"

namespace {

namespace fs = std::filesystem;

// Every path under @p dir (not following symbolic links), sorted.
std::vector<fs::path> listTree(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Independent computation of the fixture's reward with weights w.
double toyReward(const std::vector<double>& s, const std::vector<double>& w) {
  const double z0 = (s[0] - 1.0) / 2.0, z1 = s[1], z2 = (s[2] + 1.0) / 0.5;
  return w[0] * z0 + w[1] * z1 * z2 * z2 + w[2] * z0 * z0;
}

// Independent computation of R(s) for an unclipped RewardModel message.
double msgReward(const treward::RewardModel& m, const std::vector<double>& s) {
  double r = 0.0;
  for (const auto& t : m.terms) {
    double v = t.weight;
    for (std::size_t j = 0; j < t.index.size(); ++j) {
      const double z = (s[t.index[j]] - m.state_offset[t.index[j]]) / m.state_scale[t.index[j]];
      v *= std::pow(z, t.power[j]);
    }
    r += v;
  }
  return r;
}

// A one-term model on the fixture's state (x, vx, theta): weight * z[index]^power.
treward::RewardModel oneTermModel(const treward::RewardModel& base, uint16_t index, uint16_t power,
                                  double weight, const std::string& expr) {
  treward::RewardModel m = base;
  m.terms.resize(1);
  m.terms[0].index = {index};
  m.terms[0].power = {power};
  m.terms[0].weight = weight;
  m.terms[0].expr = expr;
  m.expression.clear();
  return m;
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

  treward::RewardModel served() {
    treward::GetRewardModel g;
    EXPECT_TRUE(get_.call(g));
    return g.response.model;
  }

  /// Poll get_reward_model until @p done holds for the served model; false on timeout.
  bool waitServed(const std::function<bool(const treward::RewardModel&)>& done,
                  treward::RewardModel& out, double timeout = 5.0) {
    const ros::Time end = ros::Time::now() + ros::Duration(timeout);
    while (ros::Time::now() < end) {
      out = served();
      if (done(out)) return true;
      ros::Duration(0.05).sleep();
    }
    return false;
  }

  /// The server's ~save_directory (the .test file sets it).
  fs::path saveDirectory() {
    std::string dir;
    EXPECT_TRUE(ros::param::get("reward_server/save_directory", dir));
    return fs::path(dir);
  }

  /// Wait until reward_server is connected to this test's model publisher.
  void waitModelSubscriber() {
    const ros::Time end = ros::Time::now() + ros::Duration(10);
    while (model_pub_.getNumSubscribers() == 0 && ros::Time::now() < end)
      ros::Duration(0.05).sleep();
    ASSERT_GT(model_pub_.getNumSubscribers(), 0u) << "reward_server did not subscribe to reward_model";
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

// ~save_reward_model writes inside ~save_directory only (the .test file points it at a temp
// directory): a relative path lands inside it (subdirectories created on demand), an absolute
// path inside it is taken as it is.
TEST_F(RewardServerTest, SaveWritesLoadableModelInsideSaveDirectory) {
  const fs::path dir = saveDirectory();
  ASSERT_FALSE(dir.empty());
  fs::remove_all(dir);  // created on demand by the server
  const std::vector<double> w = weights();
  ASSERT_EQ(w.size(), 3u);
  const auto expectSaved = [&](const std::string& request, const fs::path& file) {
    treward::SaveRewardModel s;
    s.request.path = request;
    ASSERT_TRUE(save_.call(s));
    ASSERT_TRUE(s.response.success) << request << ": " << s.response.message;
    EXPECT_NE(s.response.message.find(file.string()), std::string::npos) << s.response.message;
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    const auto m = treward::io::loadRewardModelYaml(file.string());
    ASSERT_EQ(m.numTerms(), 3);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.weights()[k], w[k]) << request;
  };
  expectSaved("saved.yaml", dir / "saved.yaml");
  expectSaved("runs/a/b/saved.yaml", dir / "runs/a/b/saved.yaml");  // subdirectories on demand
  expectSaved("./runs/x/../c.yaml", dir / "runs/c.yaml");            // '..' that stays inside
  expectSaved((dir / "absolute.yaml").string(), dir / "absolute.yaml");
  expectSaved("saved.yaml", dir / "saved.yaml");  // replaces the earlier file (rename)
  // No temporary files left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(dir);
}

// Requests that would write outside ~save_directory are refused: success false, a message
// naming the reason and the directory, nothing written anywhere, the served model unchanged.
TEST_F(RewardServerTest, SaveRefusesPathsOutsideSaveDirectory) {
  const fs::path dir = saveDirectory();
  ASSERT_FALSE(dir.empty());
  fs::remove_all(dir);
  const fs::path outside = fs::path("/tmp") / ("treward_reward_server_test_outside_" + std::to_string(::getpid()));
  fs::remove_all(outside);
  fs::create_directories(outside);
  fs::create_directories(dir);
  // A symbolic link inside the directory to a directory outside, and one to a file outside.
  fs::create_directory_symlink(outside, dir / "escape");
  const fs::path victim = outside / "victim.yaml";
  { std::ofstream(victim) << "do not overwrite\n"; }
  fs::create_symlink(victim, dir / "victim_link.yaml");
  fs::create_symlink(outside / "missing.yaml", dir / "dangling.yaml");
  fs::create_directories(dir / "sub");
  const std::vector<fs::path> before = listTree(dir);
  const treward::RewardModel served_before = served();

  struct Case {
    std::string path, reason;  // reason: a part of the expected message
  };
  const std::vector<Case> cases = {
      {"../x.yaml", "'..'"},
      {"sub/../../x.yaml", "'..'"},
      {"sub/../../" + dir.filename().string() + "_sibling/x.yaml", "'..'"},
      {"/tmp/elsewhere.yaml", "outside the save directory"},
      {(dir.parent_path() / "x.yaml").string(), "outside the save directory"},
      {"escape/x.yaml", "symbolic link"},
      {"escape/new/sub/x.yaml", "symbolic link"},
      {"victim_link.yaml", "symbolic link"},
      {"dangling.yaml", "symbolic link"},
      {(dir / "escape" / "x.yaml").string(), "symbolic link"},
      {std::string("ok.yaml\0/../../x.yaml", 21), "NUL"},
      {".", "save directory itself"},
      {dir.string(), "save directory itself"},
      {"sub", "is a directory"},
      {"sub/", "names a directory"},
  };
  for (const Case& c : cases) {
    treward::SaveRewardModel s;
    s.request.path = c.path;
    ASSERT_TRUE(save_.call(s)) << c.path;
    EXPECT_FALSE(s.response.success) << c.path << ": " << s.response.message;
    EXPECT_NE(s.response.message.find(c.reason), std::string::npos) << c.path << ": " << s.response.message;
    EXPECT_NE(s.response.message.find(dir.string()), std::string::npos)
        << c.path << ": the message does not name the save directory: " << s.response.message;
  }
  EXPECT_FALSE(fs::exists("/tmp/elsewhere.yaml"));
  EXPECT_FALSE(fs::exists(dir.parent_path() / "x.yaml"));
  EXPECT_FALSE(fs::exists(fs::path(dir.string() + "_sibling")));
  EXPECT_EQ(listTree(outside), (std::vector<fs::path>{victim}));  // nothing new outside
  std::ifstream in(victim);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "do not overwrite\n");
  EXPECT_TRUE(fs::is_symlink(dir / "victim_link.yaml"));
  EXPECT_EQ(listTree(dir), before);  // nothing new inside either
  const treward::RewardModel served_after = served();
  EXPECT_EQ(served_after.revision, served_before.revision);
  EXPECT_EQ(served_after.expression, served_before.expression);
  fs::remove_all(dir);
  fs::remove_all(outside);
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
  m.terms[0].expr = "vx";  // a given expr must match index/power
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

// Issue item 2: a model that fails validation on the followed topic (power 65535; its revision
// is larger than any before, so the old "larger revision wins" rule accepted it) is refused:
// the served model stays and /reward keeps answering every state.
TEST_F(RewardServerTest, InvalidTopicModelIsRefusedAndRewardKeepsFlowing) {
  const treward::RewardModel before = served();
  ASSERT_FALSE(before.terms.empty());
  waitModelSubscriber();
  treward::RewardModel bad = before;
  bad.header.stamp = ros::Time::now();
  bad.revision = 1000;
  bad.terms[0].power.assign(bad.terms[0].index.size(), 65535);
  model_pub_.publish(bad);
  ros::Duration(1.0).sleep();

  const treward::RewardModel after = served();
  EXPECT_EQ(after.revision, before.revision);
  EXPECT_EQ(after.expression, before.expression);
  ASSERT_EQ(after.terms.size(), before.terms.size());
  for (std::size_t k = 0; k < before.terms.size(); ++k) {
    EXPECT_EQ(after.terms[k].index, before.terms[k].index) << "term " << k;
    EXPECT_EQ(after.terms[k].power, before.terms[k].power) << "term " << k;
    EXPECT_EQ(after.terms[k].weight, before.terms[k].weight) << "term " << k;
  }

  // /reward keeps publishing: a burst of 200 states (1 kHz) is answered in full, with the old model.
  std::vector<treward::State> burst(200);
  for (uint32_t i = 0; i < burst.size(); ++i) {
    burst[i].header.stamp = ros::Time(5000.0 + i);
    burst[i].step = 5000 + i;
    burst[i].data = {0.01 * i, 1.0 - 0.005 * i, 0.3};
  }
  for (const auto& st : burst) {
    state_pub_.publish(st);
    ros::Duration(0.001).sleep();
  }
  const auto inBurst = [&](const treward::RewardStamped& r) {
    return r.header.stamp >= burst.front().header.stamp && r.header.stamp <= burst.back().header.stamp;
  };
  const ros::Time end = ros::Time::now() + ros::Duration(5);
  std::vector<treward::RewardStamped> answers;
  while (ros::Time::now() < end) {
    answers.clear();
    {
      std::lock_guard<std::mutex> l(mu_);
      for (const auto& r : rewards_)
        if (inBurst(r)) answers.push_back(r);
    }
    if (answers.size() >= burst.size()) break;
    ros::Duration(0.05).sleep();
  }
  EXPECT_EQ(answers.size(), burst.size());
  std::size_t wrong = 0;  // rewards not computed with the served model
  for (const auto& r : answers) {
    const std::size_t i = static_cast<std::size_t>(r.header.stamp.sec - 5000);
    const double expected = msgReward(before, burst[i].data);
    if (std::abs(r.reward - expected) > 1e-9 || r.model_revision != before.revision) {
      if (wrong++ == 0)
        ADD_FAILURE() << "state " << i << ": reward " << r.reward << " (revision "
                      << r.model_revision << "), expected " << expected << " (revision "
                      << before.revision << ")";
    }
  }
  EXPECT_EQ(wrong, 0u);

  // The topic still works: the next valid model (later stamp) is served as the next revision,
  // so the refused one was never served, not even briefly.
  treward::RewardModel good = oneTermModel(before, 1, 1, 0.75, "vx");
  good.header.stamp = ros::Time::now();
  good.revision = 1001;
  model_pub_.publish(good);
  treward::RewardModel now_served;
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].weight == 0.75;
  }, now_served));
  EXPECT_EQ(now_served.revision, before.revision + 1);
}

// Issue item 1: revision is informational. A model with revision 4294967295 (which locked out
// every later learner under the old rule), then a restarted learner's revision 0 with a later
// stamp: the second one is served.
TEST_F(RewardServerTest, RestartedLearnerReplacesMaxRevisionModel) {
  const treward::RewardModel base = served();
  waitModelSubscriber();
  treward::RewardModel first = oneTermModel(base, 0, 1, 1.25, "x");
  first.revision = std::numeric_limits<uint32_t>::max();
  first.header.stamp = ros::Time::now();
  model_pub_.publish(first);
  treward::RewardModel got;
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].index == std::vector<uint16_t>{0} &&
           m.terms[0].weight == 1.25;
  }, got)) << "the revision-4294967295 model was not served; serving " << got.expression;
  const uint32_t rev_first = got.revision;

  treward::RewardModel second = oneTermModel(base, 2, 2, -0.5, "theta^2");
  second.revision = 0;
  second.header.stamp = ros::Time::now();
  ASSERT_GT(second.header.stamp, first.header.stamp);
  model_pub_.publish(second);
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].index == std::vector<uint16_t>{2} &&
           m.terms[0].power == std::vector<uint16_t>{2} && m.terms[0].weight == -0.5;
  }, got)) << "the revision-0 model with a later stamp was not served; serving " << got.expression;
  EXPECT_EQ(got.expression, "-0.5*theta^2");
  EXPECT_EQ(got.revision, rev_first + 1);  // the server's own counter, not the learner's 0
  treward::RewardStamped r;
  ASSERT_TRUE(rewardOf({0.0, 0.0, 1.0}, 6000, r));
  EXPECT_NEAR(r.reward, -0.5 * 16.0, 1e-12);  // z2 = (1 + 1) / 0.5 = 4
  EXPECT_EQ(r.model_revision, got.revision);
}

// The rest of the rule: an older stamp is ignored, a zero stamp counts as now (accepted), and an
// amendment always applies, also on top of a topic model.
TEST_F(RewardServerTest, OlderStampIgnoredZeroStampAcceptedAmendApplies) {
  const treward::RewardModel base = served();
  waitModelSubscriber();
  treward::RewardModel a = oneTermModel(base, 1, 1, 2.0, "vx");
  a.revision = 7;
  a.header.stamp = ros::Time::now();
  model_pub_.publish(a);
  treward::RewardModel got;
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].weight == 2.0;
  }, got));
  const uint32_t rev_a = got.revision;

  treward::RewardModel older = oneTermModel(base, 1, 1, 3.0, "vx");
  older.revision = 8;  // a larger revision does not help an older stamp
  older.header.stamp = a.header.stamp - ros::Duration(10.0);
  model_pub_.publish(older);
  ros::Duration(1.0).sleep();
  got = served();
  EXPECT_EQ(got.revision, rev_a);
  ASSERT_EQ(got.terms.size(), 1u);
  EXPECT_EQ(got.terms[0].weight, 2.0) << "a model with an older stamp replaced the served one";

  treward::RewardModel again = oneTermModel(base, 1, 1, 3.5, "vx");  // re-delivery: same stamp
  again.header.stamp = a.header.stamp;
  model_pub_.publish(again);
  ros::Duration(1.0).sleep();
  got = served();
  EXPECT_EQ(got.revision, rev_a);
  ASSERT_EQ(got.terms.size(), 1u);
  EXPECT_EQ(got.terms[0].weight, 2.0) << "a model with the same stamp (a re-delivery) replaced the served one";

  treward::RewardModel unstamped = oneTermModel(base, 1, 1, 4.0, "vx");
  unstamped.revision = 0;
  unstamped.header.stamp = ros::Time(0);
  model_pub_.publish(unstamped);
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].weight == 4.0;
  }, got)) << "a zero-stamped model was not accepted";
  EXPECT_EQ(got.revision, rev_a + 1);  // the older one was never served

  treward::AmendWeights amend;
  amend.request.index = {0};
  amend.request.weight = {-1.5};
  ASSERT_TRUE(amend_.call(amend));
  ASSERT_TRUE(amend.response.success) << amend.response.message;
  EXPECT_EQ(amend.response.model.revision, rev_a + 2);
  EXPECT_EQ(weights(), std::vector<double>{-1.5});
}

// rosio::confinedSavePath() itself (no ROS): the save directory given through a symbolic link.
// Issue 28: one valid model stamped far in the future (a publisher with a skewed clock) must
// not lock out later models. Under the old rule (newest stamp wins) the model stamped now that
// follows it was ignored until the server restarted. Now the future stamp counts as the time of
// receipt, and a model of a new run_id is taken whatever its stamp; within one run_id an older
// stamp is still ignored.
TEST_F(RewardServerTest, FarFutureStampDoesNotLockOutLaterModels) {
  const treward::RewardModel base = served();
  waitModelSubscriber();
  treward::RewardModel future = oneTermModel(base, 1, 1, 6.0, "vx");
  future.run_id = "skewed-learner";
  future.header.stamp = ros::Time::now() + ros::Duration(1.0e6);  // 11.6 days ahead
  model_pub_.publish(future);
  treward::RewardModel got;
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].weight == 6.0;
  }, got)) << "the future-stamped model was not served; serving " << got.expression;
  EXPECT_EQ(got.run_id, "skewed-learner");

  ros::Duration(0.2).sleep();
  treward::RewardModel later = oneTermModel(base, 1, 1, 7.0, "vx");  // same run, stamped now
  later.run_id = "skewed-learner";
  later.header.stamp = ros::Time::now();
  model_pub_.publish(later);
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].weight == 7.0;
  }, got)) << "a model stamped now was locked out by one stamped 1e6 s ahead; serving " << got.expression;

  // A new learner run whose clock is an hour behind: a new run_id, accepted.
  treward::RewardModel behind = oneTermModel(base, 2, 2, -0.25, "theta^2");
  behind.run_id = "new-learner";
  behind.header.stamp = ros::Time::now() - ros::Duration(3600.0);
  model_pub_.publish(behind);
  ASSERT_TRUE(waitServed([](const treward::RewardModel& m) {
    return m.terms.size() == 1 && m.terms[0].weight == -0.25;
  }, got)) << "a new run_id's model was not served; serving " << got.expression;
  EXPECT_EQ(got.run_id, "new-learner");
  const uint32_t rev = got.revision;

  // Within that run an older stamp is still ignored.
  treward::RewardModel older = oneTermModel(base, 2, 2, -0.75, "theta^2");
  older.run_id = "new-learner";
  older.header.stamp = behind.header.stamp - ros::Duration(10.0);
  model_pub_.publish(older);
  ros::Duration(1.0).sleep();
  got = served();
  EXPECT_EQ(got.revision, rev);
  ASSERT_EQ(got.terms.size(), 1u);
  EXPECT_EQ(got.terms[0].weight, -0.25) << "an older stamp of the same run replaced the served model";
}

TEST(ConfinedSavePath, DirectoryBehindASymbolicLink) {
  const fs::path base = fs::path("/tmp") / ("treward_confined_path_test_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "real");
  fs::create_directory_symlink(base / "real", base / "link");
  const std::string dir = (base / "link").string();
  using treward::rosio::confinedSavePath;
  EXPECT_EQ(confinedSavePath(dir, "a.yaml"), (base / "real" / "a.yaml").string());
  EXPECT_EQ(confinedSavePath(dir, (base / "link" / "b.yaml").string()), (base / "real" / "b.yaml").string());
  EXPECT_EQ(confinedSavePath(dir, (base / "real" / "c" / "d.yaml").string()),
            (base / "real" / "c" / "d.yaml").string());
  EXPECT_TRUE(fs::is_directory(base / "real" / "c"));  // created on demand
  EXPECT_THROW(confinedSavePath(dir, (base / "e.yaml").string()), std::runtime_error);
  EXPECT_THROW(confinedSavePath(dir, "../real/../e.yaml"), std::runtime_error);
  EXPECT_THROW(confinedSavePath("relative/dir", "a.yaml"), std::runtime_error);
  EXPECT_THROW(confinedSavePath("", "a.yaml"), std::runtime_error);
  // A missing save directory is created, but not for a refused request.
  const std::string fresh = (base / "fresh" / "models").string();
  EXPECT_THROW(confinedSavePath(fresh, "../x.yaml"), std::runtime_error);
  EXPECT_FALSE(fs::exists(base / "fresh"));
  EXPECT_EQ(confinedSavePath(fresh, "x.yaml"), fresh + "/x.yaml");
  EXPECT_TRUE(fs::is_directory(fresh));
  fs::remove_all(base);
}

TEST(ConfinedSavePath, DefaultDirectory) {
  const char* old_ros_home = std::getenv("ROS_HOME");
  const std::string saved = old_ros_home ? old_ros_home : "";
  ::setenv("ROS_HOME", "/somewhere/ros_home", 1);
  EXPECT_EQ(treward::rosio::defaultSaveDirectory(), "/somewhere/ros_home/treward/models");
  ::unsetenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  if (home && *home) {
    EXPECT_EQ(treward::rosio::defaultSaveDirectory(),
              (fs::path(home) / ".ros/treward/models").lexically_normal().string());
  }
  if (old_ros_home) ::setenv("ROS_HOME", saved.c_str(), 1);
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
