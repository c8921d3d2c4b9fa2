// The `treward` command's options as a user types them: numbers are parsed strictly and a bad
// one ends the command at once with exit status 1 and a message naming the option, before any
// work is done (the binary is run as a subprocess; TREWARD_CLI is its path).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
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

TEST(Cli, AGoodNumberGetsPastTheParser) {
  // --precision 3 is valid: export runs and prints the reward (the only failing check would be
  // the number's).
  const Result r = runCli("export --reward " + kReward + " --precision 3 --format text");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("expects"), std::string::npos) << r.output;
}
