#pragma once
/// @file irl.h
/// @brief Max-ent IRL feature matching over SAC (paper Algorithm 1), with relabelled replay,
///        per-iteration run-directory output and kill-safe resume. ROS-free: the offline
///        `treward learn` command and the irl_learner node share this code path.
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "treward/core/feature_expectations.h"
#include "treward/core/induction.h"
#include "treward/core/reward_model.h"
#include "treward/learn/adversarial_config.h"
#include "treward/learn/rollout.h"
#include "treward/learn/sac_trainer.h"


namespace treward::learn {

/// How theta follows the gradient mu_e - mu_a.
enum class IrlUpdate {
  GradientAscent,  ///< theta += lr * g (paper), lr decayed per iteration
  Adam             ///< Adam on -g with g clipped to [-clip, clip] (authors' code)
};

/// What SAC's reward is divided by during IRL (`sac.reward_normalization`). Dividing by a
/// positive number leaves the optimal policy of the learned reward unchanged; it only sets the
/// size of the numbers SAC's critic has to fit.
enum class SacRewardNormalization {
  None,      ///< SAC trains on R(s') as learned (the shipped recipe)
  ExpertStd  ///< R(s') / sigma, sigma = the std of R over the expert's demo states, recomputed
             ///< at every reward step (needs IrlInputs::expert_states)
};

/// @brief Feature induction during IRL (the `induction:` section of a profile or task file;
///        docs/irl.md, "Feature induction"). Every `every` iterations from `start` on, each
///        candidate monomial of the selection's set (degree <= max_degree of the normalised
///        state) gets its gap between the expert's states and the learner's latest rollouts
///        (core::GapRanker); the largest |gap| >= min_gap not yet in the model join it, at most
///        per_step at a time, max_added over the run, never beyond max_terms terms. A new term
///        starts at weight 0 and takes this iteration's reward step with the others.
struct InductionConfig {
  int every = 0;          ///< iterations between inductions; 0 = off (the selection's terms only)
  int start = 10;         ///< first iteration that may induce (the learner needs time to show its gaps)
  int per_step = 2;       ///< most terms added at one induction
  double min_gap = 3.0;   ///< smallest |gap| that adds a term (in the gap's std units)
  int max_added = 8;      ///< most terms added over the run (the term budget beyond the selection)
  int max_terms = 32;     ///< the model never holds more terms than this
  core::InductionGap gap = core::InductionGap::ExpertStd;  ///< the gap's normalisation
  int max_degree = 3;     ///< the candidates' largest degree (the selection's)
  bool enabled() const { return every > 0; }
};

/// One term added by induction.
struct InducedTerm {
  int iteration = 0;       ///< the iteration whose rollouts showed the gap
  std::string term;        ///< the monomial with state names
  double gap = 0;          ///< signed normalised gap (expert minus learner)
  double expert_mean = 0;  ///< per-state means and the expert's std, normalizer units
  double learner_mean = 0;
  double expert_std = 0;
  double mu_e = 0;         ///< its expert feature expectation (the selection's expectation)
  double scale = 0;        ///< its per-feature scale (std over the expert's and learner's states)
};

/// Adam moments of the theta update (unused by plain gradient ascent).
struct IrlUpdateState {
  Eigen::VectorXd m, v;
};

/// @brief SAC settings of the shipped IRL recipe (IrlConfig::train's defaults): 4 envs,
///        5000 random-action steps, 0.5 updates per transition, a 400k buffer, Gymnasium's
///        termination off (a task file turns it on for the tasks that fall).
TrainConfig irlTrainDefaults();

/// @brief IRL configuration: the `irl:` and `sac:` sections of a profile and a task file.
///        The defaults are the shipped recipe (the `standard` profile's budget, 400k env
///        steps); config/profiles/paper.yaml holds the paper's settings.
struct IrlConfig {
  int iterations = 75;          ///< M (paper: 50)
  double learning_rate = 0.2;   ///< alpha, in feature-std units with precondition (paper: 0.05)
  double lr_decay = 0.99;       ///< alpha_i = alpha * decay^i
  IrlUpdate update = IrlUpdate::GradientAscent;
  double adam_beta1 = 0.9, adam_beta2 = 0.999, adam_eps = 5e-8;
  double grad_clip = 1.0;       ///< Adam only: g clipped element-wise to [-clip, clip]
  int rollouts = 4;             ///< N learner trajectories per iteration for mu_a (paper: 10)
  bool deterministic_rollouts = false;  ///< true: rollouts use the policy mean; false: sampled,
                                        ///< as the shipped demos were recorded
  long sac_steps_first = 30000;        ///< env transitions in iteration 1 (warm start)
  long sac_steps_per_iteration = 5000; ///< env transitions added per later iteration
  bool fresh_sac_each_iteration = false;  ///< authors: new SAC from scratch every iteration
  /// Gradient scale: with `expectation: sum`, true divides mu_e - mu_a by the expert's mean
  /// trajectory length, i.e. uses per-state feature averages (what the paper's alpha = 0.05 is
  /// sized for); false uses the summed form as is. mean and discounted expectations are
  /// per-state averages already and are never divided.
  bool gradient_per_state = true;
  /// Per-feature step scale: true divides g_k by s_k^2 (s = IrlInputs::feature_scale, the
  /// pooled per-state std), a diagonal Newton step on the max-ent objective whose Hessian is
  /// Cov[phi]; the step is then the same whatever units a feature has. Ignored without scales.
  bool precondition = true;
  /// Keep |theta_k| s_k <= weight_bound (reward per feature std); 0 = unbounded. With
  /// feature scales only.
  double weight_bound = 0.0;
  /// Expert-state resets: probability that a SAC training episode starts from a random expert
  /// state (IrlInputs::expert_states) instead of the task's reset; 0 = off. The rollouts that
  /// estimate mu_a always use the task's own initial states.
  double expert_reset_prob = 0.5;
  /// Agent resets (warm-started SAC only): at iterations 1 + n * sac_reset_every (n >= 1) the
  /// SAC agent is replaced by a fresh one that keeps the relabelled replay buffer
  /// (SacTrainer::resetAgent), followed by sac_reset_updates updates on the buffer; 0 = off.
  int sac_reset_every = 0;
  long sac_reset_updates = 0;
  bool checkpoint_replay_buffer = true;  ///< resume continues with the same replay data
  /// `sac.reward_normalization`: none (default) or expert_std (SacRewardNormalization).
  SacRewardNormalization sac_reward_normalization = SacRewardNormalization::None;
  /// States subsampled from the expert and from the learner's rollouts for the per-iteration
  /// Wasserstein distance (core::wassersteinSubsampled, W_1 in normalizer units); 0 = off.
  /// Only computed when IrlInputs::expert_states is given.
  int wasserstein_states = 1000;
  /// mu_a's feature expectation: always the selection's (runLearning() sets it from the
  ///        selection record; a profile cannot set it, so mu_e and mu_a cannot disagree)
  core::ExpectationOptions expectation;
  /// `irl.expectation` of an older profile: no longer a setting, but when given the selection's
  /// kind must equal it (learn::configForSelection() refuses otherwise).
  std::optional<core::ExpectationKind> profile_expectation;
  TrainConfig train = irlTrainDefaults();  ///< SAC and env settings
  /// The learner (`adversarial.kind`: irl, or a baseline set by `treward learn --mode`) and the
  /// adversarial baselines' discriminator settings (the `adversarial:` section; unused by IRL).
  AdversarialConfig adversarial;
  InductionConfig induction;  ///< the `induction:` section (off by default)
  uint64_t seed = 0;

