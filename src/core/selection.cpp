#include "treward/core/selection.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "treward/core/f_test.h"
#include "treward/core/parallel.h"
#include "treward/core/random.h"
#include "treward/core/strings.h"

namespace treward::core {

namespace {

// ---- seeded streams (core/random.h) ------------------------------------------------------

// The selection's independent streams of its config seed (core::mixedStream).
enum Stream : uint64_t {
  kNoiseStream = streams::mixed::kSelectionNoise,
  kWeightStream = streams::mixed::kSelectionWeights,
  kKdeStream = streams::mixed::kSelectionKde,
  kFoldStream = streams::mixed::kSelectionFolds,
  kRandomTermStream = streams::mixed::kSelectionRandomTerms,
  kBootstrapStream = streams::mixed::kSelectionBootstrap
};
uint64_t streamSeed(uint64_t seed, Stream s) { return mixedStream(seed, s); }

// Uniform integer in [0, n), n >= 1, from one 53-bit uniform.
std::size_t uniformIndex(std::mt19937_64& rng, std::size_t n) {
  const std::size_t i = static_cast<std::size_t>(unitDouble(rng) * static_cast<double>(n));
  return std::min(i, n - 1);
}

std::string fmt(double v, int precision = 4) { return formatNumber(v, precision); }

// ---- the names of the selection's own enums --------------------------------------------------

const EnumNames<NoiseMode> kNoiseModeNames{"noise mode", {{"paper", NoiseMode::Paper}, {"code", NoiseMode::Code}}};
const EnumNames<SelectionMode> kSelectionModeNames{"selection mode",
                                                   {{"proposed", SelectionMode::Proposed},
                                                    {"linear", SelectionMode::Linear},
                                                    {"random", SelectionMode::Random},
                                                    {"manual", SelectionMode::Manual}}};
const EnumNames<SelectionPreset> kPresetNames{
    "selection preset", {{"recipe", SelectionPreset::Recipe}, {"paper", SelectionPreset::Paper}}};

}  // namespace

// ---- enums ---------------------------------------------------------------------------------

SelectionPreset parseSelectionPreset(const std::string& name) { return kPresetNames.parse(name); }

std::string toString(SelectionPreset preset) { return kPresetNames.name(preset); }

const EnumNames<SelectionPreset>& selectionPresetNames() { return kPresetNames; }

SelectionConfig SelectionConfig::preset(SelectionPreset p) {
  SelectionConfig c;  // the recipe
  if (p == SelectionPreset::Paper) {
    c.normalizer = NormalizerKind::ZScore;
    c.box_symmetric = false;
    c.ranking.heredity = false;
    c.label_mode = LabelMode::Joint;
    c.init_weights = InitWeightsMode::Uniform;
  }
  return c;
}

NoiseMode parseNoiseMode(const std::string& name) { return kNoiseModeNames.parse(name); }

std::string toString(NoiseMode mode) { return kNoiseModeNames.name(mode); }

const EnumNames<NoiseMode>& noiseModeNames() { return kNoiseModeNames; }

const EnumNames<SelectionMode>& selectionModeNames() { return kSelectionModeNames; }

SelectionMode parseSelectionMode(const std::string& name) { return kSelectionModeNames.parse(name); }

std::string toString(SelectionMode mode) { return kSelectionModeNames.name(mode); }

std::vector<Monomial> parseManualTerms(const std::vector<std::string>& manual,
                                       const std::vector<std::string>& state_names, int dim) {
  if (manual.empty()) throw std::invalid_argument("selection.manual: the list is empty");
  const std::vector<std::string> names = state_names.empty() ? defaultStateNames(dim) : state_names;
  std::vector<Monomial> terms;
  for (std::size_t i = 0; i < manual.size(); ++i) {
    const std::string where = "selection.manual[" + std::to_string(i) + "] = '" + manual[i] + "'";
    Monomial m;
    try {
      m = parseMonomial(manual[i], names);
      validateMonomial(m, dim);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
    for (std::size_t j = 0; j < terms.size(); ++j)
      if (terms[j] == m)
        throw std::invalid_argument(where + ": repeats selection.manual[" + std::to_string(j) +
                                    "] ('" + manual[j] + "')");
    terms.push_back(std::move(m));
  }
  return terms;
}

// ---- config ----------------------------------------------------------------------------------

void SelectionConfig::validate() const {
  auto bad = [](const std::string& field, const std::string& problem) {
    throw std::invalid_argument("selection config: " + field + " " + problem);
  };
  if (max_degree < 1) bad("max_degree", "must be >= 1, got " + std::to_string(max_degree));
  if (max_degree > 8) bad("max_degree", "must be <= 8, got " + std::to_string(max_degree));
  if (num_features < 1)
    bad("num_features", "(k) must be >= 1, got " + std::to_string(num_features));
  validateExpectationOptions(expectation);
  validateExpectationOptions(rankingExpectation());  // ranking.expectation: discounted uses gamma
  if (kde.bandwidth < 0.0 || !std::isfinite(kde.bandwidth))
    bad("kde.bandwidth", "must be a rule or a finite number > 0");
  if (!(noise_percentile > 0.0 && noise_percentile <= 100.0))
    bad("noise.percentile", "must be in (0, 100], got " + fmt(noise_percentile));
  if (num_non_expert < -1)
    bad("noise.num_trajectories",
        "must be -1 (all) or >= 0, got " + std::to_string(num_non_expert));
  if (stability.enabled) {
    if (stability.folds < 2)
      bad("stability.folds", "must be >= 2, got " + std::to_string(stability.folds));
    if (!std::isfinite(stability.threshold)) bad("stability.threshold", "must be a finite number");
  }
  if (bootstrap.resamples < 0 || bootstrap.resamples > 100000)
    bad("bootstrap.resamples", "must be in [0, 100000] (0 = off), got " + std::to_string(bootstrap.resamples));
  if (!(bootstrap.warn_below >= 0.0 && bootstrap.warn_below <= 1.0))
    bad("bootstrap.warn_below", "must be in [0, 1], got " + fmt(bootstrap.warn_below));
  if (bootstrap.prefer && bootstrap.resamples == 0)
    bad("bootstrap.prefer", "needs bootstrap.resamples > 0");
  if (drop_top_outliers < 0)
    bad("drop_top_outliers", "must be >= 0, got " + std::to_string(drop_top_outliers));
  if (!(drop_top_fraction >= 0.0 && drop_top_fraction < 1.0))
    bad("drop_top_fraction", "must be in [0, 1) (0 = off), got " + fmt(drop_top_fraction));
  if (drop_top_outliers > 0 && drop_top_fraction > 0.0)
    bad("drop_top_fraction", "give drop_top_outliers (a count) or drop_top_fraction (a share), not both");
  if (mode == SelectionMode::Manual && manual.empty())
    bad("manual", "must list at least one monomial when mode is manual");
  for (std::size_t i = 0; i < manual.size(); ++i)
    if (manual[i].find_first_not_of(" \t") == std::string::npos)
      bad("manual[" + std::to_string(i) + "]", "is empty");
  if (box_low.size() != box_high.size())
    bad("box", "low has " + std::to_string(box_low.size()) + " values but high has " +
                   std::to_string(box_high.size()));
  for (std::size_t i = 0; i < box_low.size(); ++i)
    if (!(box_low[i] < box_high[i]) || !std::isfinite(box_low[i]) || !std::isfinite(box_high[i]))
      bad("box.low[" + std::to_string(i) + "]", "must be finite and < box.high[" + std::to_string(i) + "]");
  if (!(box_margin >= 1.0) || !std::isfinite(box_margin))
    bad("box.margin", "must be >= 1, got " + fmt(box_margin));
  if (!(ranking.max_correlation > 0.0 && ranking.max_correlation <= 1.0))
    bad("ranking.max_correlation", "must be in (0, 1] (1 = off), got " + fmt(ranking.max_correlation));
  if (!(init_gap > 0.0) || !std::isfinite(init_gap))
    bad("init_gap", "must be a finite number > 0, got " + fmt(init_gap));
  if (init_weights == InitWeightsMode::Given) {
    if (initial_weights.empty()) bad("init_weights", "list is empty");
    for (std::size_t i = 0; i < initial_weights.size(); ++i)
      if (!std::isfinite(initial_weights[i]))
        bad("init_weights[" + std::to_string(i) + "]", "is not finite");
  }
}

ExpectationOptions SelectionConfig::rankingExpectation() const {
  ExpectationOptions options = expectation;
  if (ranking.expectation) options.kind = *ranking.expectation;
  return options;
}

// ---- ranking -------------------------------------------------------------------------------

std::vector<int> rankTopK(const Eigen::Ref<const Eigen::VectorXd>& scores,
                          const Eigen::Ref<const Eigen::VectorXd>& counts, std::size_t k) {
  const int K = static_cast<int>(scores.size());
  const bool use_counts = counts.size() > 0;
  if (use_counts && counts.size() != scores.size())
    throw std::invalid_argument("rankTopK: counts and scores differ in length");
  std::vector<int> order(static_cast<std::size_t>(K));
  std::iota(order.begin(), order.end(), 0);
  auto better = [&](int a, int b) {
    if (use_counts && counts[a] != counts[b]) return counts[a] > counts[b];
    if (scores[a] != scores[b]) return scores[a] > scores[b];
    return a < b;
  };
  k = std::min<std::size_t>(k, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                    better);
  order.resize(k);
  return order;
}

Eigen::VectorXd stabilityCounts(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                const Eigen::Ref<const Eigen::VectorXd>& Y,
                                const StabilityOptions& options) {
  const Eigen::Index n = X.rows();
  const int folds = options.folds;
  if (folds < 2) throw std::invalid_argument("stability: folds must be >= 2");
  if (n < folds)
    throw std::invalid_argument("stability: " + std::to_string(folds) + " folds need at least " +
                                std::to_string(folds) + " rows, got " + std::to_string(n));
  // Shuffled k-fold split like sklearn's KFold(shuffle=True): the first n % folds folds get
  // one extra row.
  std::vector<Eigen::Index> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), Eigen::Index{0});
  std::mt19937_64 rng(streamSeed(options.seed, kFoldStream));
  for (std::size_t i = perm.size(); i > 1; --i) std::swap(perm[i - 1], perm[uniformIndex(rng, i)]);
  const Eigen::Index base = n / folds, extra = n % folds;
  if (n - (base + (extra ? 1 : 0)) < 3)
    throw std::invalid_argument("stability: a training split would have fewer than 3 rows (" +
                                std::to_string(n) + " rows, " + std::to_string(folds) + " folds)");
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(X.cols());
  Eigen::Index start = 0;
  for (int f = 0; f < folds; ++f) {
    const Eigen::Index size = base + (f < extra ? 1 : 0);
    std::vector<char> in_test(static_cast<std::size_t>(n), 0);
    for (Eigen::Index i = start; i < start + size; ++i)
      in_test[static_cast<std::size_t>(perm[i])] = 1;
    start += size;
    Eigen::MatrixXd Xt(n - size, X.cols());
    Eigen::VectorXd Yt(n - size);
    Eigen::Index r = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (in_test[static_cast<std::size_t>(i)]) continue;
      Xt.row(r) = X.row(i);
      Yt[r] = Y[i];
      ++r;
    }
    const FTestResult ft = fRegression(Xt, Yt);
    const double mx = ft.f.size() ? ft.f.maxCoeff() : 0.0;
    if (!(mx > 0.0)) continue;
    for (Eigen::Index k = 0; k < X.cols(); ++k)
      if (ft.f[k] / mx > options.threshold) counts[k] += 1.0;
  }
  return counts;
}

