#include "treward/learn/learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "treward/core/metrics.h"
#include "treward/core/random.h"
#include "treward/core/strings.h"
#include "treward/io/config.h"
#include "treward/io/files.h"
#include "treward/learn/run_dir.h"

namespace treward::learn {

namespace {

std::string iterTag(int i) {
  std::ostringstream os;
  os << std::setw(3) << std::setfill('0') << i;
  return os.str();
}

// The checkpoint's history columns every learner kind has, in order.
const std::vector<std::string>& commonColumns() {
  static const std::vector<std::string> c = {"iteration",        "learning_rate",       "grad_norm",
                                             "return_gt_mean",   "return_gt_std",       "x_velocity_mean",
                                             "env_steps_iteration", "env_steps_total", "wall_s_iteration",
                                             "wall_s_total",     "wasserstein",
                                             "verdict_matches",  "verdict_largest_gap", "verdict_gap_index",
                                             "verdict_length_ratio", "verdict_progress_ratio"};
  return c;
}

// Columns a checkpoint of an earlier treward may lack (their values are then not measured).
bool optionalColumn(const std::string& c) {
  return c == "wasserstein" || c.rfind("verdict_", 0) == 0;
}

std::vector<double> commonValues(const IterationRecord& h) {
  const core::Verdict& v = h.verdict;
  const double nan = std::nan("");
  return {static_cast<double>(h.iteration), h.learning_rate, h.grad_norm, h.return_gt_mean, h.return_gt_std,
          h.x_velocity_mean, static_cast<double>(h.env_steps_iteration), static_cast<double>(h.env_steps_total),
          h.wall_s_iteration, h.wall_s_total, h.wasserstein,
          v.measured ? (v.matches ? 1.0 : 0.0) : nan, v.measured ? v.largest_gap : nan,
          v.measured ? static_cast<double>(v.largest_gap_index) : nan, v.measured ? v.length_ratio : nan,
          v.measured && v.travels ? v.progress_ratio : nan};
}

// A history value: a number, or .nan (a quantity that was not measured).
double historyValue(const YAML::Node& v, const std::string& where) {
  if (v.IsScalar()) {
    const std::string s = v.Scalar();
    if (s == ".nan" || s == "nan" || s == ".NaN" || s == "NaN") return std::nan("");
  }
  return io::config::readNumber(v, where);
}

// The history columns of a checkpoint written before they were named (treward until
// 2026-12-23): IRL rows held 10, 11 (+ wasserstein) or 12 (+ terms) values, the adversarial
// learners' 17 (the common 11 and the discriminator's 6).
std::vector<std::string> olderHistoryColumns(const YAML::Node& rows, LearnerKind kind, const std::string& state) {
  const std::size_t n = rows && rows.IsSequence() && rows.size() > 0 ? rows[0].size() : commonColumns().size();
  std::vector<std::string> c = commonColumns();
  c.resize(11);  // the verdict's columns came after the columns were named
  if (kind == LearnerKind::Irl && (n == 10 || n == 11 || n == 12)) {
    c.resize(n == 12 ? 11 : n);
    if (n == 12) c.push_back("terms");
    return c;
  }
  if (kind != LearnerKind::Irl && n == 17) {
    for (const char* k : {"discriminator_steps", "discriminator_loss", "discriminator_accuracy_expert",
                          "discriminator_accuracy_learner", "discriminator_reward_expert",
                          "discriminator_reward_learner"})
      c.push_back(k);
    return c;
  }
  throw std::runtime_error(state + ": a checkpoint without history_columns whose history rows hold " +
                           std::to_string(n) + " values, which no treward version wrote for a " +
                           learnerKindNames().name(kind) + " run; start a new run");
}

}  // namespace

// ---- free functions of every learner ---------------------------------------------------------

std::string metricsCsv(const std::vector<IterationRecord>& history, bool with_terms) {
  std::ostringstream os;
  os << "iteration,learning_rate,grad_norm,return_gt_mean,return_gt_std,x_velocity_mean,"
        "env_steps_iteration,env_steps_total,wall_s_iteration,wall_s_total,wasserstein,"
        "verdict,largest_gap,largest_gap_state,length_ratio,progress_ratio"
     << (with_terms ? ",terms,induced" : "") << "\n";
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
    os << "\n";
  }
  return os.str();
}

