#include "treward/learn/irl.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <yaml-cpp/yaml.h>

#include "treward/core/factored.h"
#include "treward/core/metrics.h"
#include "treward/core/random.h"
#include "treward/core/selection.h"
#include "treward/core/strings.h"
#include "treward/io/config.h"
#include "treward/io/files.h"
#include "treward/io/learner_files.h"
#include "treward/io/package_paths.h"
#include "treward/io/reward_model_file.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_dir.h"
#include "treward/sim/robot.h"

namespace treward::learn {

namespace {
const core::EnumNames<IrlUpdate> kIrlUpdateNames{"IRL update",
                                                 {{"gradient", IrlUpdate::GradientAscent},
                                                  {"adam", IrlUpdate::Adam},
                                                  {"gradient_ascent", IrlUpdate::GradientAscent},
                                                  {"sgd", IrlUpdate::GradientAscent}}};
}  // namespace

const core::EnumNames<KeepRule> kKeepRuleNames{"keep rule", {{"last", KeepRule::Last}, {"verdict", KeepRule::Verdict}}};

const core::EnumNames<core::InductionGap> kInductionGapNames{
    "induction gap",
    {{"expert_std", core::InductionGap::ExpertStd},
     {"pooled_std", core::InductionGap::PooledStd},
     {"trajectory", core::InductionGap::Trajectory},
     {"gain", core::InductionGap::Gain}}};

const core::EnumNames<rl::gemm::Precision> kPrecisionNames{
    "SAC precision",
    {{"fp32", rl::gemm::Precision::Fp32}, {"bf16", rl::gemm::Precision::Bf16}, {"auto", rl::gemm::Precision::Auto}}};

const core::EnumNames<SacRewardNormalization> kSacRewardNormalizationNames{
    "SAC reward normalization",
    {{"none", SacRewardNormalization::None}, {"expert_std", SacRewardNormalization::ExpertStd}}};

namespace {

using Clock = std::chrono::steady_clock;

// The profile keys of RunConfig, in one table: what a profile may set (with its range), what
// settings.yaml and a checkpoint record, and what a resume may change.
const io::config::FieldTable<RunConfig>& irlFields() {
  static const io::config::FieldTable<RunConfig> table = [] {
    using C = RunConfig;
    constexpr double kBig = std::numeric_limits<double>::max();
    constexpr long kSteps = 1000000000000L;  // 1e12 env steps: any real budget
    constexpr auto kAny = io::config::OnResume::any;
    io::config::FieldTable<C> t;
    t.integer<int>("irl.iterations", [](C& c) -> int& { return c.iterations; }, 1, 1000000, kAny)
        .number("irl.learning_rate", [](C& c) -> double& { return c.learning_rate; }, core::above(0.0))
        .number("irl.lr_decay", [](C& c) -> double& { return c.lr_decay; }, core::Interval{0.0, 1.0, /*lo_open=*/true})
        .choice<IrlUpdate>("irl.update", [](C& c) -> IrlUpdate& { return c.update; }, kIrlUpdateNames)
        .number("irl.adam_beta1", [](C& c) -> double& { return c.adam_beta1; }, 0.0, 1.0)
        .number("irl.adam_beta2", [](C& c) -> double& { return c.adam_beta2; }, 0.0, 1.0)
        .number("irl.adam_eps", [](C& c) -> double& { return c.adam_eps; }, 0.0, kBig)
        .number("irl.grad_clip", [](C& c) -> double& { return c.grad_clip; }, 0.0, kBig)
        .integer<int>("irl.rollouts", [](C& c) -> int& { return c.rollouts; }, 1, 100000)
        .flag("irl.deterministic_rollouts", [](C& c) -> bool& { return c.deterministic_rollouts; })
        .integer<int>("irl.check_episodes", [](C& c) -> int& { return c.check_episodes; }, 0, 100000, kAny)
        .choice<KeepRule>("irl.keep", [](C& c) -> KeepRule& { return c.keep; }, kKeepRuleNames, kAny)
        .integer<long>("irl.sac_steps_first", [](C& c) -> long& { return c.sac_steps_first; }, 1, kSteps)
        .integer<long>("irl.sac_steps_per_iteration", [](C& c) -> long& { return c.sac_steps_per_iteration; }, 1,
                       kSteps)
        .flag("irl.fresh_sac_each_iteration", [](C& c) -> bool& { return c.fresh_sac_each_iteration; })
        .flag("irl.gradient_per_state", [](C& c) -> bool& { return c.gradient_per_state; })
        .flag("irl.precondition", [](C& c) -> bool& { return c.precondition; })
        .number("irl.weight_bound", [](C& c) -> double& { return c.weight_bound; }, 0.0, kBig)
        .number("irl.expert_reset_prob", [](C& c) -> double& { return c.expert_reset_prob; }, 0.0, 1.0)
        .integer<int>("irl.sac_reset_every", [](C& c) -> int& { return c.sac_reset_every; }, 0, 1000000)
        .integer<long>("irl.sac_reset_updates", [](C& c) -> long& { return c.sac_reset_updates; }, 0, kSteps)
        .flag("irl.checkpoint_replay_buffer", [](C& c) -> bool& { return c.checkpoint_replay_buffer; })
        .integer<int>("irl.wasserstein_states", [](C& c) -> int& { return c.wasserstein_states; }, 0, 100000000)
        // the selection's, set by runLearning(): recorded, not read, and checked on resume
        // through the selection (mu_e), so not compared as settings
        .recorded("irl.expectation", [](const C& c) { return core::toString(c.expectation.kind); }, kAny)
        .recorded("irl.expectation_gamma", [](const C& c) { return io::config::numberText(c.expectation.gamma); },
                  kAny)
        .seed("irl.seed", [](C& c) -> uint64_t& { return c.seed; })
        .recorded("task", [](const C& c) { return c.train.task; })
        .recorded("learner", [](const C& c) { return learnerKindNames().name(c.learner); })
        .integer<int>("sac.num_envs", [](C& c) -> int& { return c.train.num_envs; }, 1, 1024)
        .integer<int>("sac.env_threads", [](C& c) -> int& { return c.train.env_threads; }, 0, 1024, kAny)
        .integer<long>("sac.learning_starts", [](C& c) -> long& { return c.train.learning_starts; }, 0, kSteps)
        .number("sac.updates_per_transition", [](C& c) -> double& { return c.train.updates_per_transition; }, 0.0,
                1e6)
        .integer<std::size_t>("sac.buffer_capacity", [](C& c) -> std::size_t& { return c.train.buffer_capacity; },
                              1, kSteps, io::config::OnResume::grow)  // a grown buffer keeps every transition
        .flag("sac.terminate_when_unhealthy", [](C& c) -> bool& { return c.train.terminate_when_unhealthy; })
        .flag("sac.absorbing_termination", [](C& c) -> bool& { return c.train.absorbing_termination; })
        .integer<int>("sac.max_episode_steps", [](C& c) -> int& { return c.train.max_episode_steps; }, 1,
                      100000000)
        .integer<int>("sac.batch_size", [](C& c) -> int& { return c.train.sac.batch_size; }, 1, 10000000)
        .number("sac.lr", [](C& c) -> double& { return c.train.sac.lr; }, rl::SacConfig::kLrRange)
        .number("sac.gamma", [](C& c) -> double& { return c.train.sac.gamma; }, rl::SacConfig::kGammaRange)
        .number("sac.tau", [](C& c) -> double& { return c.train.sac.tau; }, rl::SacConfig::kTauRange)
        .integers("sac.hidden", [](C& c) -> std::vector<int>& { return c.train.sac.hidden; }, 1, 65536)
        .integer<int>("sac.threads", [](C& c) -> int& { return c.train.sac.threads; }, 0, 1024, kAny)
        .choice<rl::gemm::Precision>("sac.precision", [](C& c) -> rl::gemm::Precision& { return c.train.sac.precision; },
                                     kPrecisionNames)
        .number("sac.action_penalty", [](C& c) -> double& { return c.train.action_penalty; }, 0.0, kBig)
        .choice<SacRewardNormalization>("sac.reward_normalization",
                                        [](C& c) -> SacRewardNormalization& { return c.sac_reward_normalization; },
                                        kSacRewardNormalizationNames)
        .number("sac.target_entropy", [](C& c) -> double& { return c.train.sac.target_entropy; }, -kBig, kBig)
        .number("sac.init_alpha", [](C& c) -> double& { return c.train.sac.init_alpha; }, rl::SacConfig::kInitAlphaRange)
        .integers("adversarial.hidden", [](C& c) -> std::vector<int>& { return c.adversarial.hidden; }, 1, 65536)
        .number("adversarial.lr", [](C& c) -> double& { return c.adversarial.lr; }, 0.0, kBig)
        .number("adversarial.logit_penalty", [](C& c) -> double& { return c.adversarial.logit_penalty; }, 0.0, kBig)
        .integer<long>("adversarial.update_every", [](C& c) -> long& { return c.adversarial.update_every; }, 1,
                       kSteps)
        .integer<int>("adversarial.updates", [](C& c) -> int& { return c.adversarial.updates; }, 0, 100000000)
        .integer<int>("adversarial.batch_size", [](C& c) -> int& { return c.adversarial.batch_size; }, 1, 10000000)
        .integer<long>("adversarial.learner_window", [](C& c) -> long& { return c.adversarial.learner_window; },
                       1, kSteps)
        .integer<long>("adversarial.warmup", [](C& c) -> long& { return c.adversarial.warmup; }, 0, kSteps)
        .flag("adversarial.airl_log_pi", [](C& c) -> bool& { return c.adversarial.airl_log_pi; })
        .integer<int>("induction.every", [](C& c) -> int& { return c.induction.every; }, 0, 1000000)
        .integer<int>("induction.start", [](C& c) -> int& { return c.induction.start; }, 1, 1000000)
        .integer<int>("induction.per_step", [](C& c) -> int& { return c.induction.per_step; }, 1, 1000)
        .number("induction.min_gap", [](C& c) -> double& { return c.induction.min_gap; }, 0.0, kBig)
        .integer<int>("induction.max_added", [](C& c) -> int& { return c.induction.max_added; }, 0, 1000)
        .integer<int>("induction.max_terms", [](C& c) -> int& { return c.induction.max_terms; }, 1, 10000)
        .choice<core::InductionGap>("induction.gap", [](C& c) -> core::InductionGap& { return c.induction.gap; },
                                    kInductionGapNames)
        .integer<int>("induction.max_degree", [](C& c) -> int& { return c.induction.max_degree; }, 1, 5)
        .number("induction.max_correlation", [](C& c) -> double& { return c.induction.max_correlation; }, 1e-6, 1.0)
        .flag("induction.only_while_failing", [](C& c) -> bool& { return c.induction.only_while_failing; });
    return t;
  }();
  return table;
}

std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }


}  // namespace