double percentileLinear(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("percentile of no values");
  if (!(q >= 0.0 && q <= 100.0))
    throw std::invalid_argument("percentile must be in [0, 100], got " + fmt(q));
  std::sort(values.begin(), values.end());
  const double pos = q / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return values[lo] + frac * (values[hi] - values[lo]);
}

// ---- the selection -------------------------------------------------------------------------
//
// selectFeatures() runs the stages below in order; each stage fills its part of the result.

namespace {

using Clock = std::chrono::steady_clock;

// Forwards a progress line to the caller's callback, if there is one.
struct Say {
  const std::function<void(const std::string&)>& progress;
  void operator()(const std::string& msg) const {
    if (progress) progress(msg);
  }
};

// Appends the wall time since t0 to res.phase_seconds as phase `name` and returns it.
double phase(SelectionResult& res, const std::string& name, Clock::time_point t0) {
  const double s = secondsSince(t0);
  res.phase_seconds.emplace_back(name, s);
  return s;
}

void validateTrajectories(const std::vector<StateTrajectory>& trajs, const std::string& kind,
                          Eigen::Index dim) {
  for (std::size_t i = 0; i < trajs.size(); ++i) {
    const auto& tr = trajs[i];
    const std::string name = kind + " trajectory " + std::to_string(i);
    if (tr.rows() == 0) throw std::invalid_argument(name + " has no states");
    if (tr.cols() != dim)
      throw std::invalid_argument(name + " has " + std::to_string(tr.cols()) +
                                  " state dimensions, expected " + std::to_string(dim) +
                                  " (expert trajectory 0 has " + std::to_string(dim) + ")");
    if (!tr.allFinite()) {
      for (Eigen::Index t = 0; t < tr.rows(); ++t)
        for (Eigen::Index j = 0; j < tr.cols(); ++j)
          if (!std::isfinite(tr(t, j)))
            throw std::invalid_argument(name + ", step " + std::to_string(t) + ", dimension " +
                                        std::to_string(j) + ": value is " +
                                        (std::isnan(tr(t, j)) ? "NaN" : "infinite"));
    }
  }
}

// What the checks decide before any heavy work.
struct SelectionPlan {
  Eigen::Index d = 0;                  // state dimensions
  std::vector<std::string> names;      // state names (given, or s0, s1, ...)
  std::size_t n_expert = 0;            // expert trajectories given
  std::size_t n_non = 0;               // non-expert trajectories used: the first n_non given
  std::size_t n_drop = 0;              // expert trajectories dropped as outliers
  std::size_t K = 0;                   // candidate monomials
  std::size_t k = 0;                   // terms to select (the ranking rules may find fewer)
  std::vector<Monomial> manual_terms;  // mode manual: parsed early, so a bad name fails before the KDE
};

// Stage 1a: the config, the trajectories, the state names and the outlier count; how many
// non-expert trajectories are used.
SelectionPlan checkInputs(const std::vector<StateTrajectory>& expert,
                          const std::vector<StateTrajectory>& non_expert,
                          const std::vector<std::string>& state_names, const SelectionConfig& cfg,
                          const Say& say) {
  cfg.validate();
  if (expert.size() < 3)
    throw std::invalid_argument("feature selection needs at least 3 expert trajectories, got " +
                                std::to_string(expert.size()));
  SelectionPlan plan;
  plan.d = expert[0].cols();
  const Eigen::Index d = plan.d;
  if (d < 1) throw std::invalid_argument("expert trajectory 0 has no state dimensions");
  validateTrajectories(expert, "expert", d);
  validateTrajectories(non_expert, "non-expert", d);
  if (!state_names.empty() && static_cast<Eigen::Index>(state_names.size()) != d)
    throw std::invalid_argument("got " + std::to_string(state_names.size()) + " state names for " +
                                std::to_string(d) + " state dimensions");
  plan.names = state_names.empty() ? defaultStateNames(static_cast<int>(d)) : state_names;
  plan.n_expert = expert.size();
  const std::size_t n_expert = plan.n_expert;
  const bool by_share = cfg.drop_top_fraction > 0.0;
  plan.n_drop = by_share ? static_cast<std::size_t>(std::lround(cfg.drop_top_fraction *
                                                                 static_cast<double>(n_expert)))
                         : static_cast<std::size_t>(cfg.drop_top_outliers);
  if (plan.n_drop + 3 > n_expert)
    throw std::invalid_argument(
        (by_share ? "drop_top_fraction = " + fmt(cfg.drop_top_fraction) + " (" +
                        std::to_string(plan.n_drop) + " trajectories)"
                  : "drop_top_outliers = " + std::to_string(cfg.drop_top_outliers)) +
        " leaves fewer than 3 of the " + std::to_string(n_expert) +
        " expert trajectories; lower it or give more demonstrations");
  std::size_t n_non =
      cfg.num_non_expert < 0 ? non_expert.size() : static_cast<std::size_t>(cfg.num_non_expert);
  if (n_non > non_expert.size()) {
    say("noise.num_trajectories = " + std::to_string(n_non) + " but only " +
        std::to_string(non_expert.size()) + " non-expert trajectories were given; using " +
        std::to_string(non_expert.size()));
    n_non = non_expert.size();
  }
  plan.n_non = n_non;
  return plan;
}

// Stage 1b: the candidates (res.candidates), the manual terms and the number of terms k; the
// summary line of the run.
void planTerms(const SelectionConfig& cfg, SelectionPlan& plan, SelectionResult& res, const Say& say) {
  const Eigen::Index d = plan.d;
  res.candidates = candidateMonomials(static_cast<int>(d), cfg.max_degree);
  plan.K = res.candidates.size();
  const std::size_t K = plan.K;
  res.candidates_evaluated = K;
  if (cfg.mode == SelectionMode::Manual)
    plan.manual_terms = parseManualTerms(cfg.manual, plan.names, static_cast<int>(d));
  std::size_t k = static_cast<std::size_t>(cfg.num_features);
  if (cfg.mode == SelectionMode::Linear || cfg.mode == SelectionMode::Manual) {
    k = cfg.mode == SelectionMode::Linear ? static_cast<std::size_t>(d) : plan.manual_terms.size();
    say("mode " + toString(cfg.mode) + ": num_features = " + std::to_string(cfg.num_features) +
        " is ignored; the terms are " +
        (cfg.mode == SelectionMode::Linear ? "the " + std::to_string(d) + " state dimensions"
                                           : "the " + std::to_string(k) + " listed monomials"));
  } else if (k > K) {
    say("num_features k = " + std::to_string(k) + " exceeds the " + std::to_string(K) +
        " candidates; selecting all " + std::to_string(K));
    k = K;
  }
  if (cfg.init_weights == InitWeightsMode::Given && cfg.initial_weights.size() != k)
    throw std::invalid_argument("init_weights lists " + std::to_string(cfg.initial_weights.size()) +
                                " weights but " + std::to_string(k) + " terms are selected");
  say("feature selection (mode " + toString(cfg.mode) + "): " + std::to_string(plan.n_expert) +
      " expert + " + std::to_string(plan.n_non) +
      " non-expert trajectories, " + std::to_string(d) + " state dimensions, " + std::to_string(K) +
      " candidate monomials (degree <= " + std::to_string(cfg.max_degree) +
      "), k = " + std::to_string(k));
  plan.k = k;
}

// Stage 2: the normalizer: zscore / minmax fitted on the expert states, the configured box, or
// a box fitted on the expert and used non-expert states.
Normalizer fitSelectionNormalizer(const std::vector<StateTrajectory>& expert,
                                  const std::vector<StateTrajectory>& used_non_expert,
                                  const SelectionConfig& cfg, Eigen::Index d, const Say& say) {
  const RowMatrixXd expert_states = stackTrajectories(expert);
  const Eigen::Index n_states = expert_states.rows();
  Normalizer normalizer;
  if (cfg.normalizer != NormalizerKind::Box) {
    normalizer = Normalizer::fit(expert_states, cfg.normalizer);
    say("normalizer (" + toString(cfg.normalizer) + ") fitted on " + std::to_string(n_states) +
        " expert states");
  } else if (!cfg.box_low.empty()) {
    if (static_cast<Eigen::Index>(cfg.box_low.size()) != d)
      throw std::invalid_argument("selection config: box.low/high have " + std::to_string(cfg.box_low.size()) +
                                  " values but the states have " + std::to_string(d) + " dimensions");
    normalizer = Normalizer::box(Eigen::Map<const Eigen::VectorXd>(cfg.box_low.data(), d),
                                 Eigen::Map<const Eigen::VectorXd>(cfg.box_high.data(), d));
    say("normalizer (box) from the configured bounds: states clipped to [low, high], mapped to [-1, 1]");
  } else {
    RowMatrixXd all = expert_states;
    if (!used_non_expert.empty()) {
      const RowMatrixXd ne = stackTrajectories(used_non_expert);
      all.conservativeResize(all.rows() + ne.rows(), Eigen::NoChange);
      all.bottomRows(ne.rows()) = ne;
    }
    normalizer = Normalizer::fitBox(all, cfg.box_margin, cfg.box_symmetric);
    say("normalizer (box" + std::string(cfg.box_symmetric ? ", symmetric about 0" : "") + ") fitted on " +
        std::to_string(all.rows()) + " expert and non-expert states, margin " + fmt(cfg.box_margin) +
        ": states clipped to the box, mapped to [-1, 1]");
  }
  return normalizer;
}

// The expert trajectories in normalized coordinates (the KDE's input).
std::vector<StateTrajectory> normalizeAll(const Normalizer& normalizer,
                                          const std::vector<StateTrajectory>& expert) {
  std::vector<StateTrajectory> normalized(expert.size());
  for (std::size_t i = 0; i < expert.size(); ++i) normalizer.applyRows(expert[i], normalized[i]);
  return normalized;
}

// Stage 3: the KDE pseudo-labels of the expert trajectories (res.labels, res.expert_log_p and
// the kde_* phase times) with their progress lines. Frees the normalized trajectories once used.
void expertLabels(std::vector<StateTrajectory> normalized, const SelectionConfig& cfg, Eigen::Index d,
                  SelectionResult& res, const Say& say) {
  PseudoLabelOptions lo;
  lo.mode = cfg.label_mode;
  lo.kde = cfg.kde;
  lo.kde.seed = streamSeed(cfg.seed, kKdeStream);
  lo.kde.threads = cfg.threads;
  lo.leave_one_out = cfg.leave_one_out;
  say("pseudo-labels (" + toString(cfg.label_mode) + ", " + toString(cfg.kde.convention) + " " +
      (cfg.kde.bandwidth > 0 ? fmt(cfg.kde.bandwidth) : toString(cfg.kde.rule)) + " bandwidth" +
      (cfg.leave_one_out ? std::string(", leave-one-trajectory-out") : std::string()) +
      (cfg.kde.max_reference_points && !cfg.leave_one_out
           ? ", <= " + std::to_string(cfg.kde.max_reference_points) + " reference points"
           : std::string(", exact")) +
      ")...");
  res.labels = computePseudoLabels(normalized, lo);
  normalized.clear();
  normalized.shrink_to_fit();
  res.expert_log_p = res.labels.log_p;
  res.phase_seconds.emplace_back("kde_marginal", res.labels.marginal_seconds);
  if (cfg.label_mode == LabelMode::Joint)
    res.phase_seconds.emplace_back("kde_joint", res.labels.joint_seconds);
  std::string msg = "pseudo-labels: marginal KDE over " + std::to_string(res.labels.num_states) +
                    " states (factor " + fmt(res.labels.marginal_factor) + ", " +
                    fmt(res.labels.marginal_seconds, 3) + " s)";
  if (cfg.label_mode == LabelMode::Joint)
    msg += ", joint KDE over " + std::to_string(res.labels.num_pairs) + " pairs (factor " +
           fmt(res.labels.joint_factor) + ", " + fmt(res.labels.joint_seconds, 3) + " s)";
  if (cfg.kde.max_reference_points)
    msg += "; mean subsampling error of the densities " +
           fmt(res.labels.marginal_subsample_error, 3) +
           (cfg.label_mode == LabelMode::Joint ? " / " + fmt(res.labels.joint_subsample_error, 3)
                                               : std::string());
  say(msg);
  if (res.labels.marginal_rank < d ||
      (cfg.label_mode == LabelMode::Joint && res.labels.joint_rank < 2 * d))
    say("warning: degenerate state covariance; KDE on a subspace of rank " +
        std::to_string(res.labels.marginal_rank) +
        (cfg.label_mode == LabelMode::Joint
             ? " (marginal) / " + std::to_string(res.labels.joint_rank) + " (joint)"
             : std::string()));
}

// Stage 4a: the expert trajectories kept for ranking (input indices, in order); with
// drop_top_outliers or drop_top_fraction (plan.n_drop) the ones with the highest labels (the
// lowest with drop_lowest) go to res.dropped_experts instead.
std::vector<std::size_t> dropOutliers(const SelectionConfig& cfg, const SelectionPlan& plan,
                                      SelectionResult& res, const Say& say) {
  const std::size_t n_expert = plan.n_expert;
  std::vector<std::size_t> kept(n_expert);
  std::iota(kept.begin(), kept.end(), std::size_t{0});
  if (plan.n_drop > 0) {
    std::vector<std::size_t> order = kept;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double la = res.expert_log_p[static_cast<Eigen::Index>(a)];
      const double lb = res.expert_log_p[static_cast<Eigen::Index>(b)];
      return cfg.drop_lowest ? la < lb : la > lb;
    });
    res.dropped_experts.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(plan.n_drop));
    std::sort(res.dropped_experts.begin(), res.dropped_experts.end());
    kept.clear();
    for (std::size_t i = 0; i < n_expert; ++i)
      if (!std::binary_search(res.dropped_experts.begin(), res.dropped_experts.end(), i))
        kept.push_back(i);
    say("dropped the " + std::to_string(plan.n_drop) + " of " + std::to_string(n_expert) +
        " expert trajectories with the " + (cfg.drop_lowest ? "lowest" : "highest") + " log-probability" +
        (cfg.drop_top_fraction > 0.0 ? " (drop_top_fraction " + fmt(cfg.drop_top_fraction) + ")"
                                     : std::string()));
  }
  return kept;
}

