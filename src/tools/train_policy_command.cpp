// treward train-policy: a fresh SAC agent trained from scratch on a fixed reward (a reward YAML,
// or the task's ground truth with --ground-truth), offline. The learning curves of the two are
// the "recovered vs ground-truth reward" comparison. Core: learn::trainPolicy().
#include <cstdio>
#include <memory>

#include "cli.h"
#include "treward/core/reward_model.h"
#include "treward/io/reward_model_file.h"
#include "treward/learn/policy_training.h"

namespace treward::cli {
namespace {

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"reward", "reward model YAML to train on (required unless --ground-truth)"},
      {"task", "half_cheetah | hopper | walker2d | ant (default: the reward's task field)"},
      {"steps", "env transitions (default 300000)"},
      {"seed", "seed (default 0)"},
      {"out", "output directory (required)"},
      {"profile", "a profile name or path: SAC settings from its sac: section (default " + std::string(kDefaultProfile) + ")"},
      {"eval-episodes", "deterministic evaluation episodes at the end (default 10; 0 = none)"},
      {"save-every", "write policy.bin and learning_curve.csv every N steps (default 50000; 0 = "
                     "at the end only)"}};
  const std::vector<std::string> flags = {"ground-truth", "terminate-when-unhealthy",
                                          "no-terminate-when-unhealthy"};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward train-policy --reward R.yaml --out DIR [--task T] [--steps N] [--seed S]\n"
          "                            [--profile quick|paper|PATH] [--ground-truth]\n"
          "Trains SAC from scratch on the reward (relabelled replay, as in IRL) and writes\n"
          "DIR/policy.bin, DIR/learning_curve.csv (env_steps,episode,length,return_gt,\n"
          "return_learned,terminated; return_learned is nan with --ground-truth) and\n"
          "DIR/train_policy.yaml (settings and summary).\n");
      for (const auto& kv : spec)
        std::printf("  --%-28s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf("  --%-28s %s\n", "ground-truth",
                  "train on the task's ground-truth reward instead (--reward then only names "
                  "the task)");
      std::printf("  --%-28s %s\n  --%-28s %s\n", "terminate-when-unhealthy",
                  "end episodes by the health rule (default: the profile's "
                  "sac.terminate_when_unhealthy)",
                  "no-terminate-when-unhealthy", "never end episodes early");
      return 0;
    }
  Args a(argc, argv, 0, spec, flags);
  const bool ground_truth = a.flag("ground-truth");
  learn::PolicyTrainingOptions o;
  std::shared_ptr<core::RewardModel> model;
  if (a.has("reward") || !ground_truth) {
    o.reward_source = a.required("reward");
    model = std::make_shared<core::RewardModel>(io::loadRewardModelYaml(o.reward_source));
  }
  std::string task = a.str("task", model ? model->task() : "");
  if (task.empty())
    throw std::invalid_argument(model ? o.reward_source + " has no task field; give --task"
                                      : "--ground-truth needs --task or --reward");
  if (model && !model->task().empty() && model->task() != task)
    throw std::invalid_argument(o.reward_source + " is a reward for task '" + model->task() +
                                "', not '" + task + "'");
  o.profile_source = io::findProfile(a.str("profile", kDefaultProfile));
  const sim::ResolvedTask resolved = sim::resolveTask(task, "");
  o.train = learn::RunConfig::fromFile(o.profile_source, resolved.name, resolved.settings.get()).train;
  if (a.flag("terminate-when-unhealthy") && a.flag("no-terminate-when-unhealthy"))
    throw std::invalid_argument(
        "give --terminate-when-unhealthy or --no-terminate-when-unhealthy, not both");
  if (a.flag("terminate-when-unhealthy")) o.train.terminate_when_unhealthy = true;
  if (a.flag("no-terminate-when-unhealthy")) o.train.terminate_when_unhealthy = false;
  const long seed = a.integer("seed", 0, 0, std::numeric_limits<long>::max());
  if (seed < 0) throw std::invalid_argument("--seed must be >= 0");
  o.train.seed = static_cast<uint64_t>(seed);
  o.steps = a.integer("steps", 300000, 1, 1000000000000L);
  if (o.steps <= 0) throw std::invalid_argument("--steps must be > 0");
  o.out_dir = a.required("out");
  o.eval_episodes = static_cast<int>(a.integer("eval-episodes", 10, 0, 1000000));
  o.save_every = a.integer("save-every", 50000, 0, 1000000000000L);
  if (!ground_truth) o.reward = model;

  const std::string tag = "train-policy " + task;
  learn::trainPolicy(
      o,
      [&](const learn::TrainProgress& p) {
        std::printf("%s\n", trainProgressLine(tag, p, o.steps, !ground_truth).c_str());
        std::fflush(stdout);
      },
      [&](const std::string& line) {
        std::printf("[train-policy] %s\n", line.c_str());
        std::fflush(stdout);
      });
  return 0;
}

const Register reg({"train-policy",
                    "train SAC from scratch on a reward YAML (or --ground-truth) for learning curves",
                    run});

}  // namespace
}  // namespace treward::cli