std::string verdictLine(const IterationRecord& r) {
  return r.verdict.measured ? "verdict: the learner " + r.verdict.summary() : std::string();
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

void writeRunSettings(const std::string& run_dir, const IrlConfig& cfg) {
  YAML::Emitter y;
  y << YAML::Comment("treward run settings (IrlConfig::settings(): profile keys as the run used them)");
  y << YAML::BeginMap;
  for (const auto& [key, value] : cfg.settings()) y << YAML::Key << key << YAML::Value << value;
  y << YAML::EndMap;
  io::writeFileAtomic(run_dir + "/" + run_files::kSettings, std::string(y.c_str()) + "\n");
}

std::unique_ptr<sim::VecEnv> makeRolloutEnv(const IrlConfig& cfg) {
  sim::EnvOptions topts;
  topts.terminate_when_unhealthy = cfg.train.terminate_when_unhealthy;
  topts.max_episode_steps = cfg.train.max_episode_steps;
  return std::make_unique<sim::VecEnv>(cfg.train.task, std::min(cfg.rollouts, 4), topts, 1);
}

YAML::Node readCheckpointState(const std::string& run_dir) {
  const std::string state = run_dir + "/" + run_files::kCheckpointState;
  std::string text;
  try {
    text = io::readFile(state);
  } catch (const std::runtime_error&) {
    return YAML::Node();
  }
  try {
    return io::config::parseText(text, state);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string(e.what()) + " (unreadable checkpoint)");
  }
}

int checkCheckpointSettings(const YAML::Node& n, const std::string& state, const IrlConfig& given) {
  if (!n || n.IsNull()) return 0;
  const IrlConfig cfg = given.resolvedHere();  // the checkpoint recorded resolved values
  try {
    const int done = io::config::readInt(io::config::require(n, "completed_iterations", ""),
                                           "completed_iterations", 0);
    const std::string kind = learnerKindNames().name(cfg.adversarial.kind);
    if (n["kind"]) {
      const std::string was = io::config::readString(n["kind"], "kind");
      if (was != kind)
        throw std::runtime_error(state + ": the checkpoint is of a " + was + " run, this run is " + kind +
                                 "; resume with --mode " + was + ", or start a new run");
    }
    if (n["config"]) {
      // A key an older checkpoint did not record was then at its default value.
      const auto defaults = IrlConfig{}.settings();
      for (const auto& [key, value] : cfg.settings()) {
        const YAML::Node was = n["config"][key];
        std::string was_s = "(not recorded)";
        if (was) {
          was_s = io::config::readString(was, "config." + key);
        } else {
          for (const auto& [dk, dv] : defaults)
            if (dk == key) was_s = dv;
        }
        const std::string conflict = IrlConfig::resumeConflict(key, was_s, value);
        if (!conflict.empty())
          throw std::runtime_error(state + ": the checkpoint was made with " + key + " = " + was_s +
                                   " but this run has " + key + " = " + value + "; " + conflict);
      }
    }
    return done;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(state + ": unreadable checkpoint: " + e.what());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(state + ": unreadable checkpoint: " + e.what());
  }
}

// ---- the loop ---------------------------------------------------------------------------------