// Stage 4b: the trajectories of the ranked rows, kept experts first, then the first n_non
// non-experts; fills res.Y (expert labels, then noise labels from kNoiseStream), the noise
// interval, res.row_is_expert and res.row_source.
std::vector<StateTrajectory> labelledRows(const std::vector<StateTrajectory>& expert,
                                          const std::vector<StateTrajectory>& non_expert,
                                          const std::vector<std::size_t>& kept, std::size_t n_non,
                                          const SelectionConfig& cfg, SelectionResult& res,
                                          const Say& say) {
  const std::size_t rows = kept.size() + n_non;
  res.Y.resize(static_cast<Eigen::Index>(rows));
  std::vector<StateTrajectory> row_trajs;
  row_trajs.reserve(rows);
  std::vector<double> kept_labels;
  for (std::size_t i : kept) {
    res.Y[static_cast<Eigen::Index>(row_trajs.size())] =
        res.expert_log_p[static_cast<Eigen::Index>(i)];
    kept_labels.push_back(res.expert_log_p[static_cast<Eigen::Index>(i)]);
    row_trajs.push_back(expert[i]);
    res.row_is_expert.push_back(true);
    res.row_source.push_back(i);
  }
  if (n_non > 0) {
    const double mn = *std::min_element(kept_labels.begin(), kept_labels.end());
    if (cfg.noise_mode == NoiseMode::Paper) {
      res.noise_low = mn;
      res.noise_high = percentileLinear(kept_labels, cfg.noise_percentile);
    } else {
      res.noise_low = std::min(mn, 1.1 * mn);
      res.noise_high = std::max(mn, 1.1 * mn);
    }
    std::mt19937_64 rng(streamSeed(cfg.seed, kNoiseStream));
    for (std::size_t j = 0; j < n_non; ++j) {
      res.Y[static_cast<Eigen::Index>(row_trajs.size())] =
          res.noise_low + (res.noise_high - res.noise_low) * unitDouble(rng);
      row_trajs.push_back(non_expert[j]);
      res.row_is_expert.push_back(false);
      res.row_source.push_back(j);
    }
    say("non-expert labels uniform in [" + fmt(res.noise_low, 8) + ", " + fmt(res.noise_high, 8) +
        "] (" + toString(cfg.noise_mode) + ")");
  }
  return row_trajs;
}

