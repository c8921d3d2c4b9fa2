#pragma once
/// @file selection.h
/// @brief Unsupervised feature selection (paper, section 4): normalize the expert states,
///        label the trajectories with KDE log-probabilities, compute per-trajectory feature
///        expectations of all candidate monomials, rank them by the F-statistic against the
///        labels and keep the top k as the terms of a RewardModel.
///
/// selectFeatures() is the single code path used by the feature_selector node, the
/// `treward select` command and the benchmark. See docs/selection.md.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "treward/core/feature_expectations.h"
#include "treward/core/kde.h"
#include "treward/core/monomial.h"
#include "treward/core/normalizer.h"
#include "treward/core/pseudo_labels.h"
#include "treward/core/reward_model.h"
#include "treward/core/types.h"

namespace treward::core {

/// How non-expert trajectories are labelled.
enum class NoiseMode {
  /// uniform between the minimum and the `percentile`-th percentile (default 10) of the expert
  /// labels (paper: "the bottom 10th percentile of expert log probabilities")
  Paper,
  /// uniform between min and 1.1 x min of the expert labels (authors' code). For negative
  /// labels (the usual case) this interval lies below every expert label; for a positive
  /// minimum it lies above the minimum, i.e. inside the expert range; the bounds are ordered
  /// either way.
  Code
};

/// @brief Parse "paper" / "code" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
NoiseMode parseNoiseMode(const std::string& name);
/// Name as accepted by parseNoiseMode().
std::string toString(NoiseMode mode);
/// The table of noise-mode names (parseNoiseMode(), toString()).
const EnumNames<NoiseMode>& noiseModeNames();

/// @brief Which terms the selection returns (docs/selection.md, "Baselines"). Every mode runs
///        the same normalizer, labels, F-test, mu_e and initial weights; only the choice of
///        the terms differs.
enum class SelectionMode {
  Proposed,  ///< top k candidates by F-statistic (the paper's method; default)
  Linear,    ///< every state dimension as a degree-1 term z_0..z_{d-1} (k is ignored)
  Random,    ///< k candidates drawn uniformly without replacement (seeded by @c seed)
  Manual     ///< the monomials listed in SelectionConfig::manual, in that order (k ignored)
};

/// The table of selection-mode names (parseSelectionMode(), toString()).
const EnumNames<SelectionMode>& selectionModeNames();
/// @brief Parse "proposed" / "linear" / "random" / "manual" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
SelectionMode parseSelectionMode(const std::string& name);
/// Name as accepted by parseSelectionMode().
std::string toString(SelectionMode mode);

/// Initial weights of the selected terms.
enum class InitWeightsMode {
  Uniform,   ///< Unif[-1, 1], seeded by SelectionConfig::seed (paper and authors' code)
  Given,     ///< SelectionConfig::initial_weights, one per selected term
  /// One preconditioned feature-matching step from the non-expert trajectories:
  /// theta_k = c (m_e,k - m_n,k) / v_k, with m the per-state feature means of the expert and
  /// non-expert states, v_k the pooled per-state variance, and c such that the expected reward
  /// gap sum_k theta_k (m_e,k - m_n,k) equals SelectionConfig::init_gap (informedWeights()).
  /// Falls back to Uniform (with a progress message) when no non-expert trajectory is given.
  Informed
};

/// @brief How the proposed mode turns F-scores into terms (rankProposed()).
struct RankingOptions {
  /// Strong heredity: a product enters only together with all its divisors (x*y^2 brings x,
  /// y, y^2, x*y), so the selected set is closed under division, as in hierarchical
  /// polynomial models. A candidate whose missing divisors do not fit in k is skipped.
  bool heredity = true;
  /// Redundancy-aware ranking: skip a candidate whose trajectory-level feature expectation
  /// correlates with one already chosen by more than this in absolute value (1 = off).
  double max_correlation = 1.0;
  /// The feature expectations the F-test ranks on (key `ranking.expectation`), when they
  /// should differ from mu_e's (SelectionConfig::expectation). Empty (`same`, the default):
  /// the same. ExpectationKind::Mean ranks on per-state averages, so a candidate's score does
  /// not grow with a trajectory's length; with early termination in the demonstrations the
  /// labels follow the length, and summed candidates that are positive on every state rank
  /// first (docs/selection.md, "Ranking on per-state means"). Discounted uses
  /// SelectionConfig::expectation's gamma. Only the ranking (X, every candidate's F and the
  /// redundancy and stability rules) uses it; mu_e, the IRL's expectations, stay as they are.
  std::optional<ExpectationKind> expectation;
};

/// Cross-validated stability ranking (authors' code; off by default).
struct StabilityOptions {
  bool enabled = false;
  int folds = 10;          ///< k of the shuffled k-fold split of the rows
  uint64_t seed = 42;      ///< shuffle seed (the fold split is treward's own, not numpy's)
  double threshold = 0.6;  ///< a candidate counts in a fold when F / max F of that fold > this
};

/// @brief Bootstrap stability of the proposed selection (key `selection.bootstrap`): the
///        ranked trajectories are resampled with replacement (experts and non-experts apart,
///        each keeping its count), the F-test and the ranking rules run on each resample, and
///        each candidate's selection frequency is the share of resamples that select it. The
///        labels are the full data's.
struct BootstrapOptions {
  int resamples = 100;     ///< 0 = off
  uint64_t seed = 0;       ///< resampling stream (independent of SelectionConfig::seed's)
  /// A selected term chosen in fewer than this share of the resamples is reported as unstable
  /// (a warning in the progress output), in [0, 1].
  double warn_below = 0.5;
  /// true: rank the candidates by selection frequency first (then F), so the selected set is
  /// the stable one; false: the frequencies are only measured and reported.
  bool prefer = false;
};

/// The named starting points of a selection config (YAML `selection.preset`).
enum class SelectionPreset {
  /// The shipped recipe, the default: bounded box features (symmetric fitted box), strong
  /// heredity, marginal KDE labels, the informed initial weights (docs/selection.md).
  Recipe,
  /// The paper's text: z-score features, plain top-k ranking, the paper's joint labels,
  /// uniform initial weights.
  Paper
};
/// "recipe" | "paper"
/// @throw std::invalid_argument naming the accepted presets.
SelectionPreset parseSelectionPreset(const std::string& name);
std::string toString(SelectionPreset preset);
/// The table of preset names (parseSelectionPreset(), toString()).
const EnumNames<SelectionPreset>& selectionPresetNames();

/// @brief Everything that controls a selection. Defaults are the shipped recipe
///        (SelectionPreset::Recipe); preset(SelectionPreset::Paper) gives the paper's text; every
///        authors'-code alternative is an option (see docs/selection.md).
struct SelectionConfig {
  SelectionMode mode = SelectionMode::Proposed;  ///< how the terms are chosen (baselines)
  /// SelectionMode::Manual: the terms as monomial expressions with state names or s<i>, e.g.
  ///        "rootx_vel", "rooty^2", "rootz*rootx_vel" (parseMonomial()). Other modes ignore it.
  std::vector<std::string> manual;
  int max_degree = 3;     ///< candidates: monomials of degree 1..max_degree
  int num_features = 12;  ///< k; clamped to the candidate count (with a progress message)
  NormalizerKind normalizer = NormalizerKind::Box;  ///< paper: ZScore; authors' code: MinMax
  /// NormalizerKind::Box: the clip box in state units (both empty = fit on the expert and
  /// non-expert states, widened by box_margin about each dimension's centre).
  std::vector<double> box_low, box_high;
  double box_margin = 1.5;  ///< widening of a fitted box (half width x margin), >= 1
  /// A fitted box centred on 0: [-h, h], h = box_margin x max |s| (Normalizer::fitBox).
  bool box_symmetric = true;
  RankingOptions ranking;   ///< heredity and redundancy rules of the proposed mode
  ExpectationOptions expectation;                      ///< authors' code: discounted, 0.99
  LabelMode label_mode = LabelMode::Marginal;          ///< paper: Joint
  /// Leave-one-trajectory-out KDE labels (PseudoLabelOptions::leave_one_out), key
  /// `kde.leave_one_out`
  bool leave_one_out = false;
  /// Bandwidth rule / convention / subsampling of both KDEs (authors' code: Silverman +
  /// Sklearn). Its seed and threads fields are ignored: they come from @c seed and @c threads.
  KdeOptions kde;
  NoiseMode noise_mode = NoiseMode::Paper;
  double noise_percentile = 10.0;  ///< Paper noise: upper bound percentile of the expert labels
  /// Non-expert trajectories to use (the first ones given): -1 = all given, 0 = none.
  /// More than given is clamped with a progress message.
  int num_non_expert = -1;
  StabilityOptions stability;
  BootstrapOptions bootstrap;
  /// Drop this many expert trajectories with the highest labels before ranking (authors' code:
  /// 20 for Walker2d and Ant). They are also left out of mu_e.
  int drop_top_outliers = 0;
  /// The same as a share of the expert trajectories given: round(fraction x n) are dropped
  /// (Walker2d: 0.1333, the authors' 20 of 150 on a bag of any size). In [0, 1); 0 = off; not
  /// together with @c drop_top_outliers.
  double drop_top_fraction = 0.0;
  /// Which end of the label order drop_top_outliers / drop_top_fraction drop (YAML
  /// `drop_side: highest | lowest`): false = the highest log-probabilities (the most typical
  /// demos; the authors' code on Walker2d), true = the lowest (the authors' code on Ant, where
  /// with summed labels those are the demos that end early).
  bool drop_lowest = false;
  uint64_t seed = 0;  ///< seeds the noise labels, the initial weights and KDE subsampling
  InitWeightsMode init_weights = InitWeightsMode::Informed;  ///< paper: Uniform
  std::vector<double> initial_weights;  ///< InitWeightsMode::Given: one per selected term
  double init_gap = 2.0;  ///< InitWeightsMode::Informed: expert minus non-expert reward per state
  int threads = 0;                      ///< worker threads, 0 = all cores

