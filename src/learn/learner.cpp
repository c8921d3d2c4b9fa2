#include "treward/learn/learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "treward/core/metrics.h"
#include "treward/core/random.h"
#include "treward/core/strings.h"
#include "treward/io/files.h"
#include "treward/io/learner_files.h"
#include "treward/io/reward_model_file.h"
#include "treward/learn/run_dir.h"

namespace treward::learn {

namespace {

std::string iterTag(int i) {
  std::ostringstream os;
  os << std::setw(3) << std::setfill('0') << i;
  return os.str();
}

// The kept iteration's files in the checkpoint folder (KeepRule::Verdict).
std::string keptPolicyFile(int it) { return "kept_policy_" + iterTag(it) + ".bin"; }
std::string keptRewardFile(int it) { return "kept_reward_" + iterTag(it) + ".yaml"; }

// min(length ratio, distance ratio): how near a check that does not pass came to passing.
double passingScore(const core::Verdict& v) {
  double s = std::isfinite(v.length_ratio) ? v.length_ratio : -1.0;
  if (v.travels) s = std::min(s, std::isfinite(v.progress_ratio) ? v.progress_ratio : -1.0);
  return s;
}

// The checkpoint's history columns every learner kind has, in order.
const std::vector<std::string>& commonColumns() {
  static const std::vector<std::string> c = {"iteration",        "learning_rate",       "grad_norm",
                                             "return_gt_mean",   "return_gt_std",       "x_velocity_mean",
                                             "env_steps_iteration", "env_steps_total", "wall_s_iteration",
                                             "wall_s_total",     "wasserstein",
                                             "verdict_matches",  "verdict_largest_gap", "verdict_gap_index",
                                             "verdict_length_ratio", "verdict_progress_ratio",
                                             "check_matches",    "check_length_ratio",  "check_progress_ratio",
                                             "check_wasserstein", "check_return_gt",    "kept"};
  return c;
}

// Columns a checkpoint of an earlier treward may lack (their values are then not measured).
bool optionalColumn(const std::string& c) {
  return c == "wasserstein" || c == "kept" || c.rfind("verdict_", 0) == 0 || c.rfind("check_", 0) == 0;
}

std::vector<double> commonValues(const IterationRecord& h) {
  const core::Verdict& v = h.verdict;
  const PolicyCheck& c = h.check;
  const double nan = std::nan("");
  return {static_cast<double>(h.iteration), h.learning_rate, h.grad_norm, h.return_gt_mean, h.return_gt_std,
          h.x_velocity_mean, static_cast<double>(h.env_steps_iteration), static_cast<double>(h.env_steps_total),
          h.wall_s_iteration, h.wall_s_total, h.wasserstein,
          v.measured ? (v.matches ? 1.0 : 0.0) : nan, v.measured ? v.largest_gap : nan,
          v.measured ? static_cast<double>(v.largest_gap_index) : nan, v.measured ? v.length_ratio : nan,
          v.measured && v.travels ? v.progress_ratio : nan,
          c.measured ? (c.verdict.matches ? 1.0 : 0.0) : nan, c.measured ? c.verdict.length_ratio : nan,
          c.measured && c.verdict.travels ? c.verdict.progress_ratio : nan, c.measured ? c.wasserstein : nan,
          c.measured ? c.return_gt : nan, static_cast<double>(h.kept)};
}

}  // namespace

// ---- free functions of every learner ---------------------------------------------------------

std::string metricsCsv(const std::vector<IterationRecord>& history, bool with_terms) {
  std::ostringstream os;
  os << "iteration,learning_rate,grad_norm,return_gt_mean,return_gt_std,x_velocity_mean,"
        "env_steps_iteration,env_steps_total,wall_s_iteration,wall_s_total,wasserstein,"
        "verdict,largest_gap,largest_gap_state,length_ratio,progress_ratio"
     << (with_terms ? ",terms,induced" : "") << ",check_verdict,check_length_ratio,check_progress_ratio,"
        "check_wasserstein,check_return_gt,kept\n";
  const auto num = [](double v) { return std::isfinite(v) ? std::to_string(v) : std::string("nan"); };
  os.precision(10);
  for (const auto& h : history) {
    os << h.iteration << "," << h.learning_rate << "," << h.grad_norm << "," << h.return_gt_mean << ","
       << h.return_gt_std << "," << h.x_velocity_mean << "," << h.env_steps_iteration << ","
       << h.env_steps_total << "," << h.wall_s_iteration << "," << h.wall_s_total << ","
       << num(h.wasserstein) << "," << h.verdict.word() << "," << num(h.verdict.largest_gap) << ","
       << h.verdict.largest_gap_name << "," << num(h.verdict.length_ratio) << ","
       << num(h.verdict.travels ? h.verdict.progress_ratio : std::nan(""));
    if (with_terms) {
      os << "," << h.terms << ",";
      for (std::size_t i = 0; i < h.induced.size(); ++i) os << (i ? " " : "") << h.induced[i];
    }
    const PolicyCheck& c = h.check;
    os << "," << (c.measured ? c.verdict.word() : std::string("not_measured")) << "," << num(c.verdict.length_ratio)
       << "," << num(c.verdict.travels ? c.verdict.progress_ratio : std::nan("")) << "," << num(c.wasserstein) << ","
       << num(c.return_gt) << "," << h.kept << "\n";
  }
  return os.str();
}

std::string verdictLine(const IterationRecord& r) {
  return r.verdict.measured ? "verdict: the learner " + r.verdict.summary() : std::string();
}

bool keepInstead(const PolicyCheck& candidate, const PolicyCheck& kept) {
  if (!candidate.measured || !candidate.verdict.measured) return false;
  if (!kept.measured || !kept.verdict.measured) return true;
  if (candidate.verdict.matches != kept.verdict.matches) return candidate.verdict.matches;
  if (candidate.verdict.matches) {
    const double inf = std::numeric_limits<double>::infinity();
    const double a = std::isfinite(candidate.wasserstein) ? candidate.wasserstein : inf;
    const double b = std::isfinite(kept.wasserstein) ? kept.wasserstein : inf;
    return a <= b;
  }
  return passingScore(candidate.verdict) >= passingScore(kept.verdict);
}

void summariseRollouts(const std::vector<Rollout>& rolls, const RowMatrixXd& expert_states, int wasserstein_states,
                       const Eigen::VectorXd& scale, uint64_t seed, IterationRecord& rec) {
  const double n = static_cast<double>(rolls.size());
  rec.return_gt_mean = rec.return_gt_std = rec.x_velocity_mean = 0;
  for (const auto& r : rolls) {
    rec.return_gt_mean += r.return_gt / n;
    rec.x_velocity_mean += r.mean_x_velocity / n;
  }
  for (const auto& r : rolls) rec.return_gt_std += (r.return_gt - rec.return_gt_mean) * (r.return_gt - rec.return_gt_mean) / n;
  rec.return_gt_std = std::sqrt(rec.return_gt_std);
  if (wasserstein_states > 0 && expert_states.rows() > 0 && !rolls.empty()) {
    std::vector<StateTrajectory> visited;
    for (const auto& r : rolls) visited.push_back(r.states);
    core::WassersteinOptions wo;
    wo.n = wasserstein_states;
    wo.seed = seed;
    wo.scale = scale;
    rec.wasserstein = core::wassersteinSubsampled(expert_states, stackTrajectories(visited), wo).distance;
  }
}

void writeRunSettings(const std::string& run_dir, const RunConfig& cfg) {
  io::writeFileAtomic(run_dir + "/" + run_files::kSettings, io::runSettingsText(cfg.settings()));
}

double sacRewardScale(const core::RewardModel& model, SacRewardNormalization how,
                      const Eigen::Ref<const RowMatrixXd>& expert_states) {
  if (how == SacRewardNormalization::None) return 1.0;
  const Eigen::VectorXd r = model.evaluateBatch(expert_states);
  if (r.size() < 2) return 1.0;
  const double mean = r.mean();
  const double sd = std::sqrt((r.array() - mean).square().sum() / static_cast<double>(r.size() - 1));
  // A reward that is constant on the expert's states (the first, untrained one can be) has no
  // spread to divide by: SAC then trains on it as it is.
  return sd > 1e-12 && std::isfinite(sd) ? 1.0 / sd : 1.0;
}

std::unique_ptr<sim::VecEnv> makeRolloutEnv(const RunConfig& cfg) {
  sim::EnvOptions topts;
  topts.terminate_when_unhealthy = cfg.train.terminate_when_unhealthy;
  topts.max_episode_steps = cfg.train.max_episode_steps;
  return std::make_unique<sim::VecEnv>(cfg.train.task, std::min(cfg.rollouts, 4), topts, 1);
}

std::optional<io::CheckpointState> readCheckpointState(const std::string& run_dir) {
  return io::readCheckpointStateFile(run_dir + "/" + run_files::kCheckpointState);
}

int checkCheckpointSettings(const std::optional<io::CheckpointState>& s, const std::string& state,
                            const RunConfig& given) {
  if (!s) return 0;
  const RunConfig cfg = given.resolvedHere();  // the checkpoint recorded resolved values
  const std::string kind = learnerKindNames().name(cfg.learner);
  if (!s->kind.empty() && s->kind != kind)
    throw std::runtime_error(state + ": the checkpoint is of a " + s->kind + " run, this run is " + kind +
                             "; resume with --mode " + s->kind + ", or start a new run");
  if (s->has_config) {
    // A key an older checkpoint did not record was then at its default value.
    const auto defaults = RunConfig{}.settings();
    for (const auto& [key, value] : cfg.settings()) {
      std::string was_s = "(not recorded)";
      bool recorded = false;
      for (const auto& [ck, cv] : s->config)
        if (ck == key) {
          was_s = cv;
          recorded = true;
        }
      if (!recorded)
        for (const auto& [dk, dv] : defaults)
          if (dk == key) was_s = dv;
      if (!recorded && key == "learner" && !s->kind.empty()) was_s = s->kind;  // recorded as adversarial.kind until 2026-12-25
      const std::string conflict = RunConfig::resumeConflict(key, was_s, value);
      if (!conflict.empty())
        throw std::runtime_error(state + ": the checkpoint was made with " + key + " = " + was_s +
                                 " but this run has " + key + " = " + value + "; " + conflict);
    }
  }
  return s->completed_iterations;
}

// ---- the loop ---------------------------------------------------------------------------------

Learner::Learner(RunConfig cfg, std::string run_dir, RowMatrixXd expert_states,
                 std::vector<Eigen::Index> expert_lengths)
    : cfg_(cfg.resolvedHere()),
      run_dir_(std::move(run_dir)),
      expert_states_(std::move(expert_states)),
      expert_lengths_(std::move(expert_lengths)) {
  // sac.threads 0 and sac.precision auto are what this machine gives, recorded as such in
  // settings.yaml (a resume on a machine that resolves the precision otherwise is refused)
}

Learner::~Learner() = default;

void Learner::prepareRunDirectory() {
  io::makeDirectories(run_dir_ + "/" + run_files::kCheckpoint);
  rollout_env_ = makeRolloutEnv(cfg_);
  if (expert_states_.rows() > 0) {
    Eigen::Index total = 0;
    for (Eigen::Index n : expert_lengths_) total += n;
    if (total != expert_states_.rows()) expert_lengths_.clear();  // lengths unknown: one trajectory
    core::VerdictOptions vo;
    vo.travel_states = rollout_env_->env(0).baseTravelStates();
    demo_ref_ = core::DemoReference(expert_states_, expert_lengths_, rollout_env_->env(0).stateNames(), vo);
  }
  writeRunSettings(run_dir_, cfg_);
  // A robot from the parameter server: the run keeps its URDF (evaluate and resume read it).
  const sim::RobotSpec& robot = rollout_env_->env(0).spec();
  if (!robot.description_param.empty()) {
    std::ifstream f(robot.model_path);
    std::stringstream text;
    text << f.rdbuf();
    io::writeFileAtomic(run_dir_ + "/" + run_files::kRobotDescription, text.str());
  }
}

void Learner::setStopFlag(const std::atomic<bool>* stop) {
  stop_ = stop;
  if (trainer_) trainer_->setStopFlag(stop);
}

void Learner::checkStop() const {
  if (stop_ && stop_->load(std::memory_order_relaxed))
    throw TrainingStopped(learnerKindNames().name(kind()) + " learning stopped");
}

void Learner::newTrainer(uint64_t seed, std::shared_ptr<const core::RewardModel> reward) {
  TrainConfig t = cfg_.train;
  t.seed = seed;
  trainer_ = std::make_unique<SacTrainer>(t, std::move(reward));
  trainer_->setStopFlag(stop_);
  if (cfg_.expert_reset_prob > 0) trainer_->setResetStates(expert_states_, cfg_.expert_reset_prob);
}

void Learner::pushReward() {
  if (!reward_model_) return;
  const double scale = sacRewardScale(*reward_model_, cfg_.sac_reward_normalization, expert_states_);
  if (trainer_->rewardTerms() != reward_model_->numTerms())
    trainer_->setRewardModel(std::make_shared<core::RewardModel>(*reward_model_), scale);  // induced terms
  else
    trainer_->setRewardWeights(reward_model_->weights(), scale);
}

void Learner::train(int it, long steps, const LogFn& log) {
  const long before = trainer_->envSteps();
  trainer_->train(steps, [&](const TrainProgress& p) {
    if (!log) return;
    char buf[256];
    std::snprintf(buf, sizeof buf, "iteration %d: SAC %ld/%ld steps, return(gt) %.1f, updates/s %.0f", it,
                  p.env_steps - before, steps, p.recent_return_gt, p.updates_per_s);
    log(buf);
  }, 20.0);
}

IterationRecord Learner::runIteration(const LogFn& log) {
  checkStop();
  if (finished()) throw std::logic_error(learnerKindNames().name(kind()) + " learning already finished");
  const auto t0 = std::chrono::steady_clock::now();
  const int it = iteration_ + 1;
  IterationRecord rec;
  rec.iteration = it;
  begin(it, rec, log);
  if (reward_model_ && cfg_.keep == KeepRule::Verdict) trained_on_ = *reward_model_;  // what SAC trains on now
  const double t_begin = core::secondsSince(t0);
  // a warm-started SAC's first iteration warms up; a fresh SAC per iteration gets the same steps each time
  const long steps = iteration_ == 0 && !fresh_trainer_each_iteration_ ? cfg_.sac_steps_first : cfg_.sac_steps_per_iteration;
  const long before = trainer_->envSteps();
  const TrainTiming timing_before = trainer_->timing();
  train(it, steps, log);
  rec.env_steps_iteration = trainer_->envSteps() - before;
  rec.wall_s_updates = trainer_->timing().updates_s - timing_before.updates_s;
  rec.wall_s_env = trainer_->timing().env_s - timing_before.env_s;
  rec.updates_iteration = trainer_->timing().updates - timing_before.updates;
  checkStop();
  const auto t_rollouts = std::chrono::steady_clock::now();

  // The learner's rollouts: its ground-truth return, and what the reward update compares.
  const auto rolls = collectRollouts(*rollout_env_, policy(cfg_.deterministic_rollouts), cfg_.rollouts,
                                     core::streams::kIrlRollouts.derive(0, static_cast<uint64_t>(it)));
  summariseRollouts(rolls, expert_states_, cfg_.wasserstein_states, wasserstein_scale_,
                    core::streams::kIrlWasserstein.derive(cfg_.seed, static_cast<uint64_t>(it)), rec);
  if (demo_ref_.valid()) {
    std::vector<const StateTrajectory*> visited;
    for (const auto& r : rolls) visited.push_back(&r.states);
    rec.verdict = demo_ref_.judge(visited, cfg_.train.max_episode_steps);
  }
  checkPolicy(it, rec);
  keep(it, rec);
  rec.wall_s_rollouts = core::secondsSince(t_rollouts);
  const auto t_end = std::chrono::steady_clock::now();
  update(it, rolls, rec, log);
  rec.wall_s_learner = t_begin + core::secondsSince(t_end);
  iteration_ = it;
  rec.wall_s_iteration = core::secondsSince(t0);
  wall_total_ += rec.wall_s_iteration;
  rec.wall_s_total = wall_total_;
  if (fresh_trainer_each_iteration_) {
    rec.env_steps_total = rec.env_steps_iteration;
    for (const auto& h : history_) rec.env_steps_total += h.env_steps_iteration;
  } else {
    rec.env_steps_total = trainer_->envSteps();
  }
  rec.eta_s = wall_total_ / it * (cfg_.iterations - it);
  history_.push_back(rec);
  writeCheckpoint(writeOutputs(rec));
  if (finished()) publishKept(/*trainer_is_last=*/true);
  return rec;
}

BatchPolicy Learner::policy(bool deterministic) {
  return [this, deterministic](const Eigen::Ref<const RowMatrixXd>& o, RowMatrixXd& a) {
    const Eigen::Index n = o.rows();
    RowMatrixXf of = o.cast<float>(), af(n, trainer_->actDim());
    trainer_->sac().act(of.data(), static_cast<int>(n), af.data(), deterministic);
    a = af.cast<double>();
  };
}

void Learner::checkPolicy(int it, IterationRecord& rec) {
  if (cfg_.check_episodes <= 0 || !demo_ref_.valid()) return;
  const auto rolls = collectRollouts(*rollout_env_, policy(/*deterministic=*/true), cfg_.check_episodes,
                                     core::streams::kIrlCheck.derive(0, static_cast<uint64_t>(it)));
  IterationRecord summary;
  summariseRollouts(rolls, expert_states_, cfg_.wasserstein_states, wasserstein_scale_,
                    core::streams::kIrlWasserstein.derive(cfg_.seed, static_cast<uint64_t>(it)), summary);
  std::vector<const StateTrajectory*> visited;
  for (const auto& r : rolls) visited.push_back(&r.states);
  rec.check.measured = true;
  rec.check.verdict = demo_ref_.judge(visited, cfg_.train.max_episode_steps);
  rec.check.wasserstein = summary.wasserstein;
  rec.check.return_gt = summary.return_gt_mean;
}

void Learner::keep(int it, IterationRecord& rec) {
  // a transparent reward's run keeps (the baselines leave their last iteration)
  if (cfg_.keep == KeepRule::Verdict && reward_model_ && keepInstead(rec.check, kept_check_)) {
    const std::string dir = run_dir_ + "/" + run_files::kCheckpoint + "/";
    trainer_->sac().savePolicy(dir + keptPolicyFile(it));
    kept_reward_.reset();
    if (trained_on_) {
      io::saveRewardModelYaml(*trained_on_, dir + keptRewardFile(it));
      kept_reward_ = trained_on_;
    }
    kept_ = it;
    kept_check_ = rec.check;
  }
  rec.kept = kept_;
}

const core::RewardModel* Learner::resultRewardModel() const {
  if (finished() && kept_ > 0 && kept_reward_) return &*kept_reward_;
  return reward_model_;
}

core::Verdict Learner::resultVerdict() const {
  if (finished() && kept_ > 0) return kept_check_.verdict;
  return history_.empty() ? core::Verdict{} : history_.back().verdict;
}

std::string Learner::resultFiles() const {
  if (!finished() || kept_ <= 0) return describe().result_files;
  return run_dir_ + "/" + run_files::kReward + " (" + std::to_string(kept_reward_ ? kept_reward_->numTerms() : 0) +
         " terms) and " + run_files::kPolicy + ": iteration " + std::to_string(kept_) + " of " +
         std::to_string(iteration_) + ", kept by its policy check (" + run_files::kKept + ")";
}

void Learner::publishKept(bool trainer_is_last) {
  if (kept_ <= 0 || !finished()) return;
  const std::string dir = run_dir_ + "/" + run_files::kCheckpoint + "/";
  io::KeptRecord k;
  k.kept_iteration = kept_;
  k.iterations = iteration_;
  k.rule = "verdict: of the iterations whose policy check does what the demos do, the nearest to their states "
           "(W1); when none does, the closest to passing";
  k.episodes = cfg_.check_episodes;
  k.does = kept_check_.verdict.matches;
  k.verdict = kept_check_.verdict.summary();
  k.length_ratio = kept_check_.verdict.length_ratio;
  k.progress_ratio = kept_check_.verdict.travels ? kept_check_.verdict.progress_ratio : std::nan("");
  k.wasserstein = kept_check_.wasserstein;
  k.policy = run_files::kPolicy;
  // the trainer holds the last policy after an iteration and after a warm-started resume; a
  // resumed run of a fresh SAC per iteration left policy_last.bin when it finished
  const std::string last = run_dir_ + "/" + run_files::kPolicyLast;
  if (trainer_is_last) trainer_->sac().savePolicy(last);
  k.last_policy = io::fileExists(last) ? run_files::kPolicyLast : "";
  io::writeFileAtomic(run_dir_ + "/" + run_files::kPolicy, io::readFile(dir + keptPolicyFile(kept_)));
  if (kept_reward_) {
    io::saveRewardModelYaml(*kept_reward_, run_dir_ + "/" + run_files::kReward);
    k.reward = run_files::kReward;
    k.last_reward = run_files::rewardIter(iteration_);
  }
  io::writeFileAtomic(run_dir_ + "/" + run_files::kKept, io::keptText(k));
}

io::CheckpointFields Learner::writeOutputs(const IterationRecord& rec) {
  trainer_->sac().savePolicy(run_dir_ + "/" + run_files::kPolicy);
  if (!finished()) std::remove((run_dir_ + "/" + run_files::kKept).c_str());  // a finished run extended
  io::writeFileAtomic(run_dir_ + "/" + run_files::kMetrics, metricsCsv(history_, term_columns_));
  // the kind's files of the run directory, and its checkpoint files
  io::CheckpointFields own = save(rec, run_dir_ + "/" + run_files::kCheckpoint, iterTag(iteration_));
  // progress.yaml: the last iteration for scripts (scripts/sweep_worker.py), not a log line
  io::ProgressRecord p;
  p.learner = learnerKindNames().name(kind());
  p.iteration = rec.iteration;
  p.iterations = cfg_.iterations;
  p.return_gt_mean = rec.return_gt_mean;
  p.return_gt_std = rec.return_gt_std;
  p.x_velocity_mean = rec.x_velocity_mean;
  p.wasserstein = rec.wasserstein;
  p.env_steps_total = rec.env_steps_total;
  p.wall_s_total = rec.wall_s_total;
  p.eta_s = rec.eta_s;
  io::writeFileAtomic(run_dir_ + "/" + run_files::kProgress, io::progressText(p));
  return own;
}

void Learner::writeCheckpoint(io::CheckpointFields own) {
  const std::string dir = run_dir_ + "/" + run_files::kCheckpoint;
  const std::string tag = iterTag(iteration_);
  io::CheckpointState st;
  st.own = std::move(own);
  if (kept_ > 0) {  // the kept iteration's files (the last history row's `kept` names them)
    st.own.files.push_back(keptPolicyFile(kept_));
    if (kept_reward_) st.own.files.push_back(keptRewardFile(kept_));
  }
  st.completed_iterations = iteration_;
  st.kind = learnerKindNames().name(kind());
  st.trainer = "trainer_" + tag;
  trainer_->saveCheckpoint(dir + "/" + st.trainer, cfg_.checkpoint_replay_buffer);
  st.with_buffer = cfg_.checkpoint_replay_buffer;
  st.wall_s_total = wall_total_;
  st.config = cfg_.settings();
  st.history_columns = commonColumns();
  for (const std::string& c : st.own.columns) st.history_columns.push_back(c);
  for (std::size_t i = 0; i < history_.size(); ++i) {
    std::vector<double> v = commonValues(history_[i]);
    if (i < st.own.rows.size())
      for (double x : st.own.rows[i]) v.push_back(x);
    st.history.push_back(std::move(v));
  }
  io::writeFileAtomic(dir + "/state.yaml", io::checkpointStateText(st));
  // Remove the previous checkpoint's files that the new state no longer names.
  trainer_->removeUnlistedBufferFiles();
  if (!checkpoint_trainer_.empty() && checkpoint_trainer_ != st.trainer) {
    const std::string old = dir + "/" + checkpoint_trainer_;
    std::remove(old.c_str());
    std::remove((old + ".sac").c_str());
  }
  for (const std::string& f : checkpoint_files_)
    if (std::find(st.own.files.begin(), st.own.files.end(), f) == st.own.files.end()) std::remove((dir + "/" + f).c_str());
  checkpoint_trainer_ = st.trainer;
  checkpoint_files_ = st.own.files;
}

int Learner::resume() {
  const std::string dir = run_dir_ + "/" + run_files::kCheckpoint;
  const std::string state = dir + "/state.yaml";
  std::optional<io::CheckpointState> read = readCheckpointState(run_dir_);  // read once, checked, then loaded
  checkCheckpointSettings(read, state, cfg_);  // throws for another kind or configuration
  if (!read) return 0;  // nothing to resume
  io::CheckpointState& st = *read;
  try {
    const int done = st.completed_iterations;
    if (!st.has_history_columns)
      throw std::runtime_error(state + ": a checkpoint without history_columns (written by a treward before "
                               "2026-12-23) cannot be resumed; start the run again with --overwrite, or in a "
                               "new directory");
    const std::vector<std::string>& columns = st.history_columns;
    for (const std::string& c : commonColumns())
      if (!optionalColumn(c) && std::find(columns.begin(), columns.end(), c) == columns.end())
        throw std::invalid_argument("history_columns: no column '" + c + "'");
    std::vector<std::map<std::string, double>> rows;
    for (std::size_t r = 0; r < st.history.size(); ++r) {
      const std::string where = "history[" + std::to_string(r) + "]";
      if (st.history[r].size() != columns.size())
        throw std::invalid_argument(where + ": expected " + std::to_string(columns.size()) + " values (history_columns)");
      std::map<std::string, double> row;
      for (std::size_t c = 0; c < columns.size(); ++c) row[columns[c]] = st.history[r][c];
      rows.push_back(std::move(row));
    }
    if (static_cast<int>(rows.size()) != done)
      throw std::runtime_error(state + ": " + std::to_string(rows.size()) + " history rows for " +
                               std::to_string(done) + " completed iterations");
    if (!st.wall_s_total) throw std::invalid_argument("wall_s_total: missing");
    const double wall = *st.wall_s_total;
    std::vector<IterationRecord> resumed;
    for (auto& row : rows) {
      IterationRecord rec;
      rec.iteration = static_cast<int>(row["iteration"]);
      rec.learning_rate = row["learning_rate"];
      rec.grad_norm = row["grad_norm"];
      rec.return_gt_mean = row["return_gt_mean"];
      rec.return_gt_std = row["return_gt_std"];
      rec.x_velocity_mean = row["x_velocity_mean"];
      rec.env_steps_iteration = static_cast<long>(row["env_steps_iteration"]);
      rec.env_steps_total = static_cast<long>(row["env_steps_total"]);
      rec.wall_s_iteration = row["wall_s_iteration"];
      rec.wall_s_total = row["wall_s_total"];
      rec.wasserstein = row.count("wasserstein") ? row["wasserstein"] : std::nan("");
      if (row.count("verdict_matches") && std::isfinite(row["verdict_matches"])) {
        core::Verdict& v = rec.verdict;
        v.measured = true;
        v.matches = row["verdict_matches"] > 0.5;
        v.largest_gap = row["verdict_largest_gap"];
        v.length_ratio = row["verdict_length_ratio"];
        if (row.count("verdict_progress_ratio") && std::isfinite(row["verdict_progress_ratio"])) {
          v.travels = true;
          v.progress_ratio = row["verdict_progress_ratio"];
        }
        const double gi = row["verdict_gap_index"];
        v.largest_gap_index = std::isfinite(gi) ? static_cast<int>(gi) : -1;
        if (v.largest_gap_index >= 0 && v.largest_gap_index < static_cast<int>(demo_ref_.names().size()))
          v.largest_gap_name = demo_ref_.names()[static_cast<std::size_t>(v.largest_gap_index)];
      }
      if (row.count("check_matches") && std::isfinite(row["check_matches"])) {
        PolicyCheck& c = rec.check;
        c.measured = c.verdict.measured = true;
        c.verdict.matches = row["check_matches"] > 0.5;
        c.verdict.length_ratio = row["check_length_ratio"];
        if (row.count("check_progress_ratio") && std::isfinite(row["check_progress_ratio"])) {
          c.verdict.travels = true;
          c.verdict.progress_ratio = row["check_progress_ratio"];
        }
        c.wasserstein = row.count("check_wasserstein") ? row["check_wasserstein"] : std::nan("");
        c.return_gt = row.count("check_return_gt") ? row["check_return_gt"] : std::nan("");
      }
      if (row.count("kept") && std::isfinite(row["kept"])) rec.kept = static_cast<int>(row["kept"]);
      resumed.push_back(rec);
    }
    std::vector<std::string> files = restore(st, dir, state, resumed);
    history_ = std::move(resumed);
    wall_total_ = wall;
    iteration_ = done;
    if (st.trainer.empty()) throw std::invalid_argument("trainer: missing");
    if (!st.with_buffer) throw std::invalid_argument("with_buffer: missing");
    if (!fresh_trainer_each_iteration_) {
      if (reward_model_) newTrainer(cfg_.seed, std::make_shared<core::RewardModel>(*reward_model_));
      trainer_->loadCheckpoint(dir + "/" + st.trainer, *st.with_buffer);
      if (reward_model_) pushReward();
    }
    checkpoint_trainer_ = st.trainer;
    // the kept iteration (the last row's `kept`): its check, and its files named by the checkpoint
    kept_ = cfg_.keep == KeepRule::Verdict && !history_.empty() ? history_.back().kept : 0;
    if (kept_ < 0 || kept_ > done) throw std::invalid_argument("history: kept iteration " + std::to_string(kept_) +
                                                               " outside 0.." + std::to_string(done));
    kept_check_ = kept_ > 0 ? history_[static_cast<std::size_t>(kept_ - 1)].check : PolicyCheck{};
    kept_reward_.reset();
    if (kept_ > 0) {
      const std::string policy = dir + "/" + keptPolicyFile(kept_);
      if (!io::fileExists(policy)) throw std::invalid_argument("the kept iteration's policy " + policy + " is missing");
      files.push_back(keptPolicyFile(kept_));
      if (reward_model_) {
        kept_reward_ = io::loadRewardModelYaml(dir + "/" + keptRewardFile(kept_));
        files.push_back(keptRewardFile(kept_));
      }
    }
    checkpoint_files_ = std::move(files);
    if (finished()) publishKept(!fresh_trainer_each_iteration_);  // a finished run resumed: what it leaves, once more
    return done;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(state + ": unreadable checkpoint: " + e.what());
  }
}

}  // namespace treward::learn