// Stage 5: the feature expectations of every candidate on every row (res.X). Times itself as
// phase "features", whose time its progress line reports.
void candidateExpectations(const Normalizer& normalizer, const std::vector<StateTrajectory>& row_trajs,
                           const SelectionConfig& cfg, Eigen::Index d, SelectionResult& res,
                           const Say& say) {
  const auto t0 = Clock::now();
  const ExpectationOptions ranked = cfg.rankingExpectation();
  {
    const FeatureEvaluator all_features(res.candidates, static_cast<int>(d));
    res.X = featureExpectations(all_features, normalizer, row_trajs, ranked, cfg.threads);
  }
  const std::string kind = toString(ranked.kind);
  say("feature expectations (" +
      (cfg.ranking.expectation ? kind + " for the ranking, mu_e " + toString(cfg.expectation.kind) : kind) +
      ") of " + std::to_string(row_trajs.size()) + " trajectories x " +
      std::to_string(res.candidates.size()) + " candidates (" + fmt(phase(res, "features", t0), 3) +
      " s)");
}

// The proposed rule on one set of rows: the top k candidates by F (with @p counts: by count
// first), filtered by rankProposed() when heredity or redundancy is on (which may give fewer
// than k).
std::vector<int> proposedRule(const SelectionConfig& cfg, const std::vector<Monomial>& candidates,
                              const Eigen::VectorXd& scores, const Eigen::VectorXd& counts,
                              const Eigen::MatrixXd& X, std::size_t K, std::size_t k) {
  if (cfg.ranking.heredity || cfg.ranking.max_correlation < 1.0)
    return rankProposed(candidates, rankTopK(scores, counts, K), X, cfg.ranking, k);
  return rankTopK(scores, counts, k);
}

