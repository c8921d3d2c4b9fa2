#include "treward/learn/policy_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "treward/core/random.h"
#include "treward/core/strings.h"
#include "treward/io/files.h"
#include "treward/learn/rollout.h"

namespace treward::learn {

std::string learningCurveCsv(const std::vector<EpisodeRecord>& episodes, bool with_learned_return) {
  std::ostringstream os;
  os.precision(10);
  os << "env_steps,episode,length,return_gt," << (with_learned_return ? "return_learned," : "")
     << "terminated\n";
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const EpisodeRecord& r = episodes[e];
    os << r.env_steps << "," << e << "," << r.length << "," << r.return_gt << ",";
    if (with_learned_return) os << r.return_train << ",";
    os << (r.terminated ? 1 : 0) << "\n";
  }
  return os.str();
}

void trainToMarks(SacTrainer& trainer, long total_steps, std::vector<long> marks,
                  const std::function<void(long)>& on_mark,
                  const std::function<void(const TrainProgress&)>& progress,
                  double progress_every_s) {
  marks.erase(std::remove_if(marks.begin(), marks.end(),
                             [&](long m) { return m <= 0 || m >= total_steps; }),
              marks.end());
  marks.push_back(total_steps);
  std::sort(marks.begin(), marks.end());
  marks.erase(std::unique(marks.begin(), marks.end()), marks.end());
  for (long m : marks) {
    if (m > trainer.envSteps()) trainer.train(m - trainer.envSteps(), progress, progress_every_s);
    if (on_mark) on_mark(m);
  }
}

PolicyEvaluation evaluateDeterministic(SacTrainer& trainer, int episodes, uint64_t seed_base) {
  PolicyEvaluation ev;
  if (episodes <= 0) return ev;
  sim::VecEnv env(trainer.config().task, std::min(episodes, 4), sim::EnvOptions{}, 1);
  const auto rolls = collectRollouts(
      env, [&](const Eigen::Ref<const RowMatrixXd>& o, RowMatrixXd& a) { trainer.act(o, a); },
      episodes, seed_base);
  for (const auto& r : rolls) ev.returns.push_back(r.return_gt);
  const double n = static_cast<double>(ev.returns.size());
  for (double r : ev.returns) ev.mean += r / n;
  for (double r : ev.returns) ev.std += (r - ev.mean) * (r - ev.mean) / n;
  ev.std = std::sqrt(ev.std);
  return ev;
}