Learner::Learner(IrlConfig cfg, std::string run_dir, RowMatrixXd expert_states,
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

void Learner::trainIteration(int it, long steps, const LogFn& log) {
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
  beginIteration(it, rec, log);
  const double t_begin = core::secondsSince(t0);
  // a warm-started SAC's first iteration warms up; a fresh SAC per iteration gets the same steps each time
  const long steps = iteration_ == 0 && !fresh_trainer_each_iteration_ ? cfg_.sac_steps_first : cfg_.sac_steps_per_iteration;
  const long before = trainer_->envSteps();
  const TrainTiming timing_before = trainer_->timing();
  trainIteration(it, steps, log);
  rec.env_steps_iteration = trainer_->envSteps() - before;
  rec.wall_s_updates = trainer_->timing().updates_s - timing_before.updates_s;
  rec.wall_s_env = trainer_->timing().env_s - timing_before.env_s;
  rec.updates_iteration = trainer_->timing().updates - timing_before.updates;
  checkStop();
  const auto t_rollouts = std::chrono::steady_clock::now();

  // The learner's rollouts: its ground-truth return, and what the reward update compares.
  const BatchPolicy pol = [&](const Eigen::Ref<const RowMatrixXd>& o, RowMatrixXd& a) {
    const Eigen::Index n = o.rows();
    RowMatrixXf of = o.cast<float>(), af(n, trainer_->actDim());
    trainer_->sac().act(of.data(), static_cast<int>(n), af.data(), cfg_.deterministic_rollouts);
    a = af.cast<double>();
  };
  const auto rolls =
      collectRollouts(*rollout_env_, pol, cfg_.rollouts, core::streams::kIrlRollouts.derive(0, static_cast<uint64_t>(it)));
  summariseRollouts(rolls, expert_states_, cfg_.wasserstein_states, wassersteinScale(),
                    core::streams::kIrlWasserstein.derive(cfg_.seed, static_cast<uint64_t>(it)), rec);
  if (demo_ref_.valid()) {
    std::vector<const StateTrajectory*> visited;
    for (const auto& r : rolls) visited.push_back(&r.states);
    rec.verdict = demo_ref_.judge(visited, cfg_.train.max_episode_steps);
  }
  rec.wall_s_rollouts = core::secondsSince(t_rollouts);
  const auto t_end = std::chrono::steady_clock::now();
  endIteration(it, rolls, rec, log);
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
  writeOutputs(rec);
  writeCheckpoint();
  return rec;
}

void Learner::writeOutputs(const IterationRecord& rec) {
  trainer_->sac().savePolicy(run_dir_ + "/" + run_files::kPolicy);
  io::writeFileAtomic(run_dir_ + "/" + run_files::kMetrics, metricsCsv(history_, termColumns()));
  writeOwnOutputs(rec);
  // progress.yaml: the last iteration for scripts (scripts/sweep_worker.py), not a log line
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::Comment("treward run progress: the last finished iteration (written after it)");
  y << YAML::BeginMap;
  y << YAML::Key << "learner" << YAML::Value << learnerKindNames().name(kind());
  y << YAML::Key << "iteration" << YAML::Value << rec.iteration;
  y << YAML::Key << "iterations" << YAML::Value << cfg_.iterations;
  y << YAML::Key << "return_gt_mean" << YAML::Value << rec.return_gt_mean;
  y << YAML::Key << "return_gt_std" << YAML::Value << rec.return_gt_std;
  y << YAML::Key << "x_velocity_mean" << YAML::Value << rec.x_velocity_mean;
  y << YAML::Key << "wasserstein" << YAML::Value << rec.wasserstein;
  y << YAML::Key << "env_steps_total" << YAML::Value << rec.env_steps_total;
  y << YAML::Key << "wall_s_total" << YAML::Value << rec.wall_s_total;
  y << YAML::Key << "eta_s" << YAML::Value << rec.eta_s;
  y << YAML::EndMap;
  io::writeFileAtomic(run_dir_ + "/" + run_files::kProgress, std::string(y.c_str()) + "\n");
}

void Learner::writeCheckpoint() {
  const std::string dir = run_dir_ + "/" + run_files::kCheckpoint;
  const std::string tag = iterTag(iteration_);
  const std::string trainer_file = "trainer_" + tag;
  trainer_->saveCheckpoint(dir + "/" + trainer_file, cfg_.checkpoint_replay_buffer);
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::Comment("treward checkpoint (written last; names the files it needs)");
  y << YAML::BeginMap;
  y << YAML::Key << "completed_iterations" << YAML::Value << iteration_;
  y << YAML::Key << "kind" << YAML::Value << learnerKindNames().name(kind());
  y << YAML::Key << "trainer" << YAML::Value << trainer_file;
  y << YAML::Key << "with_buffer" << YAML::Value << cfg_.checkpoint_replay_buffer;
  y << YAML::Key << "wall_s_total" << YAML::Value << wall_total_;
  saveOwnState(y, dir, tag);
  y << YAML::Key << "config" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : cfg_.settings()) y << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;  // text, as compared
  y << YAML::EndMap;
  std::vector<std::string> columns = commonColumns();
  for (const std::string& c : ownColumns()) columns.push_back(c);
  y << YAML::Key << "history_columns" << YAML::Value << YAML::Flow << columns;
  y << YAML::Key << "history" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < history_.size(); ++i) {
    std::vector<double> v = commonValues(history_[i]);
    for (double x : ownValues(i, history_[i])) v.push_back(x);
    y << YAML::Flow << v;
  }
  y << YAML::EndSeq << YAML::EndMap;
  io::writeFileAtomic(dir + "/state.yaml", std::string(y.c_str()) + "\n");
  // Remove the previous iteration's files (the new state no longer names them).
  trainer_->removeUnlistedBufferFiles();
  if (iteration_ > 1) {
    const std::string old_tag = iterTag(iteration_ - 1);
    const std::string old = dir + "/trainer_" + old_tag;
    std::remove(old.c_str());
    std::remove((old + ".sac").c_str());
    removeOwnState(dir, old_tag);
  }
}