// Bootstrap selection frequency of every candidate (BootstrapOptions): the rows of X resampled
// with replacement, experts and non-experts apart, the F-test and proposedRule() on each.
Eigen::VectorXd bootstrapFrequency(const SelectionConfig& cfg, const SelectionResult& res, std::size_t K,
                                   std::size_t k) {
  std::vector<Eigen::Index> groups[2];
  for (Eigen::Index i = 0; i < res.X.rows(); ++i) groups[res.row_is_expert[static_cast<std::size_t>(i)] ? 0 : 1].push_back(i);
  std::mt19937_64 rng(streamSeed(cfg.bootstrap.seed, kBootstrapStream));
  Eigen::MatrixXd Xb(res.X.rows(), res.X.cols());
  Eigen::VectorXd Yb(res.X.rows());
  Eigen::VectorXd freq = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(K));
  for (int r = 0; r < cfg.bootstrap.resamples; ++r) {
    Eigen::Index row = 0;
    for (const auto& g : groups)
      for (std::size_t j = 0; j < g.size(); ++j, ++row) {
        const Eigen::Index src = g[uniformIndex(rng, g.size())];
        Xb.row(row) = res.X.row(src);
        Yb[row] = res.Y[src];
      }
    Eigen::VectorXd f = fRegression(Xb, Yb).f;
    for (Eigen::Index c = 0; c < f.size(); ++c)
      if (!std::isfinite(f[c])) f[c] = 0.0;  // a column constant on this resample ranks last
    for (int c : proposedRule(cfg, res.candidates, f, Eigen::VectorXd(), Xb, K, k)) freq[c] += 1.0;
  }
  return freq / static_cast<double>(cfg.bootstrap.resamples);
}