std::string iterationSummary(const IterationRecord& r, int iterations) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "iteration %d/%d  |mu_e-mu_a| %.4g  return(gt) %.1f +- %.1f  vx %.2f  W1 %.3g  env steps %ld "
                "(+%ld)  %.0f s  ETA %.0f s",
                r.iteration, iterations, r.grad_norm, r.return_gt_mean, r.return_gt_std, r.x_velocity_mean,
                r.wasserstein, r.env_steps_total, r.env_steps_iteration, r.wall_s_iteration, r.eta_s);
  return buf;
}

double irlLearningRate(const RunConfig& cfg, int iteration) {
  return cfg.learning_rate * std::pow(cfg.lr_decay, iteration - 1);
}

Eigen::VectorXd irlGradient(const Eigen::VectorXd& mu_e, const Eigen::VectorXd& mu_a, const RunConfig& cfg,
                            double expert_mean_length) {
  if (mu_e.size() != mu_a.size())
    throw std::invalid_argument("mu_e has " + std::to_string(mu_e.size()) + " values, mu_a " +
                                std::to_string(mu_a.size()));
  Eigen::VectorXd g = mu_e - mu_a;
  // mean and discounted expectations are per-state averages already; only the sum form scales
  // with the trajectory length.
  if (cfg.gradient_per_state && cfg.expectation.kind == core::ExpectationKind::Sum) g /= expert_mean_length;
  return g;
}

