#pragma once
/// @file learner.h
/// @brief The one learner loop of every learner kind (IRL, GAIL, AIRL, the ground-truth
///        reference): SAC on the current reward for an iteration's env steps, the learner's
///        rollouts, the kind's reward update, the run directory and a kill-safe checkpoint.
///        What differs between the kinds is the reward update, plugged in by a subclass
///        (learn::IrlLearner, learn::AdversarialLearner, learn::GroundTruthLearner) through
///        seven virtual functions. ROS-free.
#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/reward_model.h"
#include "treward/core/types.h"
#include "treward/core/verdict.h"
#include "treward/io/checkpoint_file.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_config.h"
#include "treward/learn/sac_trainer.h"
#include "treward/sim/vec_env.h"

namespace treward::learn {

/// Progress lines inside an iteration.
using LogFn = std::function<void(const std::string&)>;

/// @brief The policy check of an iteration (RunConfig::check_episodes): the policy's
///        deterministic actions (what a run leaves and an evaluation scores) from reset seeds
///        of their own (core::streams::kIrlCheck), judged by the verdict against the demos.
struct PolicyCheck {
  bool measured = false;
  core::Verdict verdict;  ///< a resumed row keeps its word and its ratios, not its gaps
  /// W1 between the expert's states and the check's (the same scale and subsample size as the
  /// iteration's own; NaN when not measured)
  double wasserstein = std::numeric_limits<double>::quiet_NaN();
  double return_gt = std::numeric_limits<double>::quiet_NaN();  ///< reported, never used
};

/// @brief Whether a run keeps @p candidate's iteration instead of @p kept's (KeepRule::
///        Verdict): a measured check beats none; one that does what the demos do beats one that
///        does not; of two that do, the nearer to the demos' states (smaller W1; equal: the
///        later, @p candidate); of two that do not, the closer to passing: the larger of
///        min(length ratio, distance ratio) (the distance where the demos' base travels;
///        equal: @p candidate). No ground truth enters.
bool keepInstead(const PolicyCheck& candidate, const PolicyCheck& kept);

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
  PolicyCheck check;  ///< the deterministic-action check (not measured with check_episodes 0)
  /// The iteration the run keeps after this one (KeepRule::Verdict); 0 = the last (none kept)
  int kept = 0;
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

/// @brief The learner loop with its run directory, and the slim interface a learner kind
///        plugs into it.
///
/// Run directory (every kind; names in learn::run_files): `policy.bin` (latest SAC actor),
/// `metrics.csv` (metricsCsv()), `progress.yaml` (the last iteration, for scripts),
/// `settings.yaml` (RunConfig::settings()) and `checkpoint/` (`state.yaml` written last and
/// atomically, naming the files it needs; its history has named columns), so a kill at any
/// moment loses at most the iteration in progress. Each kind adds its own files.
///
/// A learner kind (learn::IrlLearner, learn::AdversarialLearner, learn::GroundTruthLearner) is
/// a subclass that implements the reward update: begin(), update(), optionally train(), its
/// files and checkpoint state in save() (plain structs: io::CheckpointFields; the loop writes
/// state.yaml through io), restore() and the text it reports (report(), describe()). Its
/// constructor makes the trainer (newTrainer()), sets what SAC trains on, the W1 scale
/// (wasserstein_scale_), serveRewardModel() if it learns a transparent reward, and ends with
/// prepareRunDirectory().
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
  const RunConfig& config() const { return cfg_; }
  LearnerKind kind() const { return cfg_.learner; }
  SacTrainer& trainer() { return *trainer_; }
  /// @brief Ctrl-C: while @p stop is true runIteration() throws TrainingStopped within
  ///        milliseconds, without writing that iteration's outputs; the last checkpoint stays
  ///        complete, so resume() in a new learner continues from it. nullptr = none.
  void setStopFlag(const std::atomic<bool>* stop);