namespace {

// train_policy.yaml: the settings, then (at the end) the summary.
std::string runYaml(const PolicyTrainingOptions& o, const SacTrainer& trainer,
                    const PolicyTrainingSummary* summary) {
  const TrainConfig& t = trainer.config();
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::BeginMap;
  y << YAML::Key << "task" << YAML::Value << t.task;
  y << YAML::Key << "reward" << YAML::Value << (o.reward ? "model" : "ground_truth");
  if (o.reward) {
    y << YAML::Key << "reward_file" << YAML::Value << o.reward_source;
    y << YAML::Key << "reward_expression" << YAML::Value << o.reward->expression(6);
  }
  y << YAML::Key << "profile" << YAML::Value << o.profile_source;
  y << YAML::Key << "steps" << YAML::Value << o.steps;
  y << YAML::Key << "seed" << YAML::Value << t.seed;
  y << YAML::Key << "terminate_when_unhealthy" << YAML::Value << t.terminate_when_unhealthy;
  y << YAML::Key << "max_episode_steps" << YAML::Value << t.max_episode_steps;
  y << YAML::Key << "sac" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "num_envs" << YAML::Value << t.num_envs;
  y << YAML::Key << "learning_starts" << YAML::Value << t.learning_starts;
  y << YAML::Key << "updates_per_transition" << YAML::Value << t.updates_per_transition;
  y << YAML::Key << "buffer_capacity" << YAML::Value << t.buffer_capacity;
  y << YAML::Key << "hidden" << YAML::Value << YAML::Flow << t.sac.hidden;
  y << YAML::Key << "batch_size" << YAML::Value << t.sac.batch_size;
  y << YAML::Key << "lr" << YAML::Value << t.sac.lr;
  y << YAML::Key << "gamma" << YAML::Value << t.sac.gamma;
  y << YAML::Key << "tau" << YAML::Value << t.sac.tau;
  y << YAML::EndMap;
  y << YAML::Key << "finished" << YAML::Value << (summary != nullptr);
  if (summary) {
    const PolicyTrainingSummary& s = *summary;
    y << YAML::Key << "summary" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "env_steps" << YAML::Value << s.env_steps;
    y << YAML::Key << "updates" << YAML::Value << s.updates;
    y << YAML::Key << "episodes" << YAML::Value << s.episodes;
    y << YAML::Key << "recent_return_gt" << YAML::Value << s.recent_return_gt;
    if (o.reward) y << YAML::Key << "recent_return_learned" << YAML::Value << s.recent_return_learned;
    y << YAML::Key << "wall_s" << YAML::Value << s.wall_s;
    y << YAML::Key << "eval_episodes" << YAML::Value << s.evaluation.returns.size();
    if (!s.evaluation.returns.empty()) {
      y << YAML::Key << "eval_return_mean" << YAML::Value << s.evaluation.mean;
      y << YAML::Key << "eval_return_std" << YAML::Value << s.evaluation.std;
      y << YAML::Key << "eval_returns" << YAML::Value << YAML::Flow << s.evaluation.returns;
    }
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace

PolicyTrainingSummary trainPolicy(const PolicyTrainingOptions& o,
                                  const std::function<void(const TrainProgress&)>& progress,
                                  const std::function<void(const std::string&)>& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto say = [&](const std::string& m) {
    if (log) log(m);
  };
  if (o.steps <= 0) throw std::invalid_argument("train-policy: steps must be > 0");
  if (o.out_dir.empty()) throw std::invalid_argument("train-policy: no output directory");
  if (o.save_every < 0) throw std::invalid_argument("train-policy: save_every must be >= 0");
  SacTrainer trainer(o.train, o.reward);  // throws on a dimension mismatch
  io::makeDirectories(o.out_dir);
  const std::string dir = o.out_dir + "/";
  const bool learned = o.reward != nullptr;
  io::writeFileAtomic(dir + "train_policy.yaml", runYaml(o, trainer, nullptr));
  say("task " + o.train.task + ", " + std::to_string(o.steps) + " steps, " +
      std::to_string(o.train.num_envs) + " envs, reward " +
      (learned ? o.reward->expression(3) : std::string("ground truth")) + ", out " + o.out_dir);

  const auto save = [&](long) {
    trainer.sac().savePolicy(dir + "policy.bin");
    std::vector<EpisodeRecord> eps = trainer.episodes();
    if (!learned)  // no learned reward: the column is there but empty (nan)
      for (auto& e : eps) e.return_train = std::numeric_limits<double>::quiet_NaN();
    io::writeFileAtomic(dir + "learning_curve.csv", learningCurveCsv(eps, true));
  };
  std::vector<long> marks;
  if (o.save_every > 0)
    for (long s = o.save_every; s < o.steps; s += o.save_every) marks.push_back(s);
  trainToMarks(trainer, o.steps, marks, save, progress, o.progress_every_s);

  PolicyTrainingSummary s;
  s.env_steps = trainer.envSteps();
  s.updates = trainer.sac().updates();
  const auto& eps = trainer.episodes();
  s.episodes = static_cast<int>(eps.size());
  const int last = std::min<int>(10, s.episodes);
  for (int j = 0; j < last; ++j) {
    s.recent_return_gt += eps[eps.size() - 1 - j].return_gt / last;
    s.recent_return_learned += eps[eps.size() - 1 - j].return_train / last;
  }
  if (!learned) s.recent_return_learned = std::numeric_limits<double>::quiet_NaN();
  s.evaluation = evaluateDeterministic(trainer, o.eval_episodes, core::streams::kPolicyEvaluation.derive(o.train.seed));
  s.wall_s = core::secondsSince(t0);
  io::writeFileAtomic(dir + "train_policy.yaml", runYaml(o, trainer, &s));
  if (!s.evaluation.returns.empty()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "deterministic ground-truth return over %zu episodes: %.1f +- %.1f",
                  s.evaluation.returns.size(), s.evaluation.mean, s.evaluation.std);
    say(buf);
  }
  say("wrote " + dir + "policy.bin, learning_curve.csv, train_policy.yaml");
  return s;
}

}  // namespace treward::learn
