#include "treward/learn/evaluate.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "treward/core/strings.h"
#include "treward/io/files.h"
#include "treward/io/package_paths.h"
#include "treward/sim/robot.h"
#include "treward/core/random.h"
#include "treward/core/metrics.h"
#include "treward/learn/rollout.h"
#include "treward/rl/policy.h"
#include "treward/sim/vec_env.h"

namespace treward::learn {

std::string defaultExpertPolicy(const std::string& task) {
  const std::string name = sim::taskDisplayName(task);
  const bool file = name != task;
  if (file) {
    const std::string path = io::absolutePath(task);
    const std::string beside = path.substr(0, path.rfind('/') + 1) + name + "_expert.bin";
    if (io::isRegularFile(beside)) return beside;
  }
  return io::findPackageFile("data/policies/" + name + "_expert.bin");
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requirePositive(long v, const char* name) {
  if (v < 1) throw std::invalid_argument(std::string("evaluation config: ") + name + " must be >= 1, got " + std::to_string(v));
}

// A policy file checked against the task's dimensions.
rl::Policy loadPolicy(const std::string& path, const char* what, int obs_dim, int act_dim, const std::string& task) {
  rl::Policy p = rl::Policy::load(path);
  if (p.obsDim() != obs_dim || p.actDim() != act_dim)
    throw std::invalid_argument(std::string(what) + " " + path + " has obs/act dimensions " + std::to_string(p.obsDim()) +
                                "/" + std::to_string(p.actDim()) + " but task " + task + " has " +
                                std::to_string(obs_dim) + "/" + std::to_string(act_dim));
  return p;
}

// Rolls policies out in one VecEnv; deterministic or sampled actions.
class Roller {
 public:
  Roller(const EvaluationConfig& c) : cfg_(c) {
    sim::EnvOptions topts;
    topts.terminate_when_unhealthy = c.terminate_when_unhealthy;
    topts.max_episode_steps = c.max_episode_steps;
    env_ = std::make_unique<sim::VecEnv>(c.task, c.num_envs, topts, c.env_threads);
  }
  sim::VecEnv& env() { return *env_; }
  std::vector<Rollout> run(const rl::Policy& p, int episodes, uint64_t seed_base) {
    if (episodes <= 0) return {};
    std::mt19937_64 rng(core::streams::kEvaluationActions.derive(seed_base));
    const BatchPolicy bp = [&](const Eigen::Ref<const RowMatrixXd>& o, RowMatrixXd& a) {
      if (!cfg_.stochastic_actions) {
        p.actBatch(o, a);
        return;
      }
      a.resize(o.rows(), p.actDim());
      for (Eigen::Index i = 0; i < o.rows(); ++i) p.sample(o.row(i).data(), a.row(i).data(), rng);
    };
    return collectRollouts(*env_, bp, episodes, seed_base);
  }

 private:
  EvaluationConfig cfg_;
  std::unique_ptr<sim::VecEnv> env_;
};

PolicyReturns evaluateReturns(Roller& roller, const rl::Policy& p, const std::string& file, const EvaluationConfig& c,
                              std::vector<Rollout>* keep) {
  PolicyReturns out;
  out.policy_file = file;
  std::vector<double> all_r, all_v;
  std::vector<int> all_l;
  for (int k = 0; k < c.seeds; ++k) {
    SeedReturns s;
    s.seed_index = k;
    s.first_reset_seed = c.seed_base + 10000ULL * static_cast<uint64_t>(k);
    std::vector<Rollout> rolls = roller.run(p, c.episodes, s.first_reset_seed);
    std::vector<double> r, v;
    std::vector<int> l;
    for (const Rollout& ro : rolls) {
      r.push_back(ro.return_gt);
      v.push_back(ro.mean_x_velocity);
      l.push_back(ro.length);
    }
    all_r.insert(all_r.end(), r.begin(), r.end());
    all_v.insert(all_v.end(), v.begin(), v.end());
    all_l.insert(all_l.end(), l.begin(), l.end());
    s.stats = ReturnStats::of(r, v, l);
    out.per_seed.push_back(std::move(s));
    if (keep)
      for (Rollout& ro : rolls) keep->push_back(std::move(ro));
  }
  out.pooled = ReturnStats::of(all_r, all_v, all_l);
  std::vector<double> means;
  for (const auto& s : out.per_seed) means.push_back(s.stats.mean);
  out.std_of_seed_means = ReturnStats::of(means).std;
  return out;
}

RowMatrixXd stack(const std::vector<const StateTrajectory*>& parts, int dim) {
  Eigen::Index rows = 0;
  for (const auto* t : parts) rows += t->rows();
  RowMatrixXd out(rows, dim);
  Eigen::Index r = 0;
  for (const auto* t : parts) {
    out.middleRows(r, t->rows()) = *t;
    r += t->rows();
  }
  return out;
}

void checkTrajectories(const std::vector<StateTrajectory>& t, const std::vector<double>& returns, const char* what,
                       int dim) {
  if (!returns.empty() && returns.size() != t.size())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(returns.size()) + " returns for " +
                                std::to_string(t.size()) + " trajectories");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i].cols() != dim)
      throw std::invalid_argument(std::string(what) + " trajectory " + std::to_string(i) + " has dimension " +
                                  std::to_string(t[i].cols()) + ", the task and reward model have " +
                                  std::to_string(dim));
    if (t[i].rows() == 0) throw std::invalid_argument(std::string(what) + " trajectory " + std::to_string(i) + " is empty");
  }
}

