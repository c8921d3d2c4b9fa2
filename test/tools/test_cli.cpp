// The `treward` command's options as a user types them: numbers are parsed strictly and a bad
// one ends the command at once with exit status 1 and a message naming the option, before any
// work is done (the binary is run as a subprocess; TREWARD_CLI is its path).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

struct Result {
  int status = -1;
  std::string output;
};

Result runCli(const std::string& args) {
  const std::string cmd = std::string(TREWARD_CLI) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

const std::string kReward = std::string(TREWARD_TEST_DIR) + "/fixtures/toy_reward.yaml";

// evaluate with every file present: only the number decides whether it runs.
std::string evaluateArgs(const std::string& extra) {
  return "evaluate --reward " + kReward + " --policy " + kReward + " --bag " + kReward + " " + extra;
}

void expectRefused(const std::string& args, const std::string& option, const std::string& text) {
  const Result r = runCli(args);
  EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(option + " expects"), std::string::npos) << args << "\n" << r.output;
  EXPECT_NE(r.output.find("'" + text + "'"), std::string::npos) << args << "\n" << r.output;
}

}  // namespace

TEST(Cli, EvaluateRefusesBadIntegers) {
  expectRefused(evaluateArgs("--envs 1e10"), "--envs", "1e10");
  expectRefused(evaluateArgs("--episodes inf"), "--episodes", "inf");
  expectRefused(evaluateArgs("--episodes nan"), "--episodes", "nan");
  expectRefused(evaluateArgs("--seeds 12abc"), "--seeds", "12abc");
  expectRefused(evaluateArgs("--episodes 0"), "--episodes", "0");
  expectRefused(evaluateArgs("--envs=2.5"), "--envs", "2.5");
  expectRefused(evaluateArgs("--seed -1"), "--seed", "-1");
}

TEST(Cli, OtherCommandsRefuseBadNumbers) {
  expectRefused("learn --out /nonexistent/x --iterations 1e10", "--iterations", "1e10");
  expectRefused("train-policy --ground-truth --task hopper --steps inf --out /nonexistent/x", "--steps", "inf");
  expectRefused("select --bag x.bag --out /nonexistent/s.yaml --k 12abc", "--k", "12abc");
  expectRefused("select --bag x.bag --out /nonexistent/s.yaml --time-gap nan", "--time-gap", "nan");
  expectRefused("export --reward " + kReward + " --format text --precision 1e10", "--precision", "1e10");
  expectRefused("box --task hopper --margin inf", "--margin", "inf");
}

// The bag options of `treward select` and `treward learn` come from one table
// (rosio::demoOptions(), also demo_replayer's ROS parameters): both commands take and check them.
TEST(Cli, SelectAndLearnShareTheBagOptions) {
  for (const std::string cmd : {"select --out /nonexistent/s.yaml", "learn --out /nonexistent/x"}) {
    expectRefused(cmd + " --bag x.bag --max-trajectories -1", "--max-trajectories", "-1");
    const Result t = runCli(cmd + " --bag x.bag --type bogus");
    EXPECT_EQ(t.status, 1) << cmd << "\n" << t.output;
    EXPECT_NE(t.output.find("--type: "), std::string::npos) << cmd << "\n" << t.output;
    const Result o = runCli(cmd + " --bag x.bag --odom-fields position.q");
    EXPECT_NE(o.output.find("--odom-fields: "), std::string::npos) << cmd << "\n" << o.output;
    const Result h = runCli(cmd + " --help");
    for (const char* flag : {"--time-gap", "--joints", "--no-velocities", "--episode-topic", "--stamp-source"})
      EXPECT_NE(h.output.find(flag), std::string::npos) << cmd << " --help lacks " << flag;
  }
}

TEST(Cli, AGoodNumberGetsPastTheParser) {
  // --precision 3 is valid: export runs and prints the reward (the only failing check would be
  // the number's).
  const Result r = runCli("export --reward " + kReward + " --precision 3 --format text");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("expects"), std::string::npos) << r.output;
}

