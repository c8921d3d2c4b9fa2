// treward evaluate: measure a learned reward and the policy trained on it (returns, expert
// ratio, learned-vs-ground-truth correlation, Wasserstein distance to the expert states,
// reward size). Offline, no roscore. The measurements are learn::evaluatePolicy.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "cli.h"
#include "treward/io/config.h"
#include "treward/io/files.h"
#include "treward/io/package_paths.h"
#include "treward/io/reward_model_file.h"
#include "treward/learn/adversarial.h"
#include "treward/learn/evaluate.h"
#include "treward/learn/run_dir.h"
#include "treward/ros/bag_reader.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/task.h"

namespace treward::cli {
namespace {

using io::fileExists;

std::string requireFile(const std::string& path, const std::string& what) {
  if (!fileExists(path)) throw std::invalid_argument(what + " not found: " + path);
  return path;
}

// data/policies/<task>_expert.bin of the package (io::packageDirs()); "" if none.
// The EpisodeReturn topic recorded next to a State topic: ".../state" -> ".../episode_return",
// ".../non_expert_state" -> ".../non_expert_episode_return" (record-demo's naming).
std::string returnTopicFor(const std::string& state_topic) {
  const std::string suffix = "state";
  if (state_topic.size() >= suffix.size() &&
      state_topic.compare(state_topic.size() - suffix.size(), suffix.size(), suffix) == 0)
    return state_topic.substr(0, state_topic.size() - suffix.size()) + "episode_return";
  return "";
}

// Ground-truth return of every trajectory of @p set from the EpisodeReturn messages of
// @p topic: matched by episode number (treward/State) and checked against the trajectory
// length; other types are paired in order when the counts agree. NaN = unknown.
std::vector<double> matchReturns(const std::string& bag, const std::string& topic, const rosio::TrajectorySet& set,
                                 std::string& note) {
  std::vector<double> out(set.trajectories.size(), std::nan(""));
  if (topic.empty() || topic == "none" || set.trajectories.empty()) {
    note = "no return topic";
    return out;
  }
  const auto recs = rosio::readEpisodeReturns(bag, topic);
  if (recs.empty()) {
    note = topic + " not in the bag";
    return out;
  }
  std::size_t matched = 0, length_mismatch = 0;
  const bool by_id = !set.episode_ids.empty() && set.episode_ids.front() >= 0;
  if (by_id) {
    std::map<int64_t, rosio::EpisodeReturnRecord> by_ep;
    for (const auto& r : recs) by_ep[r.episode] = r;
    for (std::size_t i = 0; i < set.trajectories.size(); ++i) {
      const auto it = by_ep.find(set.episode_ids[i]);
      if (it == by_ep.end()) continue;
      if (static_cast<Eigen::Index>(it->second.steps) != set.trajectories[i].rows()) {
        ++length_mismatch;
        continue;
      }
      out[i] = it->second.ground_truth_return;
      ++matched;
    }
  } else if (recs.size() == set.trajectories.size()) {
    for (std::size_t i = 0; i < recs.size(); ++i) out[i] = recs[i].ground_truth_return, ++matched;
  }
  note = topic + ": " + std::to_string(matched) + " of " + std::to_string(set.trajectories.size()) + " matched";
  if (length_mismatch) note += ", " + std::to_string(length_mismatch) + " with a different length skipped";
  return out;
}

// A key a run recorded in its settings.yaml ("" when absent): its task, its learner kind.
std::string runSetting(const std::string& settings, const std::string& key) {
  if (!io::fileExists(settings)) return "";
  const YAML::Node n = io::config::loadFile(settings);
  return n[key] ? io::config::readString(n[key], settings + ": " + key) : "";
}
std::string runTask(const std::string& settings) { return runSetting(settings, "task"); }
std::string runKind(const std::string& settings) {
  const std::string kind = runSetting(settings, "learner");
  return kind.empty() ? runSetting(settings, "adversarial.kind") : kind;  // the key until 2026-12-25
}

int run(int argc, char** argv) {
  std::map<std::string, std::string> spec = {
      {"run", "run directory (reads DIR/reward.yaml, or an adversarial run's DIR/discriminator.bin, and "
              "DIR/policy.bin)"},
      {"reward", "reward model YAML (instead of --run)"},
      {"policy", "learner policy file (instead of --run)"},
      {"bag", "demo bag: expert (and non-expert) trajectories and their EpisodeReturn topics (default with --run: the bag it learned from)"},
      {"task", "task (default: the reward model's task)"},
      {"return-topic", "expert EpisodeReturn topic (default: <topic> with state -> episode_return; none = off)"},
      {"non-expert-return-topic", "non-expert EpisodeReturn topic (default derived the same way)"},
      {"expert-policy", "expert policy (default: <name>_expert.bin beside a task file, else data/policies/<name>_expert.bin, if it exists; none = off)"},
      {"non-expert-policy", "non-expert policy for the correlation set (optional)"},
      {"protocol", "gymnasium (default: termination on, deterministic actions, 3 seeds x 10 episodes) | paper "
                   "(the authors': termination off, sampled actions, 5 episodes)"},
      {"episodes", "episodes per seed (default: the protocol's)"},
      {"seeds", "evaluation seeds (default: the protocol's)"},
      {"correlation-trajectories", "trajectories of the correlation study (default 150)"},
      {"wasserstein-states", "states subsampled from each set (default 1000)"},
      {"max-episode-steps", "episode length limit (default 1000)"},
      {"envs", "parallel env copies (default 4)"},
      {"seed", "first reset seed of the evaluation (default 3000000)"},
      {"out", "write the results as YAML to this file (atomic)"}};
  std::vector<std::string> flags = {"stochastic"};
  addDemoOptionFlags(spec, flags);  // the bag options of treward select and learn (--non-expert-bag, ...)
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf("usage: treward evaluate (--run DIR | --reward R.yaml --policy P.bin) --bag B.bag [options]\n");
      for (const auto& kv : spec)
        if (!isDemoOptionFlag(kv.first)) std::printf("  --%-26s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf("  --%-26s %s\n", "stochastic", "sample actions from the policies (default deterministic)");
      printDemoOptionFlags();
      return 0;
    }
  Args a(argc, argv, 0, spec, flags);
  std::string reward_file, policy_file;
  // --run: the run's status before the policy is measured, so that the evaluation file records
  // the iteration it evaluated. A status file that cannot be read costs that record, not the run.
  std::optional<learn::RunStatus> run_status;
  if (a.has("run")) {
    if (a.has("reward") || a.has("policy")) throw std::invalid_argument("give either --run or --reward/--policy, not both");
    const std::string dir = a.required("run");
    namespace files = learn::run_files;
    const auto in_run = [&](const char* name) { return dir + "/" + name; };
    if (io::fileExists(in_run(files::kStatus))) {
      try {
        run_status = learn::readRunStatus(dir);
      } catch (const std::runtime_error& e) {
        std::printf("[evaluate] warning: %s; the evaluation file will not record the iteration evaluated\n", e.what());
      }
    }
    // an adversarial baseline's run has a network instead of a reward model, the ground-truth
    // reference run neither
    if (!io::fileExists(in_run(files::kReward)) && io::fileExists(in_run(files::kDiscriminator)))
      reward_file = in_run(files::kDiscriminator);
    else if (!io::fileExists(in_run(files::kReward)) && runKind(in_run(files::kSettings)) == "ground_truth")
      reward_file = "none";
    else
      reward_file = requireFile(in_run(files::kReward), "reward model (--run " + dir + ")");
    policy_file = requireFile(in_run(files::kPolicy), "learner policy (--run " + dir + ")");
  } else {
    if (!a.has("reward") || !a.has("policy"))
      throw std::invalid_argument("missing --run DIR, or both --reward R.yaml and --policy P.bin");
    reward_file = requireFile(a.required("reward"), "reward model (--reward)");
    policy_file = requireFile(a.required("policy"), "learner policy (--policy)");
  }
  // A run's own bags (demos.yaml, written by treward learn) when not given.
  std::string run_bag, run_non_expert_bag;
  if (a.has("run") && io::fileExists(a.required("run") + "/" + learn::run_files::kDemos)) {
    const YAML::Node d = YAML::LoadFile(a.required("run") + "/" + learn::run_files::kDemos);
    if (d["bag"]) run_bag = d["bag"].as<std::string>();
    if (d["non_expert_bag"]) run_non_expert_bag = d["non_expert_bag"].as<std::string>();
  }
  if (!a.has("bag") && run_bag.empty())
    throw std::invalid_argument("missing required option --bag (expert demonstrations)");
  const std::string bag = a.has("bag") ? requireFile(a.required("bag"), "bag (--bag)")
                                       : requireFile(run_bag, "bag (the run's demos.yaml; or give --bag)");

  learn::EvaluationInputs in;
  const bool network = reward_file.size() > 4 && reward_file.compare(reward_file.size() - 4, 4, ".bin") == 0;
  if (reward_file == "none") {  // the ground-truth reference: returns and W1 (expert-std units)
    const std::string dir = a.required("run");
    in.reward.task = runTask(dir + "/" + learn::run_files::kSettings);
    in.reward.description = "none (SAC on the task's ground-truth reward)";
    in.reward.scale_units = "states divided by the expert's per-dimension std";
    in.reward.scale_label = "expert-std units";
  } else if (network) {
    const std::string dir = reward_file.substr(0, reward_file.rfind('/'));
    in.reward = learn::trajectoryReward(
        std::make_shared<const learn::AdversarialReward>(learn::AdversarialReward::load(reward_file)),
        runTask(dir + "/" + learn::run_files::kSettings));
  } else {
    in.reward = learn::TrajectoryReward::of(io::loadRewardModelYaml(reward_file));
  }
  in.policy_file = policy_file;
  learn::EvaluationConfig cfg;
  cfg.task = a.str("task", in.reward.task.empty() ? std::string(sim::kDefaultTask) : in.reward.task);
  cfg.setProtocol(a.str("protocol", "gymnasium"));  // the options below refine it
  cfg.episodes = static_cast<int>(a.integer("episodes", cfg.episodes, 1, 1000000));
  cfg.seeds = static_cast<int>(a.integer("seeds", cfg.seeds, 1, 10000));
  cfg.correlation_trajectories = static_cast<int>(a.integer("correlation-trajectories", cfg.correlation_trajectories, 0, 1000000));
  cfg.wasserstein_states = static_cast<int>(a.integer("wasserstein-states", cfg.wasserstein_states, 0, 100000000));
  cfg.max_episode_steps = static_cast<int>(a.integer("max-episode-steps", cfg.max_episode_steps, 1, 100000000));
  cfg.num_envs = static_cast<int>(a.integer("envs", cfg.num_envs, 1, 1024));
  cfg.seed_base = a.seed("seed", cfg.seed_base);
  if (a.flag("stochastic")) cfg.stochastic_actions = true;
  cfg.validate();
  const sim::ResolvedTask resolved = sim::resolveTask(cfg.task, "");
  // Episodes last the robot's episode_steps unless --max-episode-steps says otherwise.
  if (!a.has("max-episode-steps")) cfg.max_episode_steps = resolved.robot->episode_steps;

  const std::string ep = a.str("expert-policy", "");
  if (ep == "none") {
    in.expert_policy_file.clear();
  } else if (!ep.empty()) {
    in.expert_policy_file = requireFile(ep, "expert policy (--expert-policy)");
  } else {
    in.expert_policy_file = learn::defaultExpertPolicy(cfg.task);
  }
  if (a.has("non-expert-policy"))
    in.non_expert_policy_file = requireFile(a.required("non-expert-policy"), "non-expert policy (--non-expert-policy)");

  rosio::DemoSource src;
  src.bag = bag;
  src.task = cfg.task;
  src.robot = resolved.robot;
  readDemoOptionFlags(a, src);
  // the run's non-expert bag goes with the run's bag (a robot bag holds one /joint_states)
  if (src.non_expert_bag.empty() && !run_non_expert_bag.empty() && io::absolutePath(bag) == run_bag) {
    src.non_expert_bag = requireFile(run_non_expert_bag, "non-expert bag (the run's demos.yaml; or give --non-expert-bag)");
    std::printf("[evaluate] the run's non-expert bag: %s\n", src.non_expert_bag.c_str());
  }
  const rosio::Demos demos = rosio::loadDemos(src);
  in.expert = demos.expert.trajectories;
  in.non_expert = demos.non_expert.trajectories;
  std::string note_e, note_n;
  in.expert_returns =
      matchReturns(bag, a.str("return-topic", returnTopicFor(demos.expert.topic)), demos.expert, note_e);
  if (!demos.non_expert.trajectories.empty())
    in.non_expert_returns =
        matchReturns(src.non_expert_bag.empty() ? bag : src.non_expert_bag,  // --non-expert-bag: its own returns
                     a.str("non-expert-return-topic", returnTopicFor(demos.non_expert.topic)), demos.non_expert, note_n);
  std::printf("[evaluate] %s: %zu expert trajectories from %s (returns: %s), %zu non-expert%s\n", bag.c_str(),
              in.expert.size(), demos.expert.topic.c_str(), note_e.c_str(), in.non_expert.size(),
              in.non_expert.empty() ? ""
                                    : (" from " + (src.non_expert_bag.empty() ? "" : src.non_expert_bag + " ") +
                                       demos.non_expert.topic + " (returns: " + note_n + ")")
                                          .c_str());
  std::printf("[evaluate] reward %s (%d %s), learner %s, expert policy %s, non-expert policy %s\n",
              reward_file.c_str(), in.reward.parameters, network ? "network parameters" : "terms", policy_file.c_str(),
              in.expert_policy_file.empty() ? "none" : in.expert_policy_file.c_str(),
              in.non_expert_policy_file.empty() ? "none" : in.non_expert_policy_file.c_str());
  std::fflush(stdout);

  const learn::EvaluationResult res = learn::evaluatePolicy(cfg, in, [](const std::string& line) {
    std::printf("[evaluate] %s\n", line.c_str());
    std::fflush(stdout);
  });
  std::printf("%s", res.table().c_str());
  if (a.has("out")) {
    const std::string out = a.required("out");
    std::string yaml = "# treward evaluate --reward " + reward_file + " --policy " + policy_file + " --bag " + bag + "\n";
    yaml += res.toYaml();
    if (run_status) {
      // the iteration evaluated: a resume that trains the run on leaves this file behind it
      // (learn::staleEvaluationWarning(); scripts/runs_table.py compares it with status.yaml)
      YAML::Emitter y;
      y << YAML::BeginMap << YAML::Key << "evaluated_run" << YAML::Value << YAML::BeginMap;
      y << YAML::Key << "directory" << YAML::Value << a.required("run");
      y << YAML::Key << "state" << YAML::Value << run_status->state;
      y << YAML::Key << "completed_iterations" << YAML::Value << run_status->completed_iterations;
      y << YAML::EndMap << YAML::EndMap;
      yaml += std::string(y.c_str()) + "\n";
    }
    io::writeFileAtomic(out, yaml);
    std::printf("[evaluate] wrote %s\n", out.c_str());
  }
  return 0;
}

const Register reg({"evaluate", "returns, expert ratio, reward correlation, Wasserstein distance of a learned reward",
                    run});

}  // namespace
}  // namespace treward::cli