// YAML helpers.
void emitStats(YAML::Emitter& y, const ReturnStats& s, bool per_episode) {
  y << YAML::BeginMap;
  y << YAML::Key << "episodes" << YAML::Value << s.episodes;
  y << YAML::Key << "return_mean" << YAML::Value << s.mean;
  y << YAML::Key << "return_std" << YAML::Value << s.std;
  if (!s.x_velocities.empty()) y << YAML::Key << "mean_x_velocity" << YAML::Value << s.mean_x_velocity;
  if (!s.lengths.empty()) y << YAML::Key << "mean_length" << YAML::Value << s.mean_length;
  if (per_episode) {
    y << YAML::Key << "returns" << YAML::Value << YAML::Flow << s.returns;
    if (!s.x_velocities.empty()) y << YAML::Key << "x_velocities" << YAML::Value << YAML::Flow << s.x_velocities;
    if (!s.lengths.empty()) y << YAML::Key << "lengths" << YAML::Value << YAML::Flow << s.lengths;
  }
  y << YAML::EndMap;
}

void emitPolicy(YAML::Emitter& y, const PolicyReturns& p) {
  y << YAML::BeginMap;
  y << YAML::Key << "policy_file" << YAML::Value << p.policy_file;
  y << YAML::Key << "pooled" << YAML::Value;
  emitStats(y, p.pooled, false);
  y << YAML::Key << "std_of_seed_means" << YAML::Value << p.std_of_seed_means;
  y << YAML::Key << "per_seed" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : p.per_seed) {
    y << YAML::BeginMap;
    y << YAML::Key << "seed_index" << YAML::Value << s.seed_index;
    y << YAML::Key << "first_reset_seed" << YAML::Value << s.first_reset_seed;
    y << YAML::Key << "stats" << YAML::Value;
    emitStats(y, s.stats, true);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
}

std::string fmt(double v, int prec = 1) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

}  // namespace

void EvaluationConfig::setProtocol(const std::string& name) {
  if (name == "gymnasium") {
    terminate_when_unhealthy = true;
    stochastic_actions = false;
    episodes = 10;
    seeds = 3;
  } else if (name == "paper") {
    terminate_when_unhealthy = false;
    stochastic_actions = true;
    episodes = 5;
    seeds = 1;
  } else {
    throw std::invalid_argument("evaluation protocol '" + name +
                                "' is unknown: gymnasium (termination on, deterministic actions, 3 x 10 "
                                "episodes) or paper (termination off, sampled actions, 5 episodes)");
  }
}