// Proposed mode: proposedRule() on all rows (with stability: fold counts first; with
// bootstrap.prefer: selection frequency first).
std::vector<int> proposedTerms(const SelectionConfig& cfg, std::size_t K, std::size_t k,
                               SelectionResult& res, const Say& say) {
  if (cfg.stability.enabled) {
    res.stability_counts = stabilityCounts(res.X, res.Y, cfg.stability);
    say("stability selection: " + std::to_string(cfg.stability.folds) + " folds, threshold " +
        fmt(cfg.stability.threshold));
  }
  std::vector<int> selected = proposedRule(cfg, res.candidates, res.all_scores, res.stability_counts, res.X, K, k);
  if (cfg.ranking.heredity || cfg.ranking.max_correlation < 1.0)
    say(std::string("ranking rules:") + (cfg.ranking.heredity ? " strong heredity" : "") +
        (cfg.ranking.max_correlation < 1.0 ? " redundancy |r| <= " + fmt(cfg.ranking.max_correlation) : "") +
        "; " + std::to_string(selected.size()) + " terms");
  if (cfg.bootstrap.resamples > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    res.selection_frequency = bootstrapFrequency(cfg, res, K, k);
    say("bootstrap: the selection rerun on " + std::to_string(cfg.bootstrap.resamples) +
        " resamples of the ranked trajectories (" + fmt(secondsSince(t0), 3) + " s)");
    if (cfg.bootstrap.prefer) {
      selected = proposedRule(cfg, res.candidates, res.all_scores, res.selection_frequency, res.X, K, k);
      say("bootstrap.prefer: candidates ranked by selection frequency, then F");
    }
  }
  return selected;
}