int Learner::resume() {
  const std::string dir = run_dir_ + "/" + run_files::kCheckpoint;
  const std::string state = dir + "/state.yaml";
  const YAML::Node n = readCheckpointState(run_dir_);  // read once, checked, then loaded
  checkCheckpoint(n, state);  // throws for another kind, configuration or selection
  if (!n || n.IsNull()) return 0;  // nothing to resume
  try {
    using namespace io::config;
    const int done = readInt(require(n, "completed_iterations", ""), "completed_iterations", 0);
    const YAML::Node cols = n["history_columns"];
    const bool positional = !cols;  // a checkpoint of an older treward: its rows' meaning by position
    const std::vector<std::string> columns =
        positional ? olderHistoryColumns(n["history"], kind(), state) : readStrings(cols, "history_columns");
    for (const std::string& c : commonColumns())
      if (!optionalColumn(c) && std::find(columns.begin(), columns.end(), c) == columns.end())
        throw std::invalid_argument("history_columns: no column '" + c + "'");
    std::vector<std::map<std::string, double>> rows;
    const YAML::Node h = n["history"];
    for (std::size_t r = 0; h && r < h.size(); ++r) {
      const std::string where = "history[" + std::to_string(r) + "]";
      if (!h[r].IsSequence() || h[r].size() != columns.size())
        throw std::invalid_argument(where + ": expected " + std::to_string(columns.size()) + " values (history_columns)");
      std::map<std::string, double> row;
      for (std::size_t c = 0; c < columns.size(); ++c)
        row[columns[c]] = historyValue(h[r][c], where + "[" + std::to_string(c) + "]");
      if (positional) {  // older checkpoints wrote -1 for a quantity that was not measured
        for (const char* k : {"wasserstein", "grad_norm"})
          if (row[k] < 0) row[k] = std::nan("");
      }
      rows.push_back(std::move(row));
    }
    if (static_cast<int>(rows.size()) != done)
      throw std::runtime_error(state + ": " + std::to_string(rows.size()) + " history rows for " +
                               std::to_string(done) + " completed iterations");
    const double wall = readNumber(require(n, "wall_s_total", ""), "wall_s_total");
    loadOwnState(n, dir);
    history_.clear();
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
      restoreOwnValues(rec, row);
      history_.push_back(rec);
    }
    wall_total_ = wall;
    iteration_ = done;
    if (!fresh_trainer_each_iteration_)
      trainer_->loadCheckpoint(dir + "/" + readString(require(n, "trainer", ""), "trainer"),
                               readBool(require(n, "with_buffer", ""), "with_buffer"));
    resumed();
    return done;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(state + ": unreadable checkpoint: " + e.what());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(state + ": unreadable checkpoint: " + e.what());
  }
}

}  // namespace treward::learn