std::string EvaluationConfig::protocol() const {
  if (terminate_when_unhealthy && !stochastic_actions) return "gymnasium";
  if (!terminate_when_unhealthy && stochastic_actions) return "paper";
  return "custom";
}

void EvaluationConfig::validate() const {
  requirePositive(episodes, "episodes");
  requirePositive(seeds, "seeds");
  requirePositive(wasserstein_states, "wasserstein_states");
  requirePositive(max_episode_steps, "max_episode_steps");
  requirePositive(num_envs, "num_envs");
  if (episodes > 10000) throw std::invalid_argument("evaluation config: episodes must be <= 10000 (reset seeds)");
  if (correlation_trajectories < 0 || correlation_trajectories > 300000)
    throw std::invalid_argument("evaluation config: correlation_trajectories must be in [0, 300000], got " +
                                std::to_string(correlation_trajectories));
  if (env_threads < 0) throw std::invalid_argument("evaluation config: env_threads must be >= 0");
  if (task.empty()) throw std::invalid_argument("evaluation config: task is empty");
}

ReturnStats ReturnStats::of(std::vector<double> returns, std::vector<double> x_velocities, std::vector<int> lengths) {
  ReturnStats s;
  s.episodes = static_cast<int>(returns.size());
  if (s.episodes > 0) {
    for (double r : returns) s.mean += r;
    s.mean /= s.episodes;
    for (double r : returns) s.std += (r - s.mean) * (r - s.mean);
    s.std = std::sqrt(s.std / s.episodes);
  } else {
    s.mean = s.std = kNaN;
  }
  if (!x_velocities.empty()) {
    for (double v : x_velocities) s.mean_x_velocity += v;
    s.mean_x_velocity /= static_cast<double>(x_velocities.size());
  }
  if (!lengths.empty()) {
    for (int l : lengths) s.mean_length += l;
    s.mean_length /= static_cast<double>(lengths.size());
  }
  s.returns = std::move(returns);
  s.x_velocities = std::move(x_velocities);
  s.lengths = std::move(lengths);
  return s;
}

TrajectoryReward TrajectoryReward::of(const core::RewardModel& model) {
  TrajectoryReward r;
  r.task = model.task();
  r.description = model.expression(4);
  r.parameters = model.numTerms();
  r.dim = model.dim();
  r.trajectory_return = [model](const StateTrajectory& t) { return model.evaluateBatch(t).sum(); };
  r.scale = model.normalizer().scale();
  r.scale_units = std::string("states divided by the reward model's normalizer scale (") +
                  (model.normalizer().clipped() ? "box: half the clip box's width"
                                                : "offset/scale normalizer, e.g. the expert std") +
                  "), not clipped";
  return r;
}