  /// @brief The config of a preset: the defaults (Recipe), or the defaults with the paper's
  ///        text settings (Paper: z-score, no heredity, joint labels, uniform initial weights,
  ///        an unsymmetric fitted box).
  static SelectionConfig preset(SelectionPreset p);
  /// The expectation options of the ranking: ranking.expectation's kind if set (with
  /// expectation's gamma), else @c expectation.
  ExpectationOptions rankingExpectation() const;
  /// @brief Check ranges (k >= 1, degree >= 1, percentile in (0, 100], folds >= 2, a
  ///        non-empty manual list in manual mode, ...).
  /// @throw std::invalid_argument naming the field.
  void validate() const;
};

/// Result of selectFeatures().
struct SelectionResult {
  /// The selected terms in rank order (best first), the fitted normalizer, initial weights.
  RewardModel model;
  /// F-statistic of each term of @c model against the labels, in term order (every mode; for
  /// a manual term outside the candidate set it is computed from that term's own column)
  std::vector<double> scores;
  /// mu_e: mean over the (kept) expert trajectories of the terms' feature expectations, with
  /// the model's normalizer and the configured expectation options
  Eigen::VectorXd expert_feature_expectations;
  std::size_t candidates_evaluated = 0;  ///< number of candidate monomials scored
  std::vector<Monomial> candidates;      ///< all candidates, in candidateMonomials() order
  Eigen::VectorXd all_scores;            ///< F per candidate
  Eigen::VectorXd all_pvalues;           ///< p-value per candidate
  Eigen::VectorXd stability_counts;      ///< folds passed per candidate (stability only)
  /// Bootstrap selection frequency per candidate in [0, 1] (proposed mode with
  /// bootstrap.resamples > 0; else empty)
  Eigen::VectorXd selection_frequency;
  /// The same for each term of @c model, in term order (empty when not measured; -1 for a
  /// manual term outside the candidates)
  std::vector<double> term_frequency;
  /// Candidate index of each term, in term order; -1 for a manual term that is not a
  /// candidate (degree above max_degree)
  std::vector<int> selected;
  /// Feature expectations of the ranked rows (rows x candidates), with
  /// SelectionConfig::rankingExpectation(): kept experts first (input order), then the
  /// non-expert trajectories used
  Eigen::MatrixXd X;
  Eigen::VectorXd Y;                         ///< label of each row of X
  std::vector<bool> row_is_expert;           ///< per row of X
  std::vector<std::size_t> row_source;       ///< per row: index in the expert / non-expert input
  Eigen::VectorXd expert_log_p;              ///< KDE label of every expert trajectory (input order)
  std::vector<std::size_t> dropped_experts;  ///< experts dropped as outliers (input indices)
  double noise_low = 0.0, noise_high = 0.0;  ///< interval the non-expert labels were drawn from
  PseudoLabels labels;                       ///< KDE details (bandwidths, per-state densities)
  /// Pooled standard deviation of each term's per-state value over the expert and non-expert
  /// states (the IRL update's per-feature scale, IrlInputs::feature_scale)
  Eigen::VectorXd feature_scale;
  std::vector<std::pair<std::string, double>> phase_seconds;  ///< wall time per phase
};

/// @brief The whole selection from trajectories and a config.
///
/// Steps: validate; candidates = candidateMonomials(d, max_degree); normalizer fitted on all
/// expert states (box: the configured box, or one fitted on expert + non-expert states with
/// box_margin); pseudo-labels of the expert trajectories from KDEs fitted on all (normalized)
/// expert states / pairs (optionally leave-one-trajectory-out); optional outlier drop;
/// non-expert rows labelled with noise; X of all rows; F-test per candidate; the terms by
/// cfg.mode: proposed = top k by F (ties: lower candidate index) or, with stability, by fold
/// count (ties: higher F, then lower index), filtered by rankProposed() when heredity or
/// redundancy is on; linear = z_0..z_{d-1}; random = k candidates drawn without replacement,
/// in candidate order; manual = cfg.manual in the listed order; per-term statistics
/// (termStatistics(): feature_scale, and informedWeights() for init_weights: informed);
/// RewardModel with initial weights; mu_e.
///
/// @param expert       expert trajectories of raw states (T_i x d each), at least 3
/// @param non_expert   non-expert trajectories (may be empty), same d
/// @param state_names  one per dimension, or empty for s0, s1, ...
/// @param task         free text stored in the model, e.g. "half_cheetah"
/// @param progress     called with one-line progress messages (may be empty)
/// @throw std::invalid_argument for bad input, naming the problem: fewer than 3 expert
///        trajectories, an empty trajectory, ragged dimensions (trajectory index), NaN/Inf
///        (expert/non-expert trajectory, step and dimension), wrong number of state names,
///        k = 0 or other invalid config, too few experts left after dropping outliers, given
///        initial weights of the wrong length, a manual term that does not parse or is
///        repeated ("selection.manual[i] = '...': ...", checked before any heavy work).
SelectionResult selectFeatures(const std::vector<StateTrajectory>& expert,
                               const std::vector<StateTrajectory>& non_expert,
                               const std::vector<std::string>& state_names, const std::string& task,
                               const SelectionConfig& cfg,
                               const std::function<void(const std::string&)>& progress = {});

/// @brief The monomials of a manual term list (SelectionConfig::manual), parsed with
///        parseMonomial() against @p state_names (empty = s0, s1, ...) and checked against
///        @p dim dimensions.
/// @throw std::invalid_argument "selection.manual[i] = '<text>': <problem>" for an entry that
///        does not parse (unknown name, bad exponent, index out of range) or repeats an earlier
///        one (naming both indices), and "selection.manual: the list is empty" for no entries.
std::vector<Monomial> parseManualTerms(const std::vector<std::string>& manual,
                                       const std::vector<std::string>& state_names, int dim);

/// @brief The proper divisors of @p m (every monomial m' != m, degree >= 1, with m' | m), by
///        degree then candidate order. E.g. x*y^2 -> x, y, x*y, y^2.
std::vector<Monomial> monomialDivisors(const Monomial& m);

/// @brief The proposed mode's terms: walk the candidates in @p order (best first) and take
///        each unless RankingOptions rules it out (redundant with a chosen term, or, with
///        heredity, its missing divisors do not fit in @p k); with heredity its missing divisors
///        are taken first (lowest degree first). Stops at k terms.
/// @param candidates all candidates (candidateMonomials() order)
/// @param X          trajectory x candidate feature expectations (redundancy; may be empty
///                   when max_correlation >= 1)
/// @return candidate indices in the order taken
std::vector<int> rankProposed(const std::vector<Monomial>& candidates, const std::vector<int>& order,
                              const Eigen::Ref<const Eigen::MatrixXd>& X, const RankingOptions& options,
                              std::size_t k);

/// Per-state statistics of the selected terms used for the informed start and the IRL scale.
struct TermStatistics {
  Eigen::VectorXd expert_mean;      ///< per-state mean over the expert states
  Eigen::VectorXd non_expert_mean;  ///< per-state mean over the non-expert states (empty if none)
  /// std over expert and non-expert states together, floored at 1e-3 x the largest term's
  Eigen::VectorXd pooled_std;
};

/// @brief Per-state feature statistics of @p features on raw trajectories (normalized with
///        @p normalizer). @p non_expert may be empty.
TermStatistics termStatistics(const FeatureEvaluator& features, const Normalizer& normalizer,
                              const std::vector<StateTrajectory>& expert,
                              const std::vector<StateTrajectory>& non_expert);

/// @brief InitWeightsMode::Informed: theta_k = c (m_e,k - m_n,k) / v_k with the reward gap
///        sum_k theta_k (m_e,k - m_n,k) = @p gap. All-zero differences give zero weights.
/// @throw std::invalid_argument if the statistics have no non-expert mean.
Eigen::VectorXd informedWeights(const TermStatistics& stats, double gap);

/// @brief Indices of the @p k best candidates: higher @p scores first, ties by lower index.
///        With non-empty @p counts (stability) higher counts first, then higher score, then
///        lower index. k is clamped to the number of candidates.
std::vector<int> rankTopK(const Eigen::Ref<const Eigen::VectorXd>& scores,
                          const Eigen::Ref<const Eigen::VectorXd>& counts, std::size_t k);

/// @brief Stability counts: for each of @p folds shuffled folds (seeded), the F-test on the
///        other rows, scores divided by their maximum, count of folds with score > threshold.
/// @throw std::invalid_argument if folds < 2 or a training split has fewer than 3 rows.
Eigen::VectorXd stabilityCounts(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                const Eigen::Ref<const Eigen::VectorXd>& Y,
                                const StabilityOptions& options);

/// @brief Percentile of @p values with numpy's default (linear interpolation) method.
/// @throw std::invalid_argument if @p values is empty or q is outside [0, 100].
double percentileLinear(std::vector<double> values, double q);

}  // namespace treward::core