  /// The transparent reward this learner serves (IRL); nullptr for the baselines.
  const core::RewardModel* rewardModel() const { return reward_model_; }
  /// @brief The reward the run leaves: once finished with a kept iteration (KeepRule::Verdict),
  ///        the reward SAC trained on in that iteration (run_dir/reward.yaml then holds it);
  ///        else rewardModel().
  const core::RewardModel* resultRewardModel() const;
  /// @brief The verdict on what the run leaves: once finished with a kept iteration, its policy
  ///        check's; else the last iteration's (not measured before the first).
  core::Verdict resultVerdict() const;
  /// The iteration kept so far (KeepRule::Verdict); 0 = none (the last is what the run leaves).
  int keptIteration() const { return kept_; }
  /// What the run learns, in a few words (the progress topic's expression).
  std::string rewardDescription() const { return describe().reward; }
  /// The files a finished run leaves (for the closing line and status.yaml), with the kept
  /// iteration when there is one.
  std::string resultFiles() const;

  // ---- what a learner kind implements -----------------------------------------------------------
  /// @brief The lines reported after iteration @p r: a one-line summary, then the kind's own
  ///        (IRL: the reward and its factored form).
  virtual std::string report(const IterationRecord& r) const = 0;

  /// A kind's words on its run.
  struct Description {
    std::string reward;        ///< what the run learns, in a few words
    std::string result_files;  ///< the files a finished run leaves
  };
  /// What the run learns and leaves (rewardDescription(), resultFiles()).
  virtual Description describe() const = 0;

 protected:
  /// @param expert_states the expert's states (W1, the verdict; may be empty)
  /// @param expert_lengths their trajectories' lengths in order (the verdict's demos-against-
  ///        demos gap and episode length; empty = one trajectory)
  Learner(RunConfig cfg, std::string run_dir, RowMatrixXd expert_states,
          std::vector<Eigen::Index> expert_lengths = {});

  /// Before the iteration's SAC steps: its learning rate, SAC's reward of the moment.
  virtual void begin(int it, IterationRecord& rec, const LogFn& log) = 0;
  /// The iteration's @p steps env steps of SAC (default: SacTrainer::train with a progress line
  /// every 20 s).
  virtual void train(int it, long steps, const LogFn& log);
  /// After the rollouts (summarised into @p rec already): the kind's reward update.
  virtual void update(int it, const std::vector<Rollout>& rolls, IterationRecord& rec, const LogFn& log) = 0;
  /// @brief After the iteration (history() ends with @p rec): write the kind's files of the run
  ///        directory, and its checkpoint files (names ending in @p tag, "001" for iteration 1)
  ///        into @p checkpoint_dir.
  /// @return its checkpoint keys, the history columns it adds (a row per history() row) and
  ///         the checkpoint files it wrote
  virtual io::CheckpointFields save(const IterationRecord& rec, const std::string& checkpoint_dir,
                                    const std::string& tag) = 0;
  /// @brief Resume: refuse another run's checkpoint (another selection: std::runtime_error
  ///        naming @p state_file), restore the kind's state from @p state (read from
  ///        @p checkpoint_dir; history columns by name) and its fields of @p history (the
  ///        resumed rows, the loop's fields filled). Called before the trainer's checkpoint is
  ///        loaded (a kind serving a reward model gets a new trainer on the restored model
  ///        first, unless it makes one every iteration; pushReward() follows the load).
  /// @return the checkpoint files of @p state it uses (removed with the next checkpoint)
  virtual std::vector<std::string> restore(const io::CheckpointState& state, const std::string& checkpoint_dir,
                                           const std::string& state_file, std::vector<IterationRecord>& history) = 0;

  /// The end of a subclass's constructor: the checkpoint folder, the rollout env, settings.yaml.
  void prepareRunDirectory();
  /// Raise TrainingStopped if the stop flag is set.
  void checkStop() const;
  /// A new trainer (its stop flag set); @p reward nullptr = the trainer's ground-truth reward.
  void newTrainer(uint64_t seed, std::shared_ptr<const core::RewardModel> reward);
  /// @brief The transparent reward rewardModel() returns and SAC trains on (a member of the
  ///        kind: it must live as long as the learner).
  void serveRewardModel(const core::RewardModel* model) { reward_model_ = model; }
  /// @brief The served reward model to SAC: its weights, or the whole model when it has grown
  ///        (induced terms), times sacRewardScale(). A resume does it once the trainer's
  ///        checkpoint is loaded; a kind whenever its reward changes.
  void pushReward();