Eigen::VectorXd irlUpdate(const Eigen::VectorXd& theta, const Eigen::VectorXd& grad, const RunConfig& cfg,
                          int iteration, IrlUpdateState& st) {
  const double lr = irlLearningRate(cfg, iteration);
  if (cfg.update == IrlUpdate::GradientAscent) return theta + lr * grad;
  // Adam ascent on the log-likelihood with the gradient clipped element-wise.
  if (st.m.size() != theta.size()) st.m = st.v = Eigen::VectorXd::Zero(theta.size());
  const Eigen::VectorXd gc = grad.cwiseMax(-cfg.grad_clip).cwiseMin(cfg.grad_clip);
  st.m = cfg.adam_beta1 * st.m + (1 - cfg.adam_beta1) * gc;
  st.v = cfg.adam_beta2 * st.v + (1 - cfg.adam_beta2) * gc.cwiseAbs2();
  const double bc1 = 1 - std::pow(cfg.adam_beta1, iteration), bc2 = 1 - std::pow(cfg.adam_beta2, iteration);
  return theta + lr * ((st.m / bc1).array() / ((st.v / bc2).array().sqrt() + cfg.adam_eps)).matrix();
}

Eigen::VectorXd irlScaledUpdate(const Eigen::VectorXd& theta, const Eigen::VectorXd& grad,
                                const Eigen::VectorXd& feature_scale, const RunConfig& cfg, int iteration,
                                IrlUpdateState& state) {
  if (feature_scale.size() == 0) return irlUpdate(theta, grad, cfg, iteration, state);
  if (feature_scale.size() != theta.size())
    throw std::invalid_argument("feature_scale has " + std::to_string(feature_scale.size()) + " values for " +
                                std::to_string(theta.size()) + " weights");
  const Eigen::VectorXd g = cfg.precondition ? Eigen::VectorXd(grad.cwiseQuotient(feature_scale.cwiseAbs2())) : grad;
  Eigen::VectorXd t = irlUpdate(theta, g, cfg, iteration, state);
  if (cfg.weight_bound > 0) {
    const Eigen::VectorXd b = cfg.weight_bound * feature_scale.cwiseInverse();
    t = t.cwiseMax(-b).cwiseMin(b);
  }
  return t;
}

std::vector<std::pair<std::string, std::string>> RunConfig::settings() const { return irlFields().settings(*this); }

std::string RunConfig::resumeConflict(const std::string& key, const std::string& was, const std::string& now) {
  return irlFields().resumeConflict(key, was, now);
}

RunConfig RunConfig::resolvedHere() const {
  RunConfig c = *this;
  c.train.sac.threads = c.train.sac.resolvedThreads();
  c.train.sac.precision = c.train.sac.resolvedPrecision();
  return c;
}

TrainConfig irlTrainDefaults() {
  TrainConfig t;
  t.num_envs = 4;
  t.learning_starts = 5000;
  t.updates_per_transition = 0.5;
  t.buffer_capacity = 400000;
  t.terminate_when_unhealthy = false;
  t.sac.threads = 0;  // auto: both lanes of the update where the process has two CPUs
  return t;
}

