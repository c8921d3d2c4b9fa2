#pragma once
/// @file learner.h
/// @brief The one learner loop of every learner kind (IRL, GAIL, AIRL, the ground-truth
///        reference): SAC on the current reward for an iteration's env steps, the learner's
///        rollouts, the kind's reward update, the run directory and a kill-safe checkpoint.
///        What differs between the kinds is the reward update, plugged in by a subclass
///        (learn::IrlLearner, learn::AdversarialLearner). ROS-free.
#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "treward/core/reward_model.h"
#include "treward/core/types.h"
#include "treward/core/verdict.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_config.h"
#include "treward/learn/sac_trainer.h"
#include "treward/sim/vec_env.h"

namespace treward::learn {

/// Progress lines inside an iteration.
using LogFn = std::function<void(const std::string&)>;

/// One finished iteration (metrics.csv's row; the checkpoint's history row).
struct IterationRecord {
  int iteration = 0;             ///< 1-based
  double learning_rate = 0;      ///< IRL: the reward step's; adversarial: the discriminator's (0: none)
  /// IRL: ||mu_e - mu_a|| (scaled as the update uses it); adversarial: the discriminator's mean
  /// loss over the iteration's steps (NaN without one: the ground-truth reference)
  double grad_norm = 0;
  double return_gt_mean = 0;     ///< learner rollouts' ground-truth return
  double return_gt_std = 0;
  double x_velocity_mean = 0;
  /// W_1 between expert and learner-rollout states (NaN when not measured)
  double wasserstein = std::numeric_limits<double>::quiet_NaN();
  /// The ground-truth-free verdict on this iteration's rollouts against the expert demos
  /// (core::DemoReference; not measured without expert states). A resumed row keeps its
  /// word, largest gap (with its state) and length ratio, not the list of gaps.
  core::Verdict verdict;
  long env_steps_iteration = 0;
  long env_steps_total = 0;
  double wall_s_iteration = 0;
  double wall_s_total = 0;
  double eta_s = 0;              ///< estimated time for the remaining iterations
  /// Where wall_s_iteration went (seconds; not in metrics.csv or the checkpoint): SAC updates,
  /// the rest of SAC training (acting, env steps, rewards, buffer writes), the rollouts for the
  /// learner's statistics (mu_a, return, W1), and the learner's own steps before and after
  /// them (IRL: the reward step, induction, relabelling; adversarial: the discriminator).
  double wall_s_updates = 0, wall_s_env = 0, wall_s_rollouts = 0, wall_s_learner = 0;
  long updates_iteration = 0;  ///< SAC updates in wall_s_updates
  Eigen::VectorXd theta;         ///< IRL: weights after the update (not kept in the checkpoint)
  Eigen::VectorXd mu_a;          ///< IRL: learner feature expectations of this iteration's rollouts
  int terms = 0;                 ///< IRL: terms of the model after this iteration
  std::vector<std::string> induced;  ///< IRL: terms added at this iteration (feature induction)
};

/// @brief The learner loop with its run directory.
///
/// Run directory (every kind; names in learn::run_files): `policy.bin` (latest SAC actor),
/// `metrics.csv` (metricsCsv()), `progress.yaml` (the last iteration, for scripts),
/// `settings.yaml` (IrlConfig::settings()) and `checkpoint/` (`state.yaml` written last and
/// atomically, naming the files it needs; its history has named columns), so a kill at any
/// moment loses at most the iteration in progress. Each kind adds its own files.
class Learner {
 public:
  virtual ~Learner();
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;