  RunConfig cfg_;
  std::string run_dir_;
  RowMatrixXd expert_states_;
  std::unique_ptr<SacTrainer> trainer_;
  /// The per-dimension scale of the W1 distance (set by the kind's constructor).
  Eigen::VectorXd wasserstein_scale_;
  /// metrics.csv's optional terms / induced columns.
  bool term_columns_ = false;
  /// true: a new trainer every iteration (irl.fresh_sac_each_iteration): the trainer's own
  /// checkpoint is then not loaded on resume, and the total env steps are the iterations' sum
  bool fresh_trainer_each_iteration_ = false;
  const std::atomic<bool>* stop_ = nullptr;

 private:
  /// policy.bin, metrics.csv, the kind's files (save()) and progress.yaml; the kind's checkpoint part.
  io::CheckpointFields writeOutputs(const IterationRecord& rec);
  /// The trainer's checkpoint and state.yaml (with the kind's part @p own), then the old files.
  void writeCheckpoint(io::CheckpointFields own);
  /// The trainer's policy for collectRollouts(): its mean action, or sampled actions.
  BatchPolicy policy(bool deterministic);
  /// The policy check of iteration @p it into @p rec (RunConfig::check_episodes).
  void checkPolicy(int it, IterationRecord& rec);
  /// KeepRule::Verdict: keep iteration @p it when keepInstead() says so (its policy and the
  /// reward it trained on into the checkpoint folder); sets rec.kept.
  void keep(int it, IterationRecord& rec);
  /// A finished run with a kept iteration: its policy and reward become run_dir/policy.bin and
  /// reward.yaml (the last ones stay as policy_last.bin and the kind's reward_iter file), and
  /// kept.yaml says which. Idempotent (a finished run that is resumed does it again).
  /// @param trainer_is_last the trainer holds the last iteration's policy (policy_last.bin is
  ///        written from it; false: a resumed run of a fresh SAC per iteration keeps the file)
  void publishKept(bool trainer_is_last);

  std::unique_ptr<sim::VecEnv> rollout_env_;
  std::vector<Eigen::Index> expert_lengths_;
  core::DemoReference demo_ref_;  ///< the verdict's view of the demos (invalid without expert states)
  const core::RewardModel* reward_model_ = nullptr;
  int iteration_ = 0;
  /// KeepRule::Verdict: the kept iteration (0 = none), its check, and the reward SAC trained on
  /// in it (IRL); trained_on_ is the reward of the iteration in progress.
  int kept_ = 0;
  PolicyCheck kept_check_;
  std::optional<core::RewardModel> kept_reward_, trained_on_;
  std::vector<IterationRecord> history_;
  double wall_total_ = 0;
  /// The trainer's and the kind's files of the last checkpoint (written or resumed): removed
  /// once the next one no longer names them.
  std::string checkpoint_trainer_;
  std::vector<std::string> checkpoint_files_;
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

/// @brief Write run_dir/settings.yaml: every setting of the run (RunConfig::settings(), the IRL
///        seed and the learner kind among them), so that results tables can be built from run
///        directories alone (scripts/runs_table.py). Atomic.
void writeRunSettings(const std::string& run_dir, const RunConfig& cfg);

/// @brief The factor on the learned reward that SAC trains on (RunConfig::sac_reward_normalization).
/// @return 1 for None; for ExpertStd 1 / sigma, sigma the sample std of @p model over the rows
///         of @p expert_states (1 when there are fewer than two rows or sigma is 0: a constant
///         reward has no spread to divide by).
double sacRewardScale(const core::RewardModel& model, SacRewardNormalization how,
                      const Eigen::Ref<const RowMatrixXd>& expert_states);

/// The env of a run's per-iteration rollouts: the training termination rule, at most 4 copies.
std::unique_ptr<sim::VecEnv> makeRolloutEnv(const RunConfig& cfg);

/// @brief The checkpoint's state.yaml of @p run_dir (io::readCheckpointStateFile), or nullopt
///        when there is none.
/// @throw std::runtime_error naming the file when it exists but cannot be read.
std::optional<io::CheckpointState> readCheckpointState(const std::string& run_dir);

/// @brief Check a checkpoint's settings against @p cfg (RunConfig::settings(), but for
///        RunConfig::resumeConflict()) and its learner kind; @p s as readCheckpointState().
/// @return the completed iterations of the checkpoint; 0 when @p s is empty
/// @throw std::runtime_error naming @p state and the first difference
int checkCheckpointSettings(const std::optional<io::CheckpointState>& s, const std::string& state,
                            const RunConfig& cfg);

}  // namespace treward::learn