EvaluationResult evaluatePolicy(const EvaluationConfig& c, const EvaluationInputs& in,
                                const std::function<void(const std::string&)>& log) {
  const auto t0 = std::chrono::steady_clock::now();
  c.validate();
  const auto say = [&](const std::string& s) {
    if (log) log(s);
  };
  const TrajectoryReward& model = in.reward;
  // no learned reward (the ground-truth reference run): returns and W1 only, no correlation
  const bool has_reward = static_cast<bool>(model.trajectory_return);
  if (in.expert.empty()) throw std::invalid_argument("evaluation: no expert trajectories given");
  if (in.policy_file.empty()) throw std::invalid_argument("evaluation: no learner policy file given");
  Roller roller(c);
  const int od = roller.env().obsDim(), ad = roller.env().actDim();
  if (has_reward && model.dim != od)
    throw std::invalid_argument("evaluation: the reward model has state dimension " + std::to_string(model.dim) +
                                " but task " + c.task + " has " + std::to_string(od));
  checkTrajectories(in.expert, in.expert_returns, "expert", od);
  checkTrajectories(in.non_expert, in.non_expert_returns, "non-expert", od);
  const rl::Policy learner = loadPolicy(in.policy_file, "learner policy", od, ad, c.task);
  std::unique_ptr<rl::Policy> expert_pol, non_expert_pol;
  if (!in.expert_policy_file.empty())
    expert_pol = std::make_unique<rl::Policy>(loadPolicy(in.expert_policy_file, "expert policy", od, ad, c.task));
  if (!in.non_expert_policy_file.empty())
    non_expert_pol =
        std::make_unique<rl::Policy>(loadPolicy(in.non_expert_policy_file, "non-expert policy", od, ad, c.task));

  EvaluationResult res;
  res.task = sim::taskDisplayName(c.task);  // a robot's name, not its task file's path
  if (res.task != c.task) res.task_file = c.task;
  res.config = c;
  res.reward_expression = model.description;
  res.learned_return_form = model.trajectory_return ? model.return_form : "none (no learned reward)";
  res.reward_parameters = model.parameters;
  res.has_ground_truth = roller.env().env(0).hasGroundTruth();
  if (!res.has_ground_truth) say("the task file gives no ground-truth reward: no return to report; W1 and the learned-return gap instead");

  // 1. Ground-truth returns over seeds x episodes (learner, and the expert policy if given).
  say("learner returns: " + std::to_string(c.seeds) + " seeds x " + std::to_string(c.episodes) + " episodes");
  std::vector<Rollout> learner_rolls, expert_rolls;
  res.learner = evaluateReturns(roller, learner, in.policy_file, c, &learner_rolls);
  if (expert_pol) {
    say("expert policy returns: " + std::to_string(c.seeds) + " seeds x " + std::to_string(c.episodes) + " episodes");
    res.has_expert_policy = true;
    res.expert_policy = evaluateReturns(roller, *expert_pol, in.expert_policy_file, c, &expert_rolls);
  }
  {
    std::vector<double> known;
    for (double r : in.expert_returns)
      if (std::isfinite(r)) known.push_back(r);
    if (!known.empty()) {
      res.has_expert_demo_returns = true;
      res.expert_demos = ReturnStats::of(known);
    }
  }
  if (res.has_expert_demo_returns) {
    res.expert_reference = "expert_demos";
    res.expert_return = res.expert_demos.mean;
  } else if (res.has_expert_policy) {
    res.expert_reference = "expert_policy";
    res.expert_return = res.expert_policy.pooled.mean;
  } else {
    res.expert_reference = "none";
    res.expert_return = kNaN;
  }
  res.return_ratio = std::isfinite(res.expert_return) && res.expert_return != 0
                         ? res.learner.pooled.mean / res.expert_return
                         : kNaN;
  if (!res.has_ground_truth) {
    res.expert_reference = "none (no ground truth)";
    res.expert_return = res.return_ratio = kNaN;
  }
  res.learned_return_gap = kNaN;
  if (has_reward && !learner_rolls.empty()) {
    double e = 0, l = 0;
    for (const auto& t : in.expert) e += model.trajectory_return(t);
    for (const auto& r : learner_rolls) l += model.trajectory_return(r.states);
    res.learned_return_gap = e / static_cast<double>(in.expert.size()) - l / static_cast<double>(learner_rolls.size());
  }

  // 2. Correlation of learned and ground-truth returns.
  const int total = has_reward && res.has_ground_truth ? c.correlation_trajectories : 0, share = total / 3;
  int taken = 0;
  const uint64_t corr_base = c.seed_base + 1000000ULL;
  const auto addRollouts = [&](const rl::Policy& p, int n, int group, const std::string& source) {
    if (n <= 0) return;
    say("correlation: " + std::to_string(n) + " " + source);
    const auto rolls = roller.run(p, n, corr_base + 100000ULL * static_cast<uint64_t>(group));
    for (const Rollout& r : rolls)
      res.correlation_samples.push_back({source, r.return_gt, model.trajectory_return(r.states), r.length});
    res.correlation_mix.push_back({source, n});
    taken += n;
  };
  const auto addDemos = [&](const std::vector<StateTrajectory>& t, const std::vector<double>& ret, int n,
                            const std::string& source) {
    int used = 0;
    for (std::size_t i = 0; i < ret.size() && used < n; ++i) {
      if (!std::isfinite(ret[i])) continue;
      res.correlation_samples.push_back({source, ret[i], model.trajectory_return(t[i]), static_cast<int>(t[i].rows())});
      ++used;
    }
    if (used > 0) res.correlation_mix.push_back({source, used});
    taken += used;
  };
  if (expert_pol)
    addRollouts(*expert_pol, share, 0, "expert_policy_rollouts");
  else
    addDemos(in.expert, in.expert_returns, share, "expert_demos");
  if (non_expert_pol)
    addRollouts(*non_expert_pol, share, 1, "non_expert_policy_rollouts");
  else
    addDemos(in.non_expert, in.non_expert_returns, share, "non_expert_demos");
  addRollouts(learner, total - taken, 2, "learner_rollouts");
  // Pearson over a subset of the samples (NaN and a note when undefined).
  const auto pearsonOf = [&res](bool with_learner, std::string& note) {
    std::vector<double> gt, lr;
    for (const auto& c : res.correlation_samples)
      if (with_learner || c.source != "learner_rollouts") {
        gt.push_back(c.ground_truth_return);
        lr.push_back(c.learned_return);
      }
    try {
      return core::pearson(Eigen::Map<const Eigen::VectorXd>(lr.data(), static_cast<Eigen::Index>(lr.size())),
                           Eigen::Map<const Eigen::VectorXd>(gt.data(), static_cast<Eigen::Index>(gt.size())));
    } catch (const std::invalid_argument& e) {
      note = e.what();
      return kNaN;
    }
  };
  res.pearson = pearsonOf(true, res.pearson_note);
  res.pearson_without_learner = pearsonOf(false, res.pearson_without_learner_note);
  if (!has_reward)
    res.pearson_note = res.pearson_without_learner_note = "no learned reward (a run on the ground-truth reward)";

  // 3. Wasserstein distance between expert demo states and learner evaluation states.
  {
    std::vector<const StateTrajectory*> ep, lp;
    for (const auto& t : in.expert) ep.push_back(&t);
    for (const auto& r : learner_rolls) lp.push_back(&r.states);
    const RowMatrixXd es = stack(ep, od), ls = stack(lp, od);
    res.expert_states = static_cast<int>(es.rows());
    res.learner_states = static_cast<int>(ls.rows());
    core::WassersteinOptions wo;
    wo.n = c.wasserstein_states;
    wo.seed = c.wasserstein_seed;
    wo.scale = model.scale;
    if (wo.scale.size() == 0) {  // no reward to take units from: the expert's per-dimension std
      const Eigen::RowVectorXd mean = es.colwise().mean();
      wo.scale = ((es.rowwise() - mean).array().square().colwise().sum() / std::max<double>(1, es.rows()))
                     .sqrt()
                     .max(1e-3)
                     .transpose();
    }
    say("wasserstein: " + std::to_string(std::min({wo.n, res.expert_states, res.learner_states})) +
        " states from each set");
    wo.p = 1;
    const core::WassersteinResult w1 = core::wassersteinSubsampled(es, ls, wo);
    wo.p = 2;
    const core::WassersteinResult w2 = core::wassersteinSubsampled(es, ls, wo);  // same subsets (same seed)
    res.wasserstein1 = w1.distance;
    res.wasserstein2 = w2.distance;
    res.wasserstein_states_used = w1.n_used;
    res.wasserstein_units = model.scale_units;
    res.wasserstein_label = model.scale_label;
  }
  // 4. The verdict without a ground truth: the learner's evaluation states against the demos'.
  {
    core::VerdictOptions vo = c.verdict;
    vo.reported = std::max(vo.reported, od);  // evaluation.yaml lists every feature's gap
    if (vo.travel_states.empty()) vo.travel_states = roller.env().env(0).baseTravelStates();
    const core::DemoReference ref(in.expert, roller.env().env(0).stateNames(), vo);
    std::vector<const StateTrajectory*> lp;
    for (const auto& r : learner_rolls) lp.push_back(&r.states);
    res.verdict = ref.judge(lp, c.max_episode_steps);
    if (!in.non_expert.empty()) res.non_expert_verdict = ref.judge(in.non_expert, c.max_episode_steps);
    if (!expert_rolls.empty()) {
      std::vector<const StateTrajectory*> ep;
      for (const auto& r : expert_rolls) ep.push_back(&r.states);
      res.expert_policy_verdict = ref.judge(ep, c.max_episode_steps);
    }
    say("verdict: the learner " + res.verdict.summary());
  }
  res.wall_s = core::secondsSince(t0);
  return res;
}