// Each term's bootstrap frequency (res.term_frequency), reported with a warning for the terms
// chosen in fewer than bootstrap.warn_below of the resamples.
void reportTermFrequency(const SelectionConfig& cfg, const std::vector<Monomial>& terms,
                         const std::vector<std::string>& names, SelectionResult& res, const Say& say) {
  if (res.selection_frequency.size() == 0) return;
  std::string line, unstable;
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const int c = res.selected[t];
    const double f = c >= 0 ? res.selection_frequency[c] : -1.0;
    res.term_frequency.push_back(f);
    const std::string e = terms[t].expr(names);
    line += (line.empty() ? "" : ", ") + e + " " + (f >= 0 ? fmt(f, 2) : std::string("-"));
    if (f >= 0 && f < cfg.bootstrap.warn_below) unstable += (unstable.empty() ? "" : ", ") + e + " " + fmt(f, 2);
  }
  say("selection frequency (bootstrap): " + line);
  if (!unstable.empty())
    say("warning: unstable selection: chosen in fewer than " + fmt(cfg.bootstrap.warn_below, 2) + " of the " +
        std::to_string(cfg.bootstrap.resamples) + " resamples: " + unstable +
        " (near-ties in the ranking; bootstrap.prefer: true selects the stable set)");
}

// Random mode: partial Fisher-Yates, the first k of a seeded shuffle of 0..K-1, in candidate
// order.
std::vector<int> randomTerms(std::size_t K, std::size_t k, uint64_t seed) {
  std::vector<int> perm(K);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < k; ++i) std::swap(perm[i], perm[i + uniformIndex(rng, K - i)]);
  std::vector<int> selected(perm.begin(), perm.begin() + static_cast<std::ptrdiff_t>(k));
  std::sort(selected.begin(), selected.end());
  return selected;
}

// Manual mode: the candidate index of each manual term, -1 for one that is not a candidate.
std::vector<int> manualTermIndices(const std::vector<Monomial>& candidates,
                                   const std::vector<Monomial>& manual_terms) {
  std::vector<int> selected;
  for (const Monomial& m : manual_terms) {
    const auto it = std::find(candidates.begin(), candidates.end(), m);
    selected.push_back(it == candidates.end() ? -1 : static_cast<int>(it - candidates.begin()));
  }
  return selected;
}

// The first k selected terms and their F (res.scores); a manual term outside the candidates
// gets the F of its own column.
std::vector<Monomial> scoreTerms(std::size_t k, const SelectionConfig& cfg, const SelectionPlan& plan,
                                 const Normalizer& normalizer,
                                 const std::vector<StateTrajectory>& row_trajs, SelectionResult& res,
                                 const Say& say) {
  std::vector<Monomial> terms;
  std::vector<Monomial> outside;  // manual terms that are not candidates
  for (std::size_t t = 0; t < k; ++t) {
    const int c = res.selected[t];
    terms.push_back(c >= 0 ? res.candidates[static_cast<std::size_t>(c)] : plan.manual_terms[t]);
    if (c < 0) outside.push_back(plan.manual_terms[t]);
  }
  Eigen::VectorXd outside_f;
  if (!outside.empty()) {
    const FeatureEvaluator ev(outside, static_cast<int>(plan.d));
    outside_f = fRegression(featureExpectations(ev, normalizer, row_trajs, cfg.rankingExpectation(),
                                                cfg.threads),
                            res.Y)
                    .f;
    say(std::to_string(outside.size()) + " manual term(s) of degree > max_degree " +
        std::to_string(cfg.max_degree) + " are not candidates; their F is computed separately");
  }
  for (std::size_t t = 0, o = 0; t < k; ++t)
    res.scores.push_back(res.selected[t] >= 0 ? res.all_scores[res.selected[t]]
                                              : outside_f[static_cast<Eigen::Index>(o++)]);
  return terms;
}

// Stage 6: the F-test of every candidate (every mode: res.all_scores, res.all_pvalues), the
// terms by cfg.mode (res.selected) and each term's F (res.scores). Returns the terms in rank
// order.
std::vector<Monomial> rankTerms(const SelectionConfig& cfg, const SelectionPlan& plan,
                                const Normalizer& normalizer,
                                const std::vector<StateTrajectory>& row_trajs, SelectionResult& res,
                                const Say& say) {
  const FTestResult ft = fRegression(res.X, res.Y);
  res.all_scores = ft.f;
  res.all_pvalues = ft.p_value;
  if (cfg.stability.enabled && cfg.mode != SelectionMode::Proposed)
    say("stability selection ranks candidates; mode " + toString(cfg.mode) + " does not rank, skipped");
  switch (cfg.mode) {
    case SelectionMode::Proposed:
      res.selected = proposedTerms(cfg, plan.K, plan.k, res, say);
      break;
    case SelectionMode::Linear:  // candidateMonomials() lists z_0..z_{d-1} first
      for (Eigen::Index j = 0; j < plan.d; ++j) res.selected.push_back(static_cast<int>(j));
      break;
    case SelectionMode::Random:
      res.selected = randomTerms(plan.K, plan.k, streamSeed(cfg.seed, kRandomTermStream));
      break;
    case SelectionMode::Manual:
      res.selected = manualTermIndices(res.candidates, plan.manual_terms);
      break;
  }
  const std::size_t k = std::min(plan.k, res.selected.size());  // the ranking rules may find fewer
  std::vector<Monomial> terms = scoreTerms(k, cfg, plan, normalizer, row_trajs, res, say);
  reportTermFrequency(cfg, terms, plan.names, res, say);
  return terms;
}