namespace {

// One layer's `irl:` and `sac:` sections (where: "irl", "tasks.ant" + ".irl", "task file" ...).
void readLayer(const YAML::Node& irl, const YAML::Node& sac, const YAML::Node& adversarial,
               const YAML::Node& induction, const std::string& where, RunConfig& c) {
  for (const char* key : {"expectation", "expectation_gamma"})
    if (irl && irl.IsMap() && irl[key])
      io::config::fail(where + "irl." + key, "is not a run setting: the IRL uses the selection's expectation (the "
                                             "task file's selection.expectation); remove it");
  YAML::Node adv = adversarial;
  if (adversarial && adversarial.IsMap() && adversarial["kind"]) {
    // The learner's name until 2026-12-25 (deprecated; goes in the next release).
    c.learner = io::config::readEnum(adversarial["kind"], where + "adversarial.kind", learnerKindNames());
    std::fprintf(stderr, "treward: warning: %sadversarial.kind is deprecated: write `learner: %s` at the profile's "
                 "top level (or give treward learn --learner)\n", where.c_str(),
                 learnerKindNames().name(c.learner).c_str());
    adv = YAML::Clone(adversarial);
    adv.remove("kind");
  }
  irlFields().read(irl, "irl", where + "irl", c);
  irlFields().read(sac, "sac", where + "sac", c);
  irlFields().read(adv, "adversarial", where + "adversarial", c);
  irlFields().read(induction, "induction", where + "induction", c);
}

}  // namespace

RunConfig RunConfig::fromYaml(const YAML::Node& profile, const std::string& task, const io::TaskFile* task_file) {
  RunConfig c;
  c.train.task = task;
  if (!profile || !profile.IsMap()) throw std::invalid_argument("profile: expected a mapping");
  io::config::checkKeys(profile, "profile",
                          {"description", "base", "learner", "irl", "sac", "adversarial", "induction", "tasks"});
  if (profile["learner"]) c.learner = io::config::readEnum(profile["learner"], "learner", learnerKindNames());
  readLayer(profile["irl"], profile["sac"], profile["adversarial"], profile["induction"], "", c);
  if (task_file) {
    // The robot's episode length and reset.demos are what the task file says of
    // sac.max_episode_steps and irl.expert_reset_prob (its irl: / sac: sections still win).
    sim::RobotRunDefaults robot;
    try {
      robot = sim::RobotRunDefaults::fromYaml(task_file->robot);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("task file: ") + e.what());
    }
    if (robot.episode_steps) c.train.max_episode_steps = *robot.episode_steps;
    if (robot.reset_demos) c.expert_reset_prob = *robot.reset_demos;
    const YAML::Node& t = task_file->settings;
    readLayer(t["irl"], t["sac"], t["adversarial"], t["induction"], "task file: ", c);
  }
  if (const YAML::Node tasks = profile["tasks"]) {
    io::config::requireMap(tasks, "tasks");
    if (const YAML::Node t = tasks[task]) {
      const std::string where = "tasks." + task + ".";
      io::config::checkKeys(t, "tasks." + task, {"irl", "sac", "adversarial", "induction"});
      readLayer(t["irl"], t["sac"], t["adversarial"], t["induction"], where, c);
    }
  }
  // Single-field ranges are the key table's (irlFields()); only rules across fields here.
  if (c.train.absorbing_termination && !c.train.terminate_when_unhealthy)
    throw std::invalid_argument("sac.absorbing_termination needs sac.terminate_when_unhealthy: true (without "
                                "termination there is no terminal state)");
  core::validateExpectationOptions(c.expectation);
  c.train.seed = c.seed;
  return c;
}

namespace {

// The file a profile's `base:` names, by the one rule (io::findProfile): a path relative to the
// profile's folder, else a name in that folder, then in config/profiles/.
std::string baseProfilePath(const std::string& base, const std::string& from) {
  const std::string dir = from.find('/') == std::string::npos ? "." : from.substr(0, from.rfind('/'));
  try {
    return io::findProfile(base, dir);
  } catch (const std::invalid_argument& e) {
    io::config::fail("base", e.what());
  }
}

}  // namespace

YAML::Node RunConfig::mergedProfile(const std::string& path) {
  // (yaml-cpp nodes share their data on assignment: each file keeps its own node, and the merge
  // works on clones.)
  std::vector<std::string> chain{path};
  std::vector<YAML::Node> files{io::config::loadFile(path)};
  while (files.back().IsMap() && files.back()["base"]) {
    const YAML::Node& cur = files.back();
    const std::string base = io::config::withFile(chain.back(), [&] {
      return baseProfilePath(io::config::readString(cur["base"], "base"), chain.back());
    });
    for (const std::string& seen : chain)
      if (seen == base) throw std::invalid_argument(path + ": base: the profiles extend each other in a cycle");
    chain.push_back(base);
    files.push_back(io::config::loadFile(base));
  }
  YAML::Node merged = YAML::Clone(files.back());
  for (std::size_t i = files.size() - 1; i-- > 0;) merged.reset(io::config::merge(merged, files[i]));
  if (merged.IsMap()) merged.remove("base");
  return merged;
}