  /// @brief Read the `irl:`, `sac:`, `adversarial:` and `induction:` sections of a profile
  ///        (unknown keys are errors).
  /// @throw std::invalid_argument naming the key and the problem.
  ///
  /// Layers, each overriding the one before: the defaults (the recipe); the `irl:` / `sac:`
  /// sections of @p profile; those of @p task_file (what the task needs whatever the budget,
  /// e.g. termination for a robot that falls); the profile's `tasks.<task>:` block (a preset's
  /// per-task values, e.g. the paper's learning rates).
  static IrlConfig fromYaml(const YAML::Node& profile, const std::string& task,
                            const YAML::Node& task_file = YAML::Node());
  /// @brief Read the profile file @p path for @p task, with its `base:` chain (a profile may
  ///        extend another: `base: standard`, a name in the same folder or config/profiles/,
  ///        or a path relative to the profile), then @p task_file_path's `irl:` / `sac:`
  ///        sections ("" = none).
  /// @throw std::invalid_argument "<path>: <key>: <problem>" (unreadable file, YAML error, bad
  ///        key, a base cycle).
  static IrlConfig fromFile(const std::string& path, const std::string& task, const std::string& task_file_path = "");

  /// @brief Every setting as (profile key, value text), e.g. ("irl.learning_rate", "0.2"):
  ///        what a checkpoint records so that a resume can refuse a different configuration.
  std::vector<std::pair<std::string, std::string>> settings() const;
  /// @brief Settings a resumed run may change: irl.iterations (extend or shorten a run) and
  ///        the thread counts (speed only).
  static bool mayChangeOnResume(const std::string& key);
};

/// What the learner starts from (a feature selection).
struct IrlInputs {
  core::RewardModel initial;       ///< selected monomials, normalizer, initial weights
  Eigen::VectorXd mu_e;            ///< expert feature expectations (same options as config)
  double expert_mean_length = 1000;  ///< mean expert trajectory length (gradient scale)
  /// Expert demonstration states, one per row (optional: empty = no Wasserstein metric). They
  /// only measure progress; the update uses mu_e alone.
  RowMatrixXd expert_states;
  /// Pooled per-state std of each term (selection's feature_scale); empty = no per-feature
  /// scaling (IrlConfig::precondition and weight_bound are then ignored).
  Eigen::VectorXd feature_scale;
  /// Lengths of the expert trajectories stacked in expert_states, in order (needed by feature
  /// induction, which computes a new term's mu_e per trajectory; may be empty otherwise).
  std::vector<Eigen::Index> expert_lengths;
};

/// One finished IRL iteration.
struct IterationRecord {
  int iteration = 0;             ///< 1-based
  double learning_rate = 0;
  double grad_norm = 0;          ///< ||mu_e - mu_a|| (scaled as the update uses it)
  double return_gt_mean = 0;     ///< learner rollouts' ground-truth return
  double return_gt_std = 0;
  double x_velocity_mean = 0;
  /// W_1 between expert and learner-rollout states in normalizer units (NaN when not measured)
  double wasserstein = std::numeric_limits<double>::quiet_NaN();
  long env_steps_iteration = 0;
  long env_steps_total = 0;
  double wall_s_iteration = 0;
  double wall_s_total = 0;
  double eta_s = 0;              ///< estimated time for the remaining iterations
  Eigen::VectorXd theta;         ///< weights after the update
  Eigen::VectorXd mu_a;          ///< learner feature expectations of this iteration's rollouts
  int terms = 0;                 ///< terms of the model after this iteration
  std::vector<std::string> induced;  ///< terms added at this iteration (feature induction)
};

/// @brief The IRL loop with its run directory.
///
/// Run directory: `reward_iter_NNN.yaml` after every iteration, `reward.yaml` (latest),
/// `policy.bin` (latest SAC actor), `metrics.csv`, `feature_expectations.csv` (mu_e, then
/// mu_a and theta of every iteration, one column per term), `inputs.yaml` (initial model, mu_e),
/// `settings.yaml` (IrlConfig::settings(): every setting of the run, `irl.seed` among them) and
/// `checkpoint/` (state.yaml written last and atomically, naming the SAC files it needs), so a
/// kill at any moment loses at most the iteration in progress.
class IrlLearner {
 public:
  /// @throw std::invalid_argument if mu_e and the model's term count differ, or the model's
  ///        dimension differs from the task's.
  IrlLearner(IrlConfig cfg, IrlInputs inputs, std::string run_dir);
  ~IrlLearner();