static void emitVerdict(YAML::Emitter& y, const core::Verdict& v) {
  y << YAML::BeginMap;
  y << YAML::Key << "verdict" << YAML::Value << v.word();
  y << YAML::Key << "summary" << YAML::Value << v.summary();
  y << YAML::Key << "largest_gap" << YAML::Value << v.largest_gap;
  y << YAML::Key << "largest_gap_state" << YAML::Value << v.largest_gap_name;
  y << YAML::Key << "mean_gap" << YAML::Value << v.mean_gap;
  y << YAML::Key << "demos_against_demos_gap" << YAML::Value << v.holdout_gap;
  y << YAML::Key << "gap_limit" << YAML::Value << v.gap_limit;
  y << YAML::Key << "episode_length" << YAML::Value << v.learner_length;
  y << YAML::Key << "demo_episode_length" << YAML::Value << v.demo_length;
  y << YAML::Key << "length_ratio" << YAML::Value << v.length_ratio;
  y << YAML::Key << "min_length_ratio" << YAML::Value << v.min_length_ratio;
  y << YAML::Key << "episodes" << YAML::Value << v.learner_episodes;
  y << YAML::Key << "base_travels" << YAML::Value << v.travels;
  if (!v.travel_name.empty()) {
    y << YAML::Key << "travel_state" << YAML::Value << v.travel_name;
    y << YAML::Key << "demo_speed" << YAML::Value << v.demo_speed;
  }
  if (v.travels) {
    y << YAML::Key << "speed" << YAML::Value << v.learner_speed;
    y << YAML::Key << "progress_ratio" << YAML::Value << v.progress_ratio;
    y << YAML::Key << "min_progress_ratio" << YAML::Value << v.min_progress_ratio;
  }
  y << YAML::Key << "gap_columns" << YAML::Value << YAML::Flow
    << std::vector<std::string>{"state", "gap", "mean", "demo_mean", "demo_spread"};
  y << YAML::Key << "largest_gaps" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : v.largest)
    y << YAML::Flow << YAML::BeginSeq << g.name << g.gap << g.learner_mean << g.demo_mean << g.demo_spread
      << YAML::EndSeq;
  y << YAML::EndSeq;
  y << YAML::Key << "units" << YAML::Value
    << "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state "
       "std (spreads); demos against demos: odd demos against even ones";
  y << YAML::EndMap;
}