RunConfig RunConfig::fromFile(const std::string& path, const std::string& task, const io::TaskFile* task_file) {
  const YAML::Node merged = mergedProfile(path);
  try {
    return fromYaml(merged, task, task_file);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    // errors of the task file's layer name that file, the others the profile
    if (what.rfind("task file: ", 0) == 0 && task_file)
      throw std::invalid_argument(task_file->path + ": " + what.substr(11));
    throw std::invalid_argument(path + ": " + what);
  }
}

// ---- the IRL learner ---------------------------------------------------------------------------

IrlLearner::IrlLearner(RunConfig cfg, IrlInputs inputs, std::string run_dir)
    : Learner(std::move(cfg), std::move(run_dir), std::move(inputs.expert_states), inputs.expert_lengths),
      in_(std::move(inputs)),
      model_(in_.initial) {
  fresh_trainer_each_iteration_ = cfg_.fresh_sac_each_iteration;
  if (in_.mu_e.size() != model_.numTerms())
    throw std::invalid_argument("mu_e has " + std::to_string(in_.mu_e.size()) + " values but the model has " +
                                std::to_string(model_.numTerms()) + " terms");
  if (!in_.mu_e.allFinite()) throw std::invalid_argument("mu_e contains NaN or Inf");
  if (!(in_.expert_mean_length > 0)) throw std::invalid_argument("expert_mean_length must be > 0");
  if (in_.feature_scale.size() != 0 && in_.feature_scale.size() != model_.numTerms())
    throw std::invalid_argument("feature_scale has " + std::to_string(in_.feature_scale.size()) +
                                " values but the model has " + std::to_string(model_.numTerms()) + " terms");
  if (expert_states_.rows() > 0 && expert_states_.cols() != model_.dim())
    throw std::invalid_argument("expert states have dimension " + std::to_string(expert_states_.cols()) +
                                " but the model has " + std::to_string(model_.dim()));
  if (cfg_.expert_reset_prob > 0 && expert_states_.rows() == 0)
    throw std::invalid_argument("irl.expert_reset_prob = " + std::to_string(cfg_.expert_reset_prob) +
                                " needs the expert states: give treward learn --bag (irl_learner: ~bag), "
                                "or set irl.expert_reset_prob: 0");
  if (cfg_.sac_reward_normalization == SacRewardNormalization::ExpertStd && expert_states_.rows() < 2)
    throw std::invalid_argument("sac.reward_normalization: expert_std needs the expert states: give treward learn "
                                "--bag (irl_learner: ~bag), or set sac.reward_normalization: none");
  mu_e_ = in_.mu_e;
  scale_ = in_.feature_scale;
  if (cfg_.induction.enabled()) {
    if (expert_states_.rows() == 0)
      throw std::invalid_argument("induction.every = " + std::to_string(cfg_.induction.every) +
                                  " needs the expert states: give treward learn --bag (irl_learner: ~bag), or set "
                                  "induction.every: 0");
    Eigen::Index total = 0;
    for (Eigen::Index n : in_.expert_lengths) {
      if (n < 1) throw std::invalid_argument("expert_lengths: a trajectory length must be >= 1");
      total += n;
    }
    if (in_.expert_lengths.empty() || total != expert_states_.rows())
      throw std::invalid_argument("induction needs the expert trajectories' lengths (IrlInputs::expert_lengths: " +
                                  std::to_string(in_.expert_lengths.size()) + " lengths summing to " +
                                  std::to_string(total) + " for " + std::to_string(expert_states_.rows()) +
                                  " expert states)");
    Eigen::Index row = 0;
    for (Eigen::Index n : in_.expert_lengths) {
      expert_trajs_.push_back(expert_states_.middleRows(row, n));
      row += n;
    }
  }
  model_.setRevision(0);
  serveRewardModel(&model_);
  wasserstein_scale_ = model_.normalizer().scale();
  term_columns_ = cfg_.induction.enabled();
  newTrainer(cfg_.seed, std::make_shared<core::RewardModel>(model_));
  pushReward();
  prepareRunDirectory();
  // inputs.yaml: what this run learns from (lets a resume check it is the same run).
  io::IrlInputsRecord inputs_file;
  inputs_file.expert_mean_length = in_.expert_mean_length;
  inputs_file.mu_e = toStd(in_.mu_e);
  inputs_file.expectation = core::toString(cfg_.expectation.kind);
  inputs_file.initial_model = &in_.initial;
  io::writeFileAtomic(run_dir_ + "/" + run_files::kInputs, io::irlInputsText(inputs_file));
}

IrlLearner::~IrlLearner() = default;