// `treward settings` resolves the layers a run would use: the task file's termination on
// Hopper, the quick profile's budget, a profile that extends another, and a bad key named with
// its file.
TEST(Cli, SettingsResolvesProfileAndTaskFile) {
  const Result q = runCli("settings --task hopper --profile quick");
  ASSERT_EQ(q.status, 0) << q.output;
  EXPECT_NE(q.output.find("irl.iterations: \"30\""), std::string::npos) << q.output;
  EXPECT_NE(q.output.find("sac.terminate_when_unhealthy: \"true\""), std::string::npos) << q.output;  // task file
  EXPECT_NE(q.output.find("irl.lr_decay: \"0.99\""), std::string::npos) << q.output;  // task file over quick's
  const Result c = runCli("settings --task half_cheetah --profile quick");
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("irl.lr_decay: \"0.985\""), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("sac.terminate_when_unhealthy: \"false\""), std::string::npos) << c.output;
  const Result l = runCli("settings --task walker2d --profile long");  // base: standard
  ASSERT_EQ(l.status, 0) << l.output;
  EXPECT_NE(l.output.find("irl.iterations: \"195\""), std::string::npos) << l.output;
  EXPECT_NE(l.output.find("sac.buffer_capacity: \"1000000\""), std::string::npos) << l.output;
  EXPECT_NE(l.output.find("irl.learning_rate: \"0.2\""), std::string::npos) << l.output;
  const std::string bad = ::testing::TempDir() + "treward_bad_settings_task.yaml";
  { std::FILE* f = std::fopen(bad.c_str(), "w"); std::fputs("sac: {lr: fast}\n", f); std::fclose(f); }
  const Result b = runCli("settings --task hopper --config " + bad);
  EXPECT_EQ(b.status, 1) << b.output;
  EXPECT_NE(b.output.find(bad + ": sac.lr: expects a number"), std::string::npos) << b.output;
  std::remove(bad.c_str());
  EXPECT_EQ(runCli("settings --task no_such_task").status, 1);
}

// `treward evaluate` reads the bag with the options of `treward select` and `treward learn`
// (rosio::demoOptions()): --non-expert-bag reaches the bag reader, which refuses it for a bag
// of State topics (it is for robot bags of /joint_states), and the others are checked likewise.
TEST(Cli, EvaluateTakesTheBagOptionsOfLearn) {
  const std::string bag = std::string(TREWARD_TEST_DIR) + "/../data/half_cheetah_demo.bag";
  const std::string args = "evaluate --reward " + kReward + " --policy " + kReward + " --task half_cheetah --bag " + bag;
  const Result r = runCli(args + " --non-expert-bag /nonexistent/non_expert.bag");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output.find("unknown option"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a non-expert bag (/nonexistent/non_expert.bag) is for robot bags"), std::string::npos)
      << r.output;
  expectRefused(args + " --max-trajectories -1", "--max-trajectories", "-1");
  const Result t = runCli(args + " --type bogus");
  EXPECT_EQ(t.status, 1) << t.output;
  EXPECT_NE(t.output.find("--type: "), std::string::npos) << t.output;
  const Result h = runCli("evaluate --help");
  for (const char* flag : {"--non-expert-bag", "--non-expert-topic", "--topic", "--time-gap", "--joints", "--stochastic"})
    EXPECT_NE(h.output.find(flag), std::string::npos) << "evaluate --help lacks " << flag;
}

namespace {

// A learner given as --mode (its spelling before --learner) still works, with a deprecation
// warning naming the flag to use; --learner says nothing of it. Both stop at the missing bag,
// before any work.
TEST(Cli, ALearnerAsModeIsDeprecatedAndLearnerIsNot) {
  const std::string out = "/tmp/treward_cli_mode_" + std::to_string(::getpid());
  const Result old = runCli("learn --task half_cheetah --profile quick --mode gail --out " + out);
  EXPECT_EQ(old.status, 1) << old.output;
  EXPECT_NE(old.output.find("--mode gail is deprecated"), std::string::npos) << old.output;
  EXPECT_NE(old.output.find("--learner gail"), std::string::npos) << old.output;
  EXPECT_NE(old.output.find("needs --bag"), std::string::npos) << old.output;
  const Result now = runCli("learn --task half_cheetah --profile quick --learner gail --out " + out + "_2");
  EXPECT_EQ(now.status, 1) << now.output;
  EXPECT_EQ(now.output.find("deprecated"), std::string::npos) << now.output;
  EXPECT_NE(now.output.find("needs --bag"), std::string::npos) << now.output;
  const Result learners = runCli("settings --learners");
  EXPECT_EQ(learners.status, 0) << learners.output;
  EXPECT_EQ(learners.output, "gail\nairl\nground_truth\n");
  std::system(("rm -rf " + out + " " + out + "_2").c_str());
}

}  // namespace