  /// @brief Continue from run_dir/checkpoint if it exists.
  /// @return the number of completed iterations found (0 = fresh start)
  /// @throw std::runtime_error if the checkpoint exists but is unreadable or belongs to another
  ///        model (names the file).
  int resume();
  bool finished() const { return iteration_ >= cfg_.iterations; }
  int completedIterations() const { return iteration_; }
  /// @brief Run the next iteration: train SAC on the current reward, roll out, update theta,
  ///        write the run directory. @param log receives progress lines.
  IterationRecord runIteration(const std::function<void(const std::string&)>& log = {});
  /// Current reward (revision = completed iterations).
  const core::RewardModel& model() const { return model_; }
  const std::vector<IterationRecord>& history() const { return history_; }
  /// The current expert feature expectations (the selection's, then the induced terms').
  const Eigen::VectorXd& muE() const { return mu_e_; }
  /// The terms feature induction added, in order.
  const std::vector<InducedTerm>& induced() const { return induced_; }
  const std::string& runDir() const { return run_dir_; }
  SacTrainer& trainer() { return *trainer_; }
  /// @brief Ctrl-C: while @p stop is true runIteration() throws TrainingStopped within
  ///        milliseconds, without writing that iteration's outputs; the last checkpoint stays
  ///        complete, so resume() in a new IrlLearner continues from it. nullptr = none.
  void setStopFlag(const std::atomic<bool>* stop);

 private:
  void newTrainer(uint64_t seed);
  /// The current weights to SAC, with the factor of cfg_.sac_reward_normalization.
  void pushRewardToSac();
  const std::atomic<bool>* stop_ = nullptr;
  void writeOutputs(const IterationRecord& rec);
  void writeCheckpoint();
  /// Feature induction at iteration @p it on the rollouts @p learner: adds terms to model_,
  /// mu_e_, scale_ and adam_ (at weight 0); returns the names added.
  std::vector<std::string> induceTerms(int it, const std::vector<StateTrajectory>& learner,
                                       const std::function<void(const std::string&)>& log);
  /// Append @p t (a parsed term with its statistics) to the model and the IRL state.
  void appendTerm(const core::Monomial& m, const InducedTerm& t);