void IrlLearner::appendTerm(const core::Monomial& m, const InducedTerm& t) {
  std::vector<core::Monomial> mons = model_.monomials();
  mons.push_back(m);
  const Eigen::Index n = model_.numTerms();
  Eigen::VectorXd w(n + 1);
  w << model_.weights(), 0.0;
  const uint32_t revision = model_.revision();
  model_ = core::RewardModel(model_.task(), model_.stateNames(), model_.normalizer(), std::move(mons), w);
  model_.setRevision(revision);
  mu_e_.conservativeResize(n + 1);
  mu_e_[n] = t.mu_e;
  if (scale_.size() == n) {
    scale_.conservativeResize(n + 1);
    scale_[n] = t.scale;
  }
  if (adam_.m.size() == n) {  // Adam moments start at 0 for the new term
    adam_.m.conservativeResizeLike(Eigen::VectorXd::Zero(n + 1));
    adam_.v.conservativeResizeLike(Eigen::VectorXd::Zero(n + 1));
  }
  induced_.push_back(t);
}

std::vector<std::string> IrlLearner::induceTerms(int it, const std::vector<StateTrajectory>& learner,
                                                 const core::Verdict& verdict, const LogFn& log) {
  const InductionConfig& ic = cfg_.induction;
  if (!ic.scheduled(it)) return {};
  if (!ic.due(it, verdict)) {
    if (log) log("iteration " + std::to_string(it) + ": induction: none, the learner does what the demos do");
    return {};
  }
  const int room = std::min({ic.per_step, ic.max_added - static_cast<int>(induced_.size()),
                             ic.max_terms - model_.numTerms()});
  if (room <= 0) return {};
  if (!ranker_)
    ranker_ = std::make_unique<core::GapRanker>(model_.normalizer(), ic.max_degree, expert_trajs_, cfg_.expectation);
  const std::vector<core::CandidateGap> chosen =
      ranker_->choose(learner, model_.monomials(), ic.gap, room, ic.min_gap, ic.max_correlation);
  const char* unit = ic.gap == core::InductionGap::ExpertStd   ? "expert std"
                     : ic.gap == core::InductionGap::PooledStd ? "pooled std"
                     : ic.gap == core::InductionGap::Gain      ? "learner std (gain = gap^2 / 2)"
                                                               : "std of mu_e over the demos";
  std::vector<std::string> added;
  for (const core::CandidateGap& g : chosen) {
    const core::FeatureEvaluator fe({g.term}, model_.dim());
    InducedTerm t;
    t.iteration = it;
    t.term = g.term.expr(model_.stateNames());
    t.gap = g.gap;
    t.expert_mean = g.expert_mean;
    t.learner_mean = g.learner_mean;
    t.expert_std = g.expert_std;
    t.mu_e = core::meanFeatureExpectation(fe, model_.normalizer(), expert_trajs_, cfg_.expectation, 2)[0];
    t.scale = core::termStatistics(fe, model_.normalizer(), expert_trajs_, learner).pooled_std[0];
    appendTerm(g.term, t);
    added.push_back(t.term);
    if (log) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "iteration %d: induction added %s: gap %+.3g %s (expert %.4g, learner %.4g); %d terms",
                    it, t.term.c_str(), t.gap, unit, t.expert_mean, t.learner_mean, model_.numTerms());
      log(buf);
    }
  }
  if (added.empty() && log) {
    const std::vector<core::CandidateGap> gaps = ranker_->rank(learner, model_.monomials(), ic.gap);
    char buf[320];
    if (gaps.empty())
      std::snprintf(buf, sizeof buf, "iteration %d: induction: no candidate left", it);
    else
      std::snprintf(buf, sizeof buf, "iteration %d: induction: no candidate with |gap| >= %.3g %s (largest: %s, %+.3g)",
                    it, ic.min_gap, unit, gaps.front().term.expr(model_.stateNames()).c_str(), gaps.front().gap);
    log(buf);
  }
  return added;
}

void IrlLearner::begin(int it, IterationRecord& rec, const LogFn& log) {
  rec.learning_rate = irlLearningRate(cfg_, it);
  if (cfg_.fresh_sac_each_iteration) {
    newTrainer(core::streams::kFreshAgent.derive(cfg_.seed, static_cast<uint64_t>(it)), std::make_shared<core::RewardModel>(model_));
    pushReward();
  } else {
    pushReward();
    if (cfg_.sac_reset_every > 0 && it > 1 && (it - 1) % cfg_.sac_reset_every == 0) {
      trainer_->resetAgent(core::streams::kAgentReset.derive(cfg_.seed, static_cast<uint64_t>(it)), cfg_.sac_reset_updates);
      if (log)
        log("iteration " + std::to_string(it) + ": fresh SAC agent on the relabelled replay buffer (" +
            std::to_string(cfg_.sac_reset_updates) + " catch-up updates)");
    }
  }
  if (log && cfg_.sac_reward_normalization != SacRewardNormalization::None) {  // fresh or warm-started SAC alike
    char buf[160];
    std::snprintf(buf, sizeof buf, "iteration %d: SAC trains on the learned reward x %.4g (1 / its std on the expert's states)",
                  it, trainer_->rewardScale());
    log(buf);
  }
}