  /// @brief Continue from run_dir/checkpoint if it exists.
  /// @return the number of completed iterations found (0 = fresh start)
  /// @throw std::runtime_error if the checkpoint exists but is unreadable, of another kind,
  ///        settings or selection (names the file and the first difference).
  int resume();
  bool finished() const { return iteration_ >= cfg_.iterations; }
  int completedIterations() const { return iteration_; }
  /// @brief Run the next iteration: SAC on the current reward, the learner's rollouts, the
  ///        kind's reward update, the run directory and the checkpoint.
  /// @param log receives progress lines
  /// @throw TrainingStopped when the stop flag is raised (the iteration's outputs are not written)
  IterationRecord runIteration(const LogFn& log = {});
  const std::vector<IterationRecord>& history() const { return history_; }
  const std::string& runDir() const { return run_dir_; }
  const IrlConfig& config() const { return cfg_; }
  LearnerKind kind() const { return cfg_.adversarial.kind; }
  SacTrainer& trainer() { return *trainer_; }
  /// @brief Ctrl-C: while @p stop is true runIteration() throws TrainingStopped within
  ///        milliseconds, without writing that iteration's outputs; the last checkpoint stays
  ///        complete, so resume() in a new learner continues from it. nullptr = none.
  void setStopFlag(const std::atomic<bool>* stop);

  /// The transparent reward this learner serves (IRL); nullptr for the baselines.
  virtual const core::RewardModel* rewardModel() const { return nullptr; }
  /// @brief The lines reported after iteration @p r: a one-line summary, then the kind's own
  ///        (IRL: the reward and its factored form).
  virtual std::string report(const IterationRecord& r) const = 0;
  /// What the run learns, in a few words (the progress topic's expression).
  virtual std::string rewardDescription() const = 0;
  /// The files a finished run leaves (for the closing line and status.yaml).
  virtual std::string resultFiles() const = 0;

 protected:
  /// @param expert_states the expert's states (W1, the verdict; may be empty)
  /// @param expert_lengths their trajectories' lengths in order (the verdict's demos-against-
  ///        demos gap and episode length; empty = one trajectory)
  Learner(IrlConfig cfg, std::string run_dir, RowMatrixXd expert_states,
          std::vector<Eigen::Index> expert_lengths = {});
  /// The end of a subclass's constructor: the checkpoint folder, the rollout env, settings.yaml.
  void prepareRunDirectory();
  /// Raise TrainingStopped if the stop flag is set.
  void checkStop() const;
  /// A new trainer (its stop flag set); @p reward nullptr = the trainer's ground-truth reward.
  void newTrainer(uint64_t seed, std::shared_ptr<const core::RewardModel> reward);

  // ---- what a learner kind plugs in -----------------------------------------------------------
  /// Before the iteration's SAC steps: its learning rate, SAC's reward of the moment.
  virtual void beginIteration(int it, IterationRecord& rec, const LogFn& log) = 0;
  /// The iteration's @p steps env steps of SAC (default: SacTrainer::train with a progress line
  /// every 20 s).
  virtual void trainIteration(int it, long steps, const LogFn& log);
  /// After the rollouts (summarised into @p rec already): the kind's reward update.
  virtual void endIteration(int it, const std::vector<Rollout>& rolls, IterationRecord& rec, const LogFn& log) = 0;
  /// The per-dimension scale of the W1 distance.
  virtual const Eigen::VectorXd& wassersteinScale() const = 0;
  /// The kind's own files of the run directory, after policy.bin and metrics.csv.
  virtual void writeOwnOutputs(const IterationRecord& rec) = 0;
  /// metrics.csv's optional terms / induced columns.
  virtual bool termColumns() const { return false; }
  /// The history columns the kind adds to the checkpoint, and the values of history row @p i.
  virtual std::vector<std::string> ownColumns() const { return {}; }
  virtual std::vector<double> ownValues(std::size_t i, const IterationRecord& rec) const {
    (void)i;
    (void)rec;
    return {};
  }
  /// A resumed history row's own columns into @p rec (after loadOwnState(), in row order).
  virtual void restoreOwnValues(IterationRecord& rec, const std::map<std::string, double>& row) {
    (void)rec;
    (void)row;
  }
  /// The kind's own checkpoint keys and files (tag: "001" for iteration 1).
  virtual void saveOwnState(YAML::Emitter& y, const std::string& dir, const std::string& tag) = 0;
  /// Before a resume reads anything: refuse another run's checkpoint @p n (settings, selection).
  virtual void checkCheckpoint(const YAML::Node& n, const std::string& state) const = 0;
  /// Restore the kind's state from @p n; before the trainer's checkpoint is loaded.
  virtual void loadOwnState(const YAML::Node& n, const std::string& dir) = 0;
  /// After the trainer's checkpoint is loaded.
  virtual void resumed() {}
  /// Remove the kind's checkpoint files of the iteration @p old_tag.
  virtual void removeOwnState(const std::string& dir, const std::string& old_tag) { (void)dir; (void)old_tag; }