std::string EvaluationResult::toYaml() const {
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::Comment("treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)");
  y << YAML::BeginMap;
  y << YAML::Key << "task" << YAML::Value << task;
  if (!task_file.empty()) y << YAML::Key << "task_file" << YAML::Value << task_file;
  y << YAML::Key << "ground_truth" << YAML::Value << has_ground_truth;
  if (!has_ground_truth)
    y << YAML::Key << "note" << YAML::Value
      << "the task file gives no ground-truth reward: the returns are 0 and mean nothing; judge by "
         "wasserstein and learned_return_gap";
  y << YAML::Key << "reward_expression" << YAML::Value << reward_expression;
  y << YAML::Key << "reward_parameters" << YAML::Value << reward_parameters;
  y << YAML::Key << "config" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "protocol" << YAML::Value << config.protocol();
  y << YAML::Key << "episodes" << YAML::Value << config.episodes;
  y << YAML::Key << "seeds" << YAML::Value << config.seeds;
  y << YAML::Key << "seed_base" << YAML::Value << config.seed_base;
  y << YAML::Key << "correlation_trajectories" << YAML::Value << config.correlation_trajectories;
  y << YAML::Key << "wasserstein_states" << YAML::Value << config.wasserstein_states;
  y << YAML::Key << "wasserstein_seed" << YAML::Value << config.wasserstein_seed;
  y << YAML::Key << "max_episode_steps" << YAML::Value << config.max_episode_steps;
  y << YAML::Key << "terminate_when_unhealthy" << YAML::Value << config.terminate_when_unhealthy;
  y << YAML::Key << "actions" << YAML::Value << (config.stochastic_actions ? "stochastic" : "deterministic");
  y << YAML::EndMap;
  y << YAML::Key << "learner" << YAML::Value;
  emitPolicy(y, learner);
  if (has_expert_policy) {
    y << YAML::Key << "expert_policy" << YAML::Value;
    emitPolicy(y, expert_policy);
  }
  if (has_expert_demo_returns) {
    y << YAML::Key << "expert_demos" << YAML::Value;
    emitStats(y, expert_demos, false);
  }
  y << YAML::Key << "expert_reference" << YAML::Value << expert_reference;
  y << YAML::Key << "expert_return" << YAML::Value << expert_return;
  y << YAML::Key << "return_ratio" << YAML::Value << return_ratio;
  y << YAML::Key << "learned_return_gap" << YAML::Value << learned_return_gap;
  y << YAML::Key << "correlation" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "pearson" << YAML::Value << pearson;
  if (!pearson_note.empty()) y << YAML::Key << "note" << YAML::Value << pearson_note;
  y << YAML::Key << "pearson_without_learner" << YAML::Value << pearson_without_learner;
  if (!pearson_without_learner_note.empty())
    y << YAML::Key << "note_without_learner" << YAML::Value << pearson_without_learner_note;
  y << YAML::Key << "trajectories" << YAML::Value << static_cast<int>(correlation_samples.size());
  y << YAML::Key << "mix" << YAML::Value << YAML::BeginMap;
  for (const auto& p : correlation_mix) y << YAML::Key << p.source << YAML::Value << p.trajectories;
  y << YAML::EndMap;
  y << YAML::Key << "learned_return" << YAML::Value << learned_return_form;
  y << YAML::Key << "sample_columns" << YAML::Value << YAML::Flow
    << std::vector<std::string>{"source", "ground_truth_return", "learned_return", "length"};
  y << YAML::Key << "samples" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : correlation_samples)
    y << YAML::Flow << YAML::BeginSeq << s.source << s.ground_truth_return << s.learned_return << s.length
      << YAML::EndSeq;
  y << YAML::EndSeq << YAML::EndMap;
  y << YAML::Key << "wasserstein" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "w1" << YAML::Value << wasserstein1;
  y << YAML::Key << "w2" << YAML::Value << wasserstein2;
  y << YAML::Key << "states_per_set" << YAML::Value << wasserstein_states_used;
  y << YAML::Key << "expert_states_available" << YAML::Value << expert_states;
  y << YAML::Key << "learner_states_available" << YAML::Value << learner_states;
  y << YAML::Key << "expert_set" << YAML::Value << "expert demonstration states";
  y << YAML::Key << "learner_set" << YAML::Value << "states of the learner's return-evaluation rollouts";
  y << YAML::Key << "units" << YAML::Value << wasserstein_units;
  y << YAML::Key << "method" << YAML::Value
    << "exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance";
  y << YAML::EndMap;
  y << YAML::Key << "verdict" << YAML::Value;
  emitVerdict(y, verdict);
  if (non_expert_verdict.measured) {
    y << YAML::Key << "non_expert_verdict" << YAML::Value;
    emitVerdict(y, non_expert_verdict);
  }
  if (expert_policy_verdict.measured) {
    y << YAML::Key << "expert_policy_verdict" << YAML::Value;
    emitVerdict(y, expert_policy_verdict);
  }
  y << YAML::Key << "wall_s" << YAML::Value << wall_s;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string EvaluationResult::table() const {
  std::ostringstream os;
  const auto row = [&](const std::string& k, const std::string& v) {
    os << "  " << std::left << std::setw(39) << k << " " << v << "\n";
  };
  const auto pm = [](const ReturnStats& s) { return fmt(s.mean) + " +- " + fmt(s.std); };
  os << "evaluation of " << task << " (" << reward_parameters << " reward parameters)\n";
  if (!has_ground_truth)
    os << "  no ground-truth reward in the task file: there is no return to report (the returns below are 0);\n"
          "  judge by the Wasserstein distance to the demos and the learned-return gap\n";
  os << "  R = " << reward_expression << "\n";
  for (const auto& s : learner.per_seed)
    row("learner return, seed " + std::to_string(s.seed_index),
        pm(s.stats) + "  (" + std::to_string(s.stats.episodes) + " episodes, vx " + fmt(s.stats.mean_x_velocity, 3) +
            ")");
  row("learner return, pooled", pm(learner.pooled) + "  (" + std::to_string(learner.pooled.episodes) +
                                    " episodes, seed means std " + fmt(learner.std_of_seed_means) + ")");
  row("learner mean x-velocity", fmt(learner.pooled.mean_x_velocity, 3) + " m/s");
  row("learner mean episode length", fmt(learner.pooled.mean_length));
  if (has_expert_demo_returns)
    row("expert return (demos)", pm(expert_demos) + "  (" + std::to_string(expert_demos.episodes) + " demos)");
  if (has_expert_policy)
    row("expert return (policy rollouts)",
        pm(expert_policy.pooled) + "  (vx " + fmt(expert_policy.pooled.mean_x_velocity, 3) + ")");
  row("learner / expert (" + expert_reference + ")", fmt(return_ratio, 3));
  row("learned return: expert demos - learner", fmt(learned_return_gap, 4));
  std::string mix;
  for (const auto& p : correlation_mix) mix += (mix.empty() ? "" : ", ") + std::to_string(p.trajectories) + " " + p.source;
  row("Pearson(learned, gt return)", fmt(pearson, 3) + "  over " + std::to_string(correlation_samples.size()) +
                                         " trajectories" + (pearson_note.empty() ? "" : " (" + pearson_note + ")"));
  row("  without the learner's rollouts", fmt(pearson_without_learner, 3) +
                                              (pearson_without_learner_note.empty()
                                                   ? std::string()
                                                   : " (" + pearson_without_learner_note + ")"));
  row("  correlation mix", mix.empty() ? "(none)" : mix);
  row("Wasserstein W1 / W2 (expert-learner)", fmt(wasserstein1, 3) + " / " + fmt(wasserstein2, 3) + "  (" +
                                                  std::to_string(wasserstein_states_used) +
                                                  " states per set, " + wasserstein_label + ")");
  row("reward parameters", std::to_string(reward_parameters));
  row("verdict (no ground truth)", "the learner " + verdict.summary());
  if (non_expert_verdict.measured) row("  the same on the non-expert demos", non_expert_verdict.summary());
  if (expert_policy_verdict.measured) row("  the same on the expert policy", expert_policy_verdict.summary());
  row("wall time", fmt(wall_s) + " s");
  return os.str();
}

}  // namespace treward::learn