void IrlLearner::update(int it, const std::vector<Rollout>& rolls, IterationRecord& rec, const LogFn& log) {
  // mu_a from the learner's rollouts, exactly as mu_e was computed.
  std::vector<StateTrajectory> states;
  for (const auto& r : rolls) {
    states.push_back(r.states);
    if (cfg_.train.absorbing_termination && r.terminated && r.length < cfg_.train.max_episode_steps) {
      // the terminal state is absorbing: the learner stays in its last state for the rest of
      // the episode, as SAC's targets assume (TrainConfig::absorbing_termination)
      StateTrajectory& st = states.back();
      const Eigen::Index n0 = st.rows();
      st.conservativeResize(cfg_.train.max_episode_steps, Eigen::NoChange);
      for (Eigen::Index t = n0; t < st.rows(); ++t) st.row(t) = st.row(n0 - 1);
    }
  }
  if (cfg_.induction.enabled()) {
    // Feature induction on the rollouts: per-state gaps on the states as visited, the trajectory
    // gap on the states mu_a is computed from; the new terms take this iteration's reward step.
    std::vector<StateTrajectory> visited;
    for (const auto& r : rolls) visited.push_back(r.states);
    rec.induced =
        induceTerms(it, cfg_.induction.gap == core::InductionGap::Trajectory ? states : visited, rec.verdict, log);
  }
  const Eigen::VectorXd mu_a = core::meanFeatureExpectation(model_.features(), model_.normalizer(), states,
                                                            cfg_.expectation, 2);
  rec.mu_a = mu_a;
  const Eigen::VectorXd g = irlGradient(mu_e_, mu_a, cfg_, in_.expert_mean_length);
  rec.grad_norm = g.norm();
  const Eigen::VectorXd theta = irlScaledUpdate(model_.weights(), g, scale_, cfg_, it, adam_);
  model_.setWeights(theta);
  model_.setRevision(static_cast<uint32_t>(it));
  rec.theta = theta;
  rec.terms = model_.numTerms();
  // the trainer's buffer gains the new terms now, so the checkpoint holds them
  if (!rec.induced.empty()) pushReward();
}

std::string IrlLearner::report(const IterationRecord& r) const {
  const std::string verdict = verdictLine(r);
  return iterationSummary(r, cfg_.iterations) + (verdict.empty() ? "" : "\n  " + verdict) + "\n  R = " +
         model_.expression(3) + "\n    = " +
         core::factoredExpression(core::factorReward(model_), model_.stateNames());
}

Learner::Description IrlLearner::describe() const {
  return {model_.expression(3), run_dir_ + "/" + run_files::kReward + " (" + std::to_string(model_.numTerms()) + " terms)"};
}

io::CheckpointFields IrlLearner::save(const IterationRecord& rec, const std::string&, const std::string&) {
  io::saveRewardModelYaml(model_, run_dir_ + "/" + run_files::rewardIter(rec.iteration));
  io::saveRewardModelYaml(model_, run_dir_ + "/" + run_files::kReward);
  // Per-term view of the feature matching (what the gradient is made of). Iterations resumed
  // from a checkpoint have no stored mu_a and are left out.
  std::ostringstream fe;
  fe.precision(10);
  fe << "iteration,quantity";
  for (int k = 0; k < model_.numTerms(); ++k) fe << "," << model_.termExpr(k);
  fe << "\n0,mu_e";
  for (int k = 0; k < mu_e_.size(); ++k) fe << "," << mu_e_[k];
  fe << "\n";
  // Rows of iterations before an induction have fewer terms: the later columns stay empty.
  const auto row = [&](const Eigen::VectorXd& v) {
    for (int k = 0; k < model_.numTerms(); ++k) {
      fe << ",";
      if (k < v.size()) fe << v[k];
    }
    fe << "\n";
  };
  for (const auto& h : history()) {
    if (h.mu_a.size() == 0 || h.mu_a.size() != h.theta.size()) continue;  // resumed: no stored mu_a
    fe << h.iteration << ",mu_a";
    row(h.mu_a);
    fe << h.iteration << ",theta";
    row(h.theta);
  }
  io::writeFileAtomic(run_dir_ + "/" + run_files::kFeatureExpectations, fe.str());
  if (cfg_.induction.enabled()) {
    io::InductionRecord ind;
    ind.gap = kInductionGapNames.name(cfg_.induction.gap);
    ind.selected_terms = in_.initial.numTerms();
    ind.terms = model_.numTerms();
    for (const InducedTerm& t : induced_)
      ind.induced.push_back({t.iteration, t.term, t.gap, t.expert_mean, t.learner_mean, t.expert_std});
    io::writeFileAtomic(run_dir_ + "/" + run_files::kInduction, io::inductionText(ind));
  }
  // The checkpoint: weights, the selection it belongs to, Adam's moments, and the induced
  // terms appended to the selection's, in order, with what a resume needs.
  io::CheckpointFields c;
  c.keys.emplace_back("theta", io::CheckpointValue::ofNumbers(toStd(model_.weights())));
  c.keys.emplace_back("mu_e", io::CheckpointValue::ofNumbers(toStd(in_.mu_e)));
  c.keys.emplace_back("adam_m", io::CheckpointValue::ofNumbers(toStd(adam_.m)));
  c.keys.emplace_back("adam_v", io::CheckpointValue::ofNumbers(toStd(adam_.v)));
  std::vector<std::string> terms;
  for (int k = 0; k < in_.initial.numTerms(); ++k) terms.push_back(in_.initial.termExpr(k));
  c.keys.emplace_back("terms", io::CheckpointValue::ofTexts(std::move(terms)));
  std::vector<io::CheckpointRecord> induced;
  for (const InducedTerm& t : induced_)
    induced.push_back({{{"iteration", static_cast<long>(t.iteration)},
                        {"term", t.term},
                        {"gap", t.gap},
                        {"expert_mean", t.expert_mean},
                        {"learner_mean", t.learner_mean},
                        {"expert_std", t.expert_std},
                        {"mu_e", t.mu_e},
                        {"scale", t.scale}}});
  c.keys.emplace_back("induced", io::CheckpointValue::ofRecords(std::move(induced)));
  c.columns = {"terms"};
  for (const IterationRecord& h : history()) c.rows.push_back({static_cast<double>(h.terms)});
  return c;
}