  IrlConfig cfg_;
  std::string run_dir_;
  RowMatrixXd expert_states_;
  std::unique_ptr<SacTrainer> trainer_;
  /// true: a new trainer every iteration (irl.fresh_sac_each_iteration): the trainer's own
  /// checkpoint is then not loaded on resume, and the total env steps are the iterations' sum
  bool fresh_trainer_each_iteration_ = false;
  const std::atomic<bool>* stop_ = nullptr;

 private:
  void writeOutputs(const IterationRecord& rec);
  void writeCheckpoint();

  std::unique_ptr<sim::VecEnv> rollout_env_;
  std::vector<Eigen::Index> expert_lengths_;
  core::DemoReference demo_ref_;  ///< the verdict's view of the demos (invalid without expert states)
  int iteration_ = 0;
  std::vector<IterationRecord> history_;
  double wall_total_ = 0;
};

/// @brief metrics.csv of a run: one row per iteration (iteration, learning_rate, grad_norm,
///        return_gt_mean, return_gt_std, x_velocity_mean, env_steps_iteration, env_steps_total,
///        wall_s_iteration, wall_s_total, wasserstein, and the verdict: verdict (does /
///        does_not / not_measured), largest_gap, largest_gap_state, length_ratio,
///        progress_ratio (nan where the demos' base does not travel)), for every
///        learner kind; with
///        @p with_terms two more columns: terms (the model's term count) and induced (the
///        terms added at that iteration, separated by spaces).
std::string metricsCsv(const std::vector<IterationRecord>& history, bool with_terms = false);

/// @brief The verdict line reported after an iteration: "verdict: the learner <summary>"
///        (core::Verdict::summary), or "" when the verdict was not measured.
std::string verdictLine(const IterationRecord& r);

/// @brief The learner-rollout fields of @p rec from @p rolls: ground-truth return mean and
///        (population) std, mean x-velocity; and, when @p expert_states has rows and
///        @p wasserstein_states > 0, W1 between them and the rollouts' states (divided by
///        @p scale, subsampled with @p seed).
void summariseRollouts(const std::vector<Rollout>& rolls, const RowMatrixXd& expert_states,
                       int wasserstein_states, const Eigen::VectorXd& scale, uint64_t seed, IterationRecord& rec);

/// @brief Write run_dir/settings.yaml: every setting of the run (IrlConfig::settings(), the IRL
///        seed and the learner kind among them), so that results tables can be built from run
///        directories alone (scripts/runs_table.py). Atomic.
void writeRunSettings(const std::string& run_dir, const IrlConfig& cfg);

/// The env of a run's per-iteration rollouts: the training termination rule, at most 4 copies.
std::unique_ptr<sim::VecEnv> makeRolloutEnv(const IrlConfig& cfg);

/// @brief The checkpoint's state.yaml of @p run_dir, or a null node when there is none.
/// @throw std::runtime_error naming the file when it exists but cannot be parsed.
YAML::Node readCheckpointState(const std::string& run_dir);

/// @brief Check a checkpoint's settings against @p cfg (IrlConfig::settings(), but for
///        IrlConfig::resumeConflict()) and its learner kind; @p n as readCheckpointState().
/// @return the completed iterations of the checkpoint; 0 when @p n is null
/// @throw std::runtime_error naming @p state and the first difference
int checkCheckpointSettings(const YAML::Node& n, const std::string& state, const IrlConfig& cfg);

}  // namespace treward::learn