// Stage 7: the per-term statistics (res.feature_scale) and the initial weights: given,
// informed (uniform when no non-expert trajectory is used) or uniform from kWeightStream.
Eigen::VectorXd initialWeights(const std::vector<Monomial>& terms, const Normalizer& normalizer,
                               const std::vector<StateTrajectory>& expert,
                               const std::vector<StateTrajectory>& used_non_expert,
                               const SelectionConfig& cfg, Eigen::Index d, SelectionResult& res,
                               const Say& say) {
  const std::size_t k = terms.size();
  Eigen::VectorXd w(static_cast<Eigen::Index>(k));
  const FeatureEvaluator term_features(terms, static_cast<int>(d));
  const TermStatistics stats = termStatistics(term_features, normalizer, expert, used_non_expert);
  res.feature_scale = stats.pooled_std;
  InitWeightsMode init = cfg.init_weights;
  if (init == InitWeightsMode::Informed && used_non_expert.empty()) {
    say("init_weights: informed needs non-expert trajectories and none are used; falling back to uniform");
    init = InitWeightsMode::Uniform;
  }
  if (init == InitWeightsMode::Given) {
    for (std::size_t i = 0; i < k; ++i) w[static_cast<Eigen::Index>(i)] = cfg.initial_weights[i];
  } else if (init == InitWeightsMode::Informed) {
    w = informedWeights(stats, cfg.init_gap);
    say("initial weights: informed (one feature-matching step from the non-expert states, reward gap " +
        fmt(cfg.init_gap) + " per state)");
  } else {
    std::mt19937_64 rng(streamSeed(cfg.seed, kWeightStream));
    for (std::size_t i = 0; i < k; ++i)
      w[static_cast<Eigen::Index>(i)] = -1.0 + 2.0 * unitDouble(rng);
  }
  return w;
}

// Stage 8: the RewardModel (res.model) and mu_e over the kept expert trajectories.
void assembleModel(const std::string& task, const std::vector<std::string>& names,
                   const Normalizer& normalizer, const std::vector<Monomial>& terms,
                   const Eigen::VectorXd& w, const std::vector<StateTrajectory>& expert,
                   const std::vector<std::size_t>& kept, const SelectionConfig& cfg,
                   SelectionResult& res) {
  res.model = RewardModel(task, names, normalizer, terms, w);
  std::vector<StateTrajectory> kept_trajs;
  kept_trajs.reserve(kept.size());
  for (std::size_t i : kept) kept_trajs.push_back(expert[i]);
  res.expert_feature_expectations = meanFeatureExpectation(
      res.model.features(), res.model.normalizer(), kept_trajs, cfg.expectation, cfg.threads);
}

// The closing progress line: the first five terms with their F.
void saySelected(const SelectionConfig& cfg, const SelectionResult& res, const Say& say) {
  const std::size_t k = res.scores.size();
  std::string msg = "selected " + std::to_string(k) + " of " + std::to_string(res.candidates.size()) +
                    " (" + toString(cfg.mode) + "):";
  for (std::size_t i = 0; i < k && i < 5; ++i)
    msg += " " + res.model.termExpr(static_cast<int>(i)) + " (F " + fmt(res.scores[i]) + ")";
  if (k > 5) msg += " ...";
  say(msg);
}

}  // namespace

SelectionResult selectFeatures(const std::vector<StateTrajectory>& expert,
                               const std::vector<StateTrajectory>& non_expert,
                               const std::vector<std::string>& state_names, const std::string& task,
                               const SelectionConfig& cfg,
                               const std::function<void(const std::string&)>& progress) {
  const auto t_total = Clock::now();
  const Say say{progress};
  SelectionResult res;

  auto t0 = Clock::now();
  SelectionPlan plan = checkInputs(expert, non_expert, state_names, cfg, say);
  planTerms(cfg, plan, res, say);
  phase(res, "validate", t0);

  t0 = Clock::now();
  const std::vector<StateTrajectory> used_non_expert(
      non_expert.begin(), non_expert.begin() + static_cast<std::ptrdiff_t>(plan.n_non));
  const Normalizer normalizer = fitSelectionNormalizer(expert, used_non_expert, cfg, plan.d, say);
  std::vector<StateTrajectory> normalized = normalizeAll(normalizer, expert);
  phase(res, "normalize", t0);

  t0 = Clock::now();
  expertLabels(std::move(normalized), cfg, plan.d, res, say);
  phase(res, "labels", t0);

  const std::vector<std::size_t> kept = dropOutliers(cfg, plan, res, say);
  const std::vector<StateTrajectory> row_trajs =
      labelledRows(expert, non_expert, kept, plan.n_non, cfg, res, say);
  candidateExpectations(normalizer, row_trajs, cfg, plan.d, res, say);  // phase "features"

  t0 = Clock::now();
  const std::vector<Monomial> terms = rankTerms(cfg, plan, normalizer, row_trajs, res, say);
  phase(res, "rank", t0);

  t0 = Clock::now();
  const Eigen::VectorXd w =
      initialWeights(terms, normalizer, expert, used_non_expert, cfg, plan.d, res, say);
  assembleModel(task, plan.names, normalizer, terms, w, expert, kept, cfg, res);
  phase(res, "model", t0);
  saySelected(cfg, res, say);
  res.phase_seconds.emplace_back("total", secondsSince(t_total));
  return res;
}

}  // namespace treward::core