  IrlConfig cfg_;
  IrlInputs in_;
  std::string run_dir_;
  core::RewardModel model_;
  std::unique_ptr<SacTrainer> trainer_;
  std::unique_ptr<sim::VecEnv> rollout_env_;
  int iteration_ = 0;
  IrlUpdateState adam_;
  Eigen::VectorXd mu_e_;          ///< current mu_e (in_.mu_e, then the induced terms')
  Eigen::VectorXd scale_;         ///< current per-feature scales (empty = none)
  std::vector<StateTrajectory> expert_trajs_;   ///< expert_states split by expert_lengths (induction)
  std::unique_ptr<core::GapRanker> ranker_;     ///< built on first use
  std::vector<InducedTerm> induced_;
  std::vector<IterationRecord> history_;
  double wall_total_ = 0;
};

/// @brief The factor on the learned reward that SAC trains on (IrlConfig::sac_reward_normalization).
/// @return 1 for None; for ExpertStd 1 / sigma, sigma the sample std of @p model over the rows
///         of @p expert_states (1 when there are fewer than two rows or sigma is 0: a constant
///         reward has no spread to divide by).
double sacRewardScale(const core::RewardModel& model, SacRewardNormalization how,
                      const Eigen::Ref<const RowMatrixXd>& expert_states);

/// @brief Check, without writing anything, that the run in @p run_dir may be resumed: its
///        checkpoint (if any) was made with the same settings (IrlConfig::settings(), but for
///        IrlConfig::mayChangeOnResume()) and, when @p inputs is given, the same selection (mu_e
///        and terms). The CLI and irl_learner call it before they write anything into the run
///        directory, so a refused resume leaves every file as it was; IrlLearner::resume()
///        checks the same.
/// @param inputs the run's selection, or nullptr to check the settings only (irl_learner
///        before the selection has arrived)
/// @return the completed iterations of the checkpoint; 0 when there is none
/// @throw std::runtime_error naming checkpoint/state.yaml and the first difference
int checkResume(const std::string& run_dir, const IrlConfig& cfg, const IrlInputs* inputs);

/// @brief One-line summary of a finished iteration, as the node and `treward learn` log it:
///        "iteration i/M  |mu_e-mu_a| g  return(gt) m +- s  vx v  W1 w  env steps n (+k)  t s  ETA e s".
std::string iterationSummary(const IterationRecord& r, int iterations);

/// @brief metrics.csv of a run: one row per iteration (iteration, learning_rate, grad_norm,
///        return_gt_mean, return_gt_std, x_velocity_mean, env_steps_iteration, env_steps_total,
///        wall_s_iteration, wall_s_total, wasserstein), for IRL and the adversarial baselines;
///        with @p with_terms two more columns: terms (the model's term count) and induced (the
///        terms added at that iteration, separated by spaces).
std::string metricsCsv(const std::vector<IterationRecord>& history, bool with_terms = false);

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

/// Parse "gradient" / "adam". @throw std::invalid_argument.
IrlUpdate parseIrlUpdate(const std::string& s);

/// Learning rate of iteration @p iteration (1-based): alpha * decay^(iteration - 1).
double irlLearningRate(const IrlConfig& cfg, int iteration);

/// @brief One theta update with gradient @p grad = mu_e - mu_a (already scaled).
/// @param iteration 1-based (Adam bias correction)
/// @param state     Adam moments, sized on first use
Eigen::VectorXd irlUpdate(const Eigen::VectorXd& theta, const Eigen::VectorXd& grad, const IrlConfig& cfg,
                          int iteration, IrlUpdateState& state);

/// @brief irlUpdate() with the per-feature scale @p feature_scale (empty = plain irlUpdate()):
///        with cfg.precondition the gradient is divided by scale^2 first; with
///        cfg.weight_bound > 0 the result is clipped to |theta_k| <= weight_bound / scale_k.
Eigen::VectorXd irlScaledUpdate(const Eigen::VectorXd& theta, const Eigen::VectorXd& grad,
                                const Eigen::VectorXd& feature_scale, const IrlConfig& cfg, int iteration,
                                IrlUpdateState& state);

/// @brief The IRL gradient: mu_e - mu_a, divided by @p expert_mean_length when
///        cfg.gradient_per_state and the expectation is the sum form (mean and discounted
///        expectations are per-state already).
Eigen::VectorXd irlGradient(const Eigen::VectorXd& mu_e, const Eigen::VectorXd& mu_a, const IrlConfig& cfg,
                            double expert_mean_length);

}  // namespace treward::learn
