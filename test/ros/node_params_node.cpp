// Issue 13, item 6: one typed parameter reader for every node. Each node, constructed here
// with a parameter of the wrong type or value, refuses it with an error that names the
// parameter, the type expected and the value received, instead of falling back to a default.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "treward/ros/demo_replayer_node.h"
#include "treward/ros/feature_selector_node.h"
#include "treward/learn/run_dir.h"
#include "treward/ros/irl_learner_node.h"
#include "treward/ros/params.h"
#include "treward/ros/reward_server_node.h"
#include "treward/ros/sim_node.h"

namespace {

using treward::rosio::ParamReader;

void expectError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << parts.front();
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

std::string ns(const ros::NodeHandle& h) { return h.getNamespace(); }

TEST(ParamReader, TypesRangesDefaultsAndUnreadNames) {
  ros::NodeHandle h("~reader");
  h.setParam("flag_int", 1);
  h.setParam("flag", true);
  h.setParam("count", 7);
  h.setParam("count_text", std::string("seven"));
  h.setParam("count_double", 7.5);
  h.setParam("rate_int", 100);
  h.setParam("rate", 2.5);
  h.setParam("name_int", 2024);
  h.setParam("name_bool", false);
  h.setParam("list", std::vector<std::string>{"a", "b"});
  h.setParam("list_text", std::string("x, y z"));
  h.setParam("mode", std::string("fast"));
  h.setParam("typo_parameter", 3);
  ParamReader r(h, "test_node");
  EXPECT_TRUE(r.getBool("flag", false));
  EXPECT_TRUE(r.getBool("missing_flag", true));  // unset: the default
  expectError([&] { r.getBool("flag_int", false); }, {"test_node", ns(h) + "/flag_int", "must be a bool", "the int 1"});
  EXPECT_EQ(r.getInt("count", 0), 7);
  expectError([&] { r.getInt("count_text", 0); }, {ns(h) + "/count_text", "an integer", "the string 'seven'"});
  expectError([&] { r.getInt("count_double", 0); }, {"count_double", "an integer", "the double 7.5"});
  expectError([&] { r.getInt("count", 0, 10, 20); }, {"count", "[10, 20]", "got 7"});
  expectError([&] { r.getInt("unset_count", -1, 0); }, {"unset_count", "got -1"});  // defaults are checked too
  EXPECT_DOUBLE_EQ(r.getDouble("rate_int", 0), 100.0);  // an integer is a number
  EXPECT_DOUBLE_EQ(r.getDouble("rate", 0), 2.5);
  expectError([&] { r.getDouble("rate", 0, 5.0); }, {"rate", "got 2.5"});
  expectError([&] { r.getDouble("flag", 0); }, {"flag", "a number", "the bool true"});
  EXPECT_EQ(r.getString("name_int", ""), "2024");  // roslaunch types out:=2024 as an int
  expectError([&] { r.getString("name_bool", ""); }, {"name_bool", "a string", "the bool false"});
  expectError([&] { r.getString("empty", "", /*required=*/true); }, {"empty", "required"});
  EXPECT_EQ(r.getStringList("list"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.getStringList("list_text"), (std::vector<std::string>{"x", "y", "z"}));
  expectError([&] { r.getStringList("count"); }, {"count", "list of strings", "the int 7"});
  expectError([&] { r.getChoice("mode", "slow", {"slow", "medium"}); }, {"mode", "slow, medium", "'fast'"});
  EXPECT_EQ(r.getChoice("unset_mode", "slow", {"slow", "medium"}), "slow");
  EXPECT_EQ(r.unread(), (std::vector<std::string>{"typo_parameter"}));
}

TEST(NodeParams, EveryNodeRefusesAWrongType) {
  ros::NodeHandle nh;
  const std::string profile = ros::NodeHandle("~").param<std::string>("profile", "");
  ASSERT_FALSE(profile.empty());
  const std::string out = ::testing::TempDir() + "treward_node_params_" + std::to_string(::getpid());
  {  // the example: `_resume:=1` left resume false and overwrote the run directory
    ros::NodeHandle p("~irl_resume");
    p.setParam("profile", profile);
    p.setParam("out", out);
    p.setParam("resume", 1);
    expectError([&] { treward::rosio::IrlLearnerNode n(nh, p); }, {ns(p) + "/resume", "must be a bool", "the int 1"});
    EXPECT_FALSE(std::filesystem::exists(out)) << "a refused node created its run directory";
  }
  {
    ros::NodeHandle p("~irl_timeout");
    p.setParam("profile", profile);
    p.setParam("out", out);
    p.setParam("selection_timeout", -3.0);
    expectError([&] { treward::rosio::IrlLearnerNode n(nh, p); }, {"selection_timeout", "got -3"});
  }
  {
    ros::NodeHandle p("~irl_task");
    p.setParam("profile", profile);
    p.setParam("out", out);
    p.setParam("task", std::string("cheetah"));
    expectError([&] { treward::rosio::IrlLearnerNode n(nh, p); }, {"task", "half_cheetah", "'cheetah'"});
  }
  {
    ros::NodeHandle p("~irl_both");
    p.setParam("profile", profile);
    p.setParam("out", out);
    p.setParam("resume", true);
    p.setParam("overwrite", true);
    expectError([&] { treward::rosio::IrlLearnerNode n(nh, p); }, {"overwrite", "resume", "choose one"});
  }
  {
    ros::NodeHandle p("~selector");
    p.setParam("threads", std::string("two"));
    expectError([&] { treward::rosio::FeatureSelectorNode n(nh, p); }, {ns(p) + "/threads", "an integer", "'two'"});
  }
  {
    ros::NodeHandle p("~replayer");
    p.setParam("bag", std::string("/tmp/none.bag"));
    p.setParam("max_trajectories", 6.0);
    expectError([&] { treward::rosio::DemoReplayerNode n(nh, p); }, {ns(p) + "/max_trajectories", "an integer", "the double 6"});
  }
  {
    ros::NodeHandle p("~replayer_keep");
    p.setParam("bag", std::string("/tmp/none.bag"));
    p.setParam("keep_alive", std::string("yes"));
    expectError([&] { treward::rosio::DemoReplayerNode n(nh, p); }, {"keep_alive", "a bool", "'yes'"});
  }
  {
    ros::NodeHandle p("~server");
    p.setParam("queue_size", std::string("big"));
    expectError([&] { treward::rosio::RewardServer n(nh, p); }, {ns(p) + "/queue_size", "an integer", "'big'"});
  }
  {
    ros::NodeHandle p("~simulator");
    p.setParam("terminate_when_unhealthy", 0);
    expectError([&] { treward::rosio::SimNode n(nh, p); }, {ns(p) + "/terminate_when_unhealthy", "a bool", "the int 0"});
  }
}

// ~profile takes a name or a path by the rule of `treward learn --profile` (io::findProfile()):
// learn.launch passes profile:= on as it is typed. An unknown name is refused naming ~profile and
// the shipped profiles; a name is the package's config/profiles/<name>.yaml (its iteration count
// reaches status.yaml, which a node constructed on a fresh run directory writes at once).
TEST(NodeParams, IrlLearnerTakesAProfileNameOrAPath) {
  ros::NodeHandle nh;
  const std::string out = ::testing::TempDir() + "treward_node_params_profile_" + std::to_string(::getpid());
  {
    ros::NodeHandle p("~irl_unknown_profile");
    p.setParam("profile", std::string("no_such_profile"));
    p.setParam("out", out);
    expectError([&] { treward::rosio::IrlLearnerNode n(nh, p); },
                {ns(p) + "/profile", "unknown profile 'no_such_profile'", "quick, standard, long, paper"});
    EXPECT_FALSE(std::filesystem::exists(out)) << "a refused node created its run directory";
  }
  {
    ros::NodeHandle p("~irl_named_profile");
    p.setParam("profile", std::string("quick"));
    p.setParam("out", out);
    p.setParam("selection_timeout", 0.0);
    {
      treward::rosio::IrlLearnerNode n(nh, p);
      const treward::learn::RunStatus st = treward::learn::readRunStatus(out);
      EXPECT_EQ(st.state, "running");
      EXPECT_EQ(st.iterations, 30);  // config/profiles/quick.yaml's irl.iterations
    }
    EXPECT_EQ(treward::learn::readRunStatus(out).state, "stopped");  // shut down before the selection
  }
  std::filesystem::remove_all(out);
  {
    ros::NodeHandle p("~irl_path_profile");
    const std::string profile = ros::NodeHandle("~").param<std::string>("profile", "");
    p.setParam("profile", profile);  // a path: as it is
    p.setParam("out", out);
    p.setParam("selection_timeout", 0.0);
    {
      treward::rosio::IrlLearnerNode n(nh, p);
      EXPECT_EQ(treward::learn::readRunStatus(out).iterations, 2);  // test/fixtures/tiny_profile.yaml
    }
  }
  std::filesystem::remove_all(out);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "node_params_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
