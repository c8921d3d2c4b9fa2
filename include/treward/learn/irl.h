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

#include "treward/core/feature_expectations.h"
#include "treward/core/induction.h"
#include "treward/core/reward_model.h"
#include "treward/learn/learner.h"
#include "treward/learn/run_config.h"


namespace treward::learn {


/// What the learner starts from (a feature selection).
struct IrlInputs {
  core::RewardModel initial;       ///< selected monomials, normalizer, initial weights
  Eigen::VectorXd mu_e;            ///< expert feature expectations (same options as config)
  double expert_mean_length = 1000;  ///< mean expert trajectory length (gradient scale)
  /// Expert demonstration states, one per row (optional: empty = no Wasserstein metric). They
  /// only measure progress; the update uses mu_e alone.
  RowMatrixXd expert_states;
  /// Pooled per-state std of each term (selection's feature_scale); empty = no per-feature
  /// scaling (RunConfig::precondition and weight_bound are then ignored).
  Eigen::VectorXd feature_scale;
  /// Lengths of the expert trajectories stacked in expert_states, in order (needed by feature
  /// induction, which computes a new term's mu_e per trajectory; may be empty otherwise).
  std::vector<Eigen::Index> expert_lengths;
};


/// @brief The IRL learner: the one learner loop (learn::Learner) with the max-ent feature-matching
///        reward step, and feature induction.
///
/// Run directory, beyond the loop's: `reward_iter_NNN.yaml` after every iteration, `reward.yaml`
/// (latest), `feature_expectations.csv` (mu_e, then mu_a and theta of every iteration, one
/// column per term), `inputs.yaml` (initial model, mu_e), `induction.yaml` (with induction).
class IrlLearner : public Learner {
 public:
  /// @throw std::invalid_argument if mu_e and the model's term count differ, or the model's
  ///        dimension differs from the task's.
  IrlLearner(RunConfig cfg, IrlInputs inputs, std::string run_dir);
  ~IrlLearner() override;

  /// Current reward (revision = completed iterations).
  const core::RewardModel& model() const { return model_; }
  /// The current expert feature expectations (the selection's, then the induced terms').
  const Eigen::VectorXd& muE() const { return mu_e_; }
  /// The terms feature induction added, in order.
  const std::vector<InducedTerm>& induced() const { return induced_; }
  std::string report(const IterationRecord& r) const override;
  Description describe() const override;

 protected:
  void begin(int it, IterationRecord& rec, const LogFn& log) override;
  void update(int it, const std::vector<Rollout>& rolls, IterationRecord& rec, const LogFn& log) override;
  io::CheckpointFields save(const IterationRecord& rec, const std::string& checkpoint_dir,
                            const std::string& tag) override;
  std::vector<std::string> restore(const io::CheckpointState& state, const std::string& checkpoint_dir,
                                   const std::string& state_file, std::vector<IterationRecord>& history) override;

 private:
  /// Feature induction at iteration @p it on the rollouts @p learner: adds terms to model_,
  /// mu_e_, scale_ and adam_ (at weight 0); returns the names added. @p verdict: the
  /// verdict on the same rollouts (InductionConfig::due()).
  std::vector<std::string> induceTerms(int it, const std::vector<StateTrajectory>& learner,
                                       const core::Verdict& verdict, const LogFn& log);
  /// Append @p t (a parsed term with its statistics) to the model and the IRL state.
  void appendTerm(const core::Monomial& m, const InducedTerm& t);

  IrlInputs in_;
  core::RewardModel model_;
  IrlUpdateState adam_;
  Eigen::VectorXd mu_e_;          ///< current mu_e (in_.mu_e, then the induced terms')
  Eigen::VectorXd scale_;         ///< current per-feature scales (empty = none)
  std::vector<StateTrajectory> expert_trajs_;   ///< expert_states split by expert_lengths (induction)
  std::unique_ptr<core::GapRanker> ranker_;     ///< built on first use
  std::vector<InducedTerm> induced_;
};

/// @brief Check, without writing anything, that the run in @p run_dir may be resumed: its
///        checkpoint (if any) was made with the same settings (RunConfig::settings(), but for
///        RunConfig::resumeConflict()) and, when @p inputs is given, the same selection (mu_e
///        and terms). The CLI and irl_learner call it before they write anything into the run
///        directory, so a refused resume leaves every file as it was; IrlLearner::resume()
///        checks the same.
/// @param inputs the run's selection, or nullptr to check the settings only (irl_learner
///        before the selection has arrived)
/// @return the completed iterations of the checkpoint; 0 when there is none
/// @throw std::runtime_error naming checkpoint/state.yaml and the first difference
int checkResume(const std::string& run_dir, const RunConfig& cfg, const IrlInputs* inputs);

/// @brief One-line summary of a finished iteration, as the node and `treward learn` log it:
///        "iteration i/M  |mu_e-mu_a| g  return(gt) m +- s  vx v  W1 w  env steps n (+k)  t s  ETA e s".
std::string iterationSummary(const IterationRecord& r, int iterations);


/// Learning rate of iteration @p iteration (1-based): alpha * decay^(iteration - 1).
double irlLearningRate(const RunConfig& cfg, int iteration);

/// @brief One theta update with gradient @p grad = mu_e - mu_a (already scaled).
/// @param iteration 1-based (Adam bias correction)
/// @param state     Adam moments, sized on first use
Eigen::VectorXd irlUpdate(const Eigen::VectorXd& theta, const Eigen::VectorXd& grad, const RunConfig& cfg,
                          int iteration, IrlUpdateState& state);

/// @brief irlUpdate() with the per-feature scale @p feature_scale (empty = plain irlUpdate()):
///        with cfg.precondition the gradient is divided by scale^2 first; with
///        cfg.weight_bound > 0 the result is clipped to |theta_k| <= weight_bound / scale_k.
Eigen::VectorXd irlScaledUpdate(const Eigen::VectorXd& theta, const Eigen::VectorXd& grad,
                                const Eigen::VectorXd& feature_scale, const RunConfig& cfg, int iteration,
                                IrlUpdateState& state);

/// @brief The IRL gradient: mu_e - mu_a, divided by @p expert_mean_length when
///        cfg.gradient_per_state and the expectation is the sum form (mean and discounted
///        expectations are per-state already).
Eigen::VectorXd irlGradient(const Eigen::VectorXd& mu_e, const Eigen::VectorXd& mu_a, const RunConfig& cfg,
                            double expert_mean_length);

}  // namespace treward::learn