namespace {

Eigen::VectorXd vectorOf(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The selection check of a checkpoint (its mu_e and terms against @p inputs).
void checkSelection(const io::CheckpointFields& n, const std::string& state, const IrlInputs& inputs) {
  try {
    const Eigen::VectorXd mu_e = vectorOf(n.numbers("mu_e"));
    if (mu_e.size() != inputs.mu_e.size() ||
        (mu_e - inputs.mu_e).cwiseAbs().maxCoeff() > 1e-9 * (1 + inputs.mu_e.cwiseAbs().maxCoeff()))
      throw std::runtime_error(state + ": belongs to another selection (mu_e differs); use a new run directory");
    // Checkpoints record the selection's terms (older ones do not).
    if (n.has("terms")) {
      const auto terms = n.texts("terms");
      const int now_terms = inputs.initial.numTerms();
      for (int k = 0; k < std::max<int>(static_cast<int>(terms.size()), now_terms); ++k) {
        const std::string was = k < static_cast<int>(terms.size()) ? terms[k] : "(none)";
        const std::string now = k < now_terms ? inputs.initial.termExpr(k) : "(none)";
        if (was != now)
          throw std::runtime_error(state + ": belongs to another selection: term " + std::to_string(k + 1) + " is '" +
                                   was + "' in the checkpoint but '" + now + "' now");
      }
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(state + ": unreadable checkpoint: " + e.what());
  }
}

}  // namespace

int checkResume(const std::string& run_dir, const RunConfig& cfg, const IrlInputs* inputs) {
  const std::string state = run_dir + "/" + run_files::kCheckpointState;
  const std::optional<io::CheckpointState> n = readCheckpointState(run_dir);
  const int done = checkCheckpointSettings(n, state, cfg);
  if (inputs && n) checkSelection(n->own, state, *inputs);
  return done;
}

std::vector<std::string> IrlLearner::restore(const io::CheckpointState& st, const std::string&,
                                             const std::string& state, std::vector<IterationRecord>& history) {
  const io::CheckpointFields& n = st.own;
  checkSelection(n, state, in_);  // refuses another selection before anything changes
  // the induced terms, before the weights that include them
  const std::vector<io::CheckpointRecord> ind = n.records("induced");
  if (!ind.empty() && (!induced_.empty() || model_.numTerms() != in_.initial.numTerms()))
    throw std::logic_error("IrlLearner::resume() on a learner that has induced terms");
  for (std::size_t i = 0; i < ind.size(); ++i) {
    const std::string where = "induced[" + std::to_string(i) + "]";
    const io::CheckpointRecord& e = ind[i];
    InducedTerm t;
    const long iteration = e.integer("iteration", where);
    if (iteration < 1 || iteration > std::numeric_limits<int>::max())
      throw std::invalid_argument(where + ".iteration: expects an integer >= 1, got " + std::to_string(iteration));
    t.iteration = static_cast<int>(iteration);
    t.term = e.text("term", where);
    t.gap = e.number("gap", where);
    t.expert_mean = e.number("expert_mean", where);
    t.learner_mean = e.number("learner_mean", where);
    t.expert_std = e.number("expert_std", where);
    t.mu_e = e.number("mu_e", where);
    t.scale = e.number("scale", where);
    core::Monomial m;
    try {
      m = core::parseMonomial(t.term, model_.stateNames());
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(where + ".term: " + err.what());
    }
    appendTerm(m, t);
  }
  try {
    model_.setWeights(vectorOf(n.numbers("theta")));
    adam_.m = vectorOf(n.numbers("adam_m"));
    adam_.v = vectorOf(n.numbers("adam_v"));
  } catch (const std::invalid_argument& e) {  // a missing or malformed list
    throw std::runtime_error(state + ": " + e.what());
  }
  model_.setRevision(static_cast<uint32_t>(st.completed_iterations));
  for (std::size_t r = 0; r < history.size(); ++r) {
    IterationRecord& rec = history[r];
    const std::optional<double> terms = st.value(r, "terms");
    rec.terms = terms ? static_cast<int>(*terms) : in_.initial.numTerms();
    for (const InducedTerm& it : induced_)
      if (it.iteration == rec.iteration) rec.induced.push_back(it.term);
  }
  return {};
}

}  // namespace treward::learn
