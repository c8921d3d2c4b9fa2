// The whole feature selection: planted driver, noise labels, stability, outliers, config,
// bad input.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>


#include "selection_test_util.h"
#include "treward/core/f_test.h"
#include "treward/core/selection.h"

using namespace treward;
using namespace treward::core;

namespace {

constexpr int kDim = 4;
constexpr int kDriver = 3;  // the state dimension whose spread differs between trajectories

// Expert trajectories whose KDE log-probability is driven by one monomial: in trajectory i the
// state component kDriver has standard deviation sigma_i (shuffled over i), the others are
// iid N(0, 1). Trajectories with a small spread stay in the dense core of the state
// distribution, so log P(tau) falls with sum_t z_3^2: candidate s3^2 must rank first.
std::vector<StateTrajectory> plantedExperts(int n, int T, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd;
  std::vector<double> sigma;
  for (int i = 0; i < n; ++i) sigma.push_back(0.4 + 1.6 * i / (n - 1));
  std::shuffle(sigma.begin(), sigma.end(), rng);
  std::vector<StateTrajectory> out;
  for (int i = 0; i < n; ++i) {
    StateTrajectory tr(T, kDim);
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < kDim; ++j) tr(t, j) = (j == kDriver ? sigma[i] : 1.0) * nd(rng) + j;
    out.push_back(tr);
  }
  return out;
}

std::vector<StateTrajectory> noiseTrajectories(int n, int T, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<StateTrajectory> out;
  for (int i = 0; i < n; ++i) out.push_back(test::smoothTrajectory(rng, T, kDim, 0.5) * 2.0);
  return out;
}

int candidateIndex(const std::vector<Monomial>& cands, std::vector<int> factors) {
  const Monomial m = Monomial::fromFactors(factors);
  for (std::size_t i = 0; i < cands.size(); ++i)
    if (cands[i] == m) return static_cast<int>(i);
  return -1;
}

SelectionConfig smallConfig(int k = 5) {
  SelectionConfig c = SelectionConfig::preset(SelectionPreset::Paper);  // these tests check the paper's rules
  c.num_features = k;
  return c;
}

const std::vector<std::string> kNames = {"a", "b", "c", "d"};

}  // namespace

TEST(Selection, PlantedMonomialRanksFirst) {
  const auto experts = plantedExperts(16, 120, 31);
  for (const LabelMode mode : {LabelMode::Joint, LabelMode::Marginal}) {
    SelectionConfig cfg = smallConfig(5);
    cfg.label_mode = mode;
    const SelectionResult r = selectFeatures(experts, {}, kNames, "planted", cfg);
    const int driver = candidateIndex(r.candidates, {kDriver, kDriver});
    ASSERT_GE(driver, 0);
    ASSERT_EQ(r.selected.size(), 5u);
    EXPECT_EQ(r.selected[0], driver) << toString(mode) << ": first is " << r.model.termExpr(0);
    EXPECT_EQ(r.model.termExpr(0), "d^2");
    // the labels really follow the driver (the sign differs: in marginal mode wide trajectories
    // are improbable; in joint mode log P(s_t, s_t+1) - log P(s_t) of the KDE, whose self-term
    // dominates at outlying points, grows with the spread)
    const Eigen::VectorXd x = r.X.col(driver);
    const double corr = ((x.array() - x.mean()) * (r.Y.array() - r.Y.mean())).sum() /
                        std::sqrt((x.array() - x.mean()).square().sum() *
                                  (r.Y.array() - r.Y.mean()).square().sum());
    EXPECT_GT(std::abs(corr), 0.85) << toString(mode);
    if (mode == LabelMode::Marginal) {
      EXPECT_LT(corr, 0.0);
    }
  }
}

TEST(Selection, ResultIsConsistent) {
  const auto experts = plantedExperts(12, 80, 32);
  const auto others = noiseTrajectories(5, 60, 33);
  SelectionConfig cfg = smallConfig(6);
  cfg.expectation.kind = ExpectationKind::Discounted;
  std::vector<std::string> messages;
  const SelectionResult r = selectFeatures(experts, others, kNames, "consistency", cfg,
                                           [&](const std::string& m) { messages.push_back(m); });
  EXPECT_FALSE(messages.empty());
  EXPECT_EQ(r.candidates_evaluated, 34u);  // d = 4, degree <= 3
  ASSERT_EQ(r.X.rows(), 17);
  ASSERT_EQ(r.X.cols(), 34);
  ASSERT_EQ(r.row_is_expert.size(), 17u);
  for (int i = 0; i < 17; ++i) EXPECT_EQ(r.row_is_expert[i], i < 12);
  EXPECT_EQ(r.row_source[12], 0u);
  EXPECT_EQ(r.model.numTerms(), 6);
  EXPECT_EQ(r.model.task(), "consistency");
  EXPECT_EQ(r.model.stateNames(), kNames);
  // the normalizer is fitted on the expert states
  RowMatrixXd all(12 * 80, kDim);
  for (int i = 0; i < 12; ++i) all.middleRows(i * 80, 80) = experts[i];
  const Normalizer nz = Normalizer::fit(all, NormalizerKind::ZScore);
  EXPECT_LT((r.model.normalizer().offset() - nz.offset()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.model.normalizer().scale() - nz.scale()).cwiseAbs().maxCoeff(), 1e-12);
  // F-test of the stored X, Y; scores and terms of the selected candidates, best first
  const FTestResult ft = fRegression(r.X, r.Y);
  EXPECT_LT((ft.f - r.all_scores).cwiseAbs().maxCoeff(), 1e-9 * r.all_scores.maxCoeff());
  for (int t = 0; t < 6; ++t) {
    EXPECT_EQ(r.model.monomials()[t], r.candidates[r.selected[t]]);
    EXPECT_EQ(r.scores[t], r.all_scores[r.selected[t]]);
    if (t) {
      EXPECT_GE(r.scores[t - 1], r.scores[t]);
    }
  }
  // no unselected candidate beats the last selected one
  std::vector<bool> is_sel(34, false);
  for (int c : r.selected) is_sel[c] = true;
  for (int c = 0; c < 34; ++c)
    if (!is_sel[c]) {
      EXPECT_LE(r.all_scores[c], r.scores.back());
    }
  // mu_e = mean of the expert rows of X at the selected columns (same expectation options)
  ASSERT_EQ(r.expert_feature_expectations.size(), 6);
  for (int t = 0; t < 6; ++t) {
    const double want = r.X.col(r.selected[t]).head(12).mean();
    EXPECT_NEAR(r.expert_feature_expectations[t], want, 1e-12 * std::max(1.0, std::abs(want)));
  }
  // initial weights in [-1, 1], seeded
  EXPECT_LE(r.model.weights().cwiseAbs().maxCoeff(), 1.0);
  const SelectionResult again = selectFeatures(experts, others, kNames, "consistency", cfg);
  EXPECT_EQ(again.model.weights(), r.model.weights());
  EXPECT_EQ(again.Y, r.Y);
  EXPECT_EQ(again.selected, r.selected);
  cfg.seed = 1;
  const SelectionResult other_seed = selectFeatures(experts, others, kNames, "consistency", cfg);
  EXPECT_NE(other_seed.model.weights(), r.model.weights());
  EXPECT_EQ(other_seed.Y.head(12), r.Y.head(12));  // expert labels do not depend on the seed
  EXPECT_NE(other_seed.Y.tail(5), r.Y.tail(5));    // noise labels do
}

TEST(Selection, NoiseLabelRanges) {
  const auto experts = plantedExperts(20, 60, 34);
  const auto others = noiseTrajectories(30, 40, 35);
  SelectionConfig cfg = smallConfig(3);
  const SelectionResult paper = selectFeatures(experts, others, {}, "noise", cfg);
  const Eigen::VectorXd ye = paper.Y.head(20), yn = paper.Y.tail(30);
  const std::vector<double> ev(ye.data(), ye.data() + 20);
  std::vector<double> sorted = ev;
  std::sort(sorted.begin(), sorted.end());
  // numpy's linear 10th percentile of 20 values: position 1.9
  const double p10 = sorted[1] + 0.9 * (sorted[2] - sorted[1]);
  EXPECT_NEAR(paper.noise_low, sorted[0], 1e-12);
  EXPECT_NEAR(paper.noise_high, p10, 1e-9 * std::abs(p10));
  EXPECT_GE(yn.minCoeff(), sorted[0]);
  EXPECT_LE(yn.maxCoeff(), p10);
  EXPECT_GT(yn.maxCoeff() - yn.minCoeff(), 0.5 * (p10 - sorted[0]));  // really spread out

  cfg.noise_mode = NoiseMode::Code;
  const SelectionResult code = selectFeatures(experts, others, {}, "noise", cfg);
  const double mn = sorted[0];
  ASSERT_LT(mn, 0.0);  // log-probabilities of whole trajectories are negative here
  // [1.1 min, min]: below every expert label
  EXPECT_NEAR(code.noise_low, 1.1 * mn, 1e-9 * std::abs(mn));
  EXPECT_NEAR(code.noise_high, mn, 1e-9 * std::abs(mn));
  EXPECT_GE(code.Y.tail(30).minCoeff(), 1.1 * mn);
  EXPECT_LE(code.Y.tail(30).maxCoeff(), mn);

  cfg.num_non_expert = 7;
  const SelectionResult seven = selectFeatures(experts, others, {}, "noise", cfg);
  EXPECT_EQ(seven.X.rows(), 27);
  cfg.num_non_expert = 0;
  EXPECT_EQ(selectFeatures(experts, others, {}, "noise", cfg).X.rows(), 20);
  cfg.num_non_expert = 100;  // more than given: clamped with a message
  std::string msgs;
  const SelectionResult all = selectFeatures(experts, others, {}, "noise", cfg,
                                             [&](const std::string& m) { msgs += m + "\n"; });
  EXPECT_EQ(all.X.rows(), 50);
  EXPECT_NE(msgs.find("only 30 non-expert"), std::string::npos) << msgs;
}

TEST(Selection, PercentileMatchesNumpy) {
  const test::Csv vals = test::readCsv("percentile_values.csv");
  const test::Csv expected = test::readCsv("percentile.csv");
  const std::vector<double> v(vals.data.data(), vals.data.data() + vals.data.rows());
  for (Eigen::Index i = 0; i < expected.data.rows(); ++i)
    EXPECT_NEAR(percentileLinear(v, expected.data(i, 0)), expected.data(i, 1), 1e-12)
        << "q = " << expected.data(i, 0);
  EXPECT_THROW(percentileLinear({}, 10), std::invalid_argument);
  EXPECT_THROW(percentileLinear(v, 101), std::invalid_argument);
}

TEST(Selection, TopKTieBreak) {
  Eigen::VectorXd s(6);
  s << 1.0, 5.0, 3.0, 5.0, 0.0, 3.0;
  EXPECT_EQ(rankTopK(s, Eigen::VectorXd(), 4), (std::vector<int>{1, 3, 2, 5}));
  Eigen::VectorXd counts(6);
  counts << 10, 2, 7, 7, 7, 0;
  EXPECT_EQ(rankTopK(s, counts, 4), (std::vector<int>{0, 3, 2, 4}));
  EXPECT_EQ(rankTopK(s, Eigen::VectorXd(), 100).size(), 6u);
}

TEST(Selection, StabilityIsDeterministicAndKeepsTheDriver) {
  const auto experts = plantedExperts(30, 60, 36);
  SelectionConfig cfg = smallConfig(4);
  cfg.stability.enabled = true;
  cfg.stability.threshold = 0.6;
  const SelectionResult a = selectFeatures(experts, {}, kNames, "stability", cfg);
  const SelectionResult b = selectFeatures(experts, {}, kNames, "stability", cfg);
  ASSERT_EQ(a.stability_counts.size(), 34);
  EXPECT_EQ(a.stability_counts, b.stability_counts);
  EXPECT_EQ(a.selected, b.selected);
  EXPECT_GE(a.stability_counts.minCoeff(), 0.0);
  EXPECT_LE(a.stability_counts.maxCoeff(), 10.0);
  const int driver = candidateIndex(a.candidates, {kDriver, kDriver});
  EXPECT_EQ(a.stability_counts[driver], 10.0);  // it is the best in every fold
  EXPECT_EQ(a.selected[0], driver);
  // ranked by count, then F
  for (std::size_t t = 1; t < a.selected.size(); ++t) {
    const int p = a.selected[t - 1], c = a.selected[t];
    EXPECT_TRUE(
        a.stability_counts[p] > a.stability_counts[c] ||
        (a.stability_counts[p] == a.stability_counts[c] && a.all_scores[p] >= a.all_scores[c]));
  }
  // the split depends on the seed, not on anything else
  StabilityOptions o = cfg.stability;
  const Eigen::VectorXd c42 = stabilityCounts(a.X, a.Y, o);
  EXPECT_EQ(c42, a.stability_counts);
  o.folds = 31;  // more folds than rows
  EXPECT_THROW(stabilityCounts(a.X, a.Y, o), std::invalid_argument);
}

TEST(Selection, DropTopOutliers) {
  const auto experts = plantedExperts(15, 50, 37);
  SelectionConfig cfg = smallConfig(3);
  cfg.drop_top_outliers = 4;
  const SelectionResult r = selectFeatures(experts, {}, {}, "outliers", cfg);
  ASSERT_EQ(r.dropped_experts.size(), 4u);
  EXPECT_EQ(r.X.rows(), 11);
  EXPECT_EQ(r.expert_log_p.size(), 15);
  double lowest_dropped = INFINITY;
  for (std::size_t i : r.dropped_experts)
    lowest_dropped = std::min(lowest_dropped, r.expert_log_p[static_cast<Eigen::Index>(i)]);
  EXPECT_LE(r.Y.maxCoeff(), lowest_dropped);
  for (std::size_t src : r.row_source)
    EXPECT_FALSE(std::binary_search(r.dropped_experts.begin(), r.dropped_experts.end(), src));
  cfg.drop_top_outliers = 13;
  EXPECT_THROW(selectFeatures(experts, {}, {}, "outliers", cfg), std::invalid_argument);

  // the same as a share: round(0.27 x 15) = 4, the same trajectories
  cfg.drop_top_outliers = 0;
  cfg.drop_top_fraction = 0.27;
  std::string msgs;
  const SelectionResult f = selectFeatures(experts, {}, {}, "outliers", cfg,
                                           [&](const std::string& m) { msgs += m + "\n"; });
  EXPECT_EQ(f.dropped_experts, r.dropped_experts);
  EXPECT_EQ(f.X, r.X);
  EXPECT_NE(msgs.find("dropped the 4 of 15 expert trajectories"), std::string::npos) << msgs;
  // a share rounds down to none on a small set, and a share leaving fewer than 3 is refused
  cfg.drop_top_fraction = 0.03;  // round(0.45) = 0
  EXPECT_TRUE(selectFeatures(experts, {}, {}, "outliers", cfg).dropped_experts.empty());
  cfg.drop_top_fraction = 0.9;  // 14 of 15
  try {
    selectFeatures(experts, {}, {}, "outliers", cfg);
    ADD_FAILURE() << "a share leaving 1 expert trajectory was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drop_top_fraction = 0.9 (14 trajectories)"), std::string::npos)
        << e.what();
  }
  // a count and a share together, or a share outside [0, 1), are config errors
  cfg.drop_top_fraction = 0.2;
  cfg.drop_top_outliers = 2;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
  cfg.drop_top_outliers = 0;
  cfg.drop_top_fraction = 1.0;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
  cfg.drop_top_fraction = -0.1;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);

  // drop_side: lowest drops the other end (the authors' rule on Ant): the 4 lowest labels go,
  // every kept expert label is above every dropped one.
  cfg.drop_top_fraction = 0.0;
  cfg.drop_top_outliers = 4;
  cfg.drop_lowest = true;
  msgs.clear();
  const SelectionResult lo = selectFeatures(experts, {}, {}, "outliers", cfg,
                                            [&](const std::string& m) { msgs += m + "\n"; });
  ASSERT_EQ(lo.dropped_experts.size(), 4u);
  double highest_dropped = -INFINITY;
  for (std::size_t i : lo.dropped_experts) {
    highest_dropped = std::max(highest_dropped, lo.expert_log_p[static_cast<Eigen::Index>(i)]);
    EXPECT_FALSE(std::binary_search(r.dropped_experts.begin(), r.dropped_experts.end(), i)) << i;
  }
  EXPECT_GE(lo.Y.minCoeff(), highest_dropped);
  EXPECT_NE(msgs.find("with the lowest log-probability"), std::string::npos) << msgs;
}

// ranking.expectation: mean. Experts whose states are iid draws of one distribution and whose
// lengths differ (40..160): the KDE labels (sums of log P over the states) follow the length, so
// in the sum form the top candidate is one whose trajectory sum follows the length too. Ranked
// on per-state means, no candidate carries the length; mu_e keeps the sum form.
TEST(Selection, RankingOnPerStateMeans) {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> nd;
  std::vector<int> lengths;
  for (int i = 0; i < 14; ++i) lengths.push_back(40 + 120 * i / 13);
  std::shuffle(lengths.begin(), lengths.end(), rng);
  std::vector<StateTrajectory> experts;
  for (int T : lengths) {
    StateTrajectory tr(T, kDim);
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < kDim; ++j) tr(t, j) = nd(rng) + j;
    experts.push_back(tr);
  }
  Eigen::VectorXd len(14);
  for (int i = 0; i < 14; ++i) len[i] = lengths[static_cast<std::size_t>(i)];
  auto corrWithLength = [&](const Eigen::VectorXd& x) {
    const Eigen::ArrayXd a = x.array() - x.mean(), b = len.array() - len.mean();
    return (a * b).sum() / std::sqrt(a.square().sum() * b.square().sum());
  };
  SelectionConfig cfg = smallConfig(3);
  cfg.label_mode = LabelMode::Marginal;
  const SelectionResult by_sum = selectFeatures(experts, {}, kNames, "length", cfg);
  EXPECT_GT(std::abs(corrWithLength(by_sum.Y)), 0.95);  // the labels follow the length
  EXPECT_GT(std::abs(corrWithLength(by_sum.X.col(by_sum.selected[0]))), 0.9)
      << by_sum.model.termExpr(0);

  cfg.ranking.expectation = ExpectationKind::Mean;
  std::string msgs;
  const SelectionResult by_mean = selectFeatures(experts, {}, kNames, "length", cfg,
                                                 [&](const std::string& m) { msgs += m + "\n"; });
  EXPECT_NE(msgs.find("feature expectations (mean for the ranking, mu_e sum)"), std::string::npos) << msgs;
  EXPECT_EQ(by_mean.Y, by_sum.Y);  // the same labels
  // X holds per-state means: the sum form divided by each trajectory's length
  for (int c : {0, 5, 20})
    for (int i = 0; i < 14; ++i)
      EXPECT_NEAR(by_mean.X(i, c), by_sum.X(i, c) / len[i], 1e-9 * (1.0 + std::abs(by_sum.X(i, c))));
  // no candidate's per-state mean carries the length: the median |r| with it is small, and the
  // best F (a chance correlation with the labels) is far below the sum form's
  std::vector<double> r_len;
  for (Eigen::Index c = 0; c < by_mean.X.cols(); ++c) r_len.push_back(std::abs(corrWithLength(by_mean.X.col(c))));
  std::nth_element(r_len.begin(), r_len.begin() + r_len.size() / 2, r_len.end());
  EXPECT_LT(r_len[r_len.size() / 2], 0.4);
  EXPECT_LT(by_mean.all_scores.maxCoeff(), 0.1 * by_sum.all_scores.maxCoeff())
      << by_mean.all_scores.maxCoeff() << " vs " << by_sum.all_scores.maxCoeff();
  EXPECT_NE(by_mean.selected[0], by_sum.selected[0]);
  // mu_e: the sum form over the expert trajectories, whatever the ranking used
  const Eigen::VectorXd mu_sum = meanFeatureExpectation(
      by_mean.model.features(), by_mean.model.normalizer(), experts, cfg.expectation, 1);
  EXPECT_LT((by_mean.expert_feature_expectations - mu_sum).cwiseAbs().maxCoeff(),
            1e-9 * (1.0 + mu_sum.cwiseAbs().maxCoeff()));
  EXPECT_EQ(cfg.rankingExpectation().kind, ExpectationKind::Mean);
  EXPECT_EQ(cfg.rankingExpectation().gamma, cfg.expectation.gamma);
}

TEST(Selection, ClampsKAndUsesGivenWeights) {
  const auto experts = plantedExperts(6, 40, 38);
  SelectionConfig cfg = smallConfig(500);
  std::string msgs;
  const SelectionResult r = selectFeatures(experts, {}, {}, "clamp", cfg,
                                           [&](const std::string& m) { msgs += m + "\n"; });
  EXPECT_EQ(r.model.numTerms(), 34);
  EXPECT_NE(msgs.find("exceeds the 34 candidates"), std::string::npos) << msgs;
  cfg.num_features = 3;
  cfg.init_weights = InitWeightsMode::Given;
  cfg.initial_weights = {0.5, -2.0, 3.0};
  const SelectionResult g = selectFeatures(experts, {}, {}, "given", cfg);
  EXPECT_EQ(g.model.weights(), Eigen::Vector3d(0.5, -2.0, 3.0));
  EXPECT_EQ(g.model.stateNames(), defaultStateNames(kDim));
  cfg.initial_weights = {1.0, 2.0};
  EXPECT_THROW(selectFeatures(experts, {}, {}, "given", cfg), std::invalid_argument);
}

TEST(Selection, BadInputIsRejected) {
  const auto experts = plantedExperts(5, 30, 39);
  const SelectionConfig cfg = smallConfig(3);
  auto message = [&](const std::vector<StateTrajectory>& e, const std::vector<StateTrajectory>& ne,
                     const SelectionConfig& c, const std::vector<std::string>& names = {}) {
    try {
      selectFeatures(e, ne, names, "bad", c);
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string("<no error>");
  };
  EXPECT_NE(message({experts[0], experts[1]}, {}, cfg).find("at least 3 expert"),
            std::string::npos);
  auto ragged = experts;
  ragged[2] = StateTrajectory::Ones(30, 5);
  EXPECT_NE(message(ragged, {}, cfg).find("expert trajectory 2 has 5 state dimensions"),
            std::string::npos);
  auto nan = experts;
  nan[1](5, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(nan, {}, cfg).find("expert trajectory 1, step 5, dimension 2: value is NaN"),
            std::string::npos)
      << message(nan, {}, cfg);
  auto inf = noiseTrajectories(2, 10, 1);
  inf[1](3, 0) = INFINITY;
  EXPECT_NE(message(experts, inf, cfg).find("non-expert trajectory 1, step 3, dimension 0"),
            std::string::npos);
  auto empty = experts;
  empty[4] = StateTrajectory(0, kDim);
  EXPECT_NE(message(empty, {}, cfg).find("expert trajectory 4 has no states"), std::string::npos);
  SelectionConfig k0 = cfg;
  k0.num_features = 0;
  EXPECT_NE(message(experts, {}, k0).find("num_features"), std::string::npos);
  EXPECT_NE(message(experts, {}, cfg, {"a", "b"}).find("2 state names for 4"), std::string::npos);
}

// Bootstrap stability (selection.bootstrap): every candidate's selection frequency under
// resampling of the ranked trajectories, reported per term, reproducible for a seed, and the
// stable set on request.
TEST(Selection, BootstrapFrequenciesArePerTermReproducibleAndPreferable) {
  const auto experts = plantedExperts(16, 120, 31);
  SelectionConfig cfg = smallConfig(5);
  cfg.bootstrap.resamples = 40;
  cfg.bootstrap.warn_below = 1.0;  // any term not chosen in every resample is reported
  std::string msgs;
  const SelectionResult r =
      selectFeatures(experts, {}, kNames, "planted", cfg, [&](const std::string& m) { msgs += m + "\n"; });
  ASSERT_EQ(r.selection_frequency.size(), static_cast<Eigen::Index>(r.candidates.size()));
  EXPECT_GE(r.selection_frequency.minCoeff(), 0.0);
  EXPECT_LE(r.selection_frequency.maxCoeff(), 1.0);
  // each resample selects k terms (no heredity here): the frequencies sum to k
  EXPECT_NEAR(r.selection_frequency.sum(), 5.0, 1e-9);
  ASSERT_EQ(r.term_frequency.size(), r.selected.size());
  for (std::size_t t = 0; t < r.selected.size(); ++t)
    EXPECT_EQ(r.term_frequency[t], r.selection_frequency[r.selected[t]]);
  // the planted driver's square ranks first in the full data and in nearly every resample
  const int driver = candidateIndex(r.candidates, {kDriver, kDriver});
  ASSERT_EQ(r.selected[0], driver);
  EXPECT_GE(r.selection_frequency[driver], 0.9);
  EXPECT_NE(msgs.find("selection frequency (bootstrap): "), std::string::npos) << msgs;
  const bool any_below = *std::min_element(r.term_frequency.begin(), r.term_frequency.end()) < 1.0;
  EXPECT_EQ(msgs.find("warning: unstable selection") != std::string::npos, any_below) << msgs;
  // the same seed gives the same frequencies; another seed other resamples
  const SelectionResult again = selectFeatures(experts, {}, kNames, "planted", cfg);
  EXPECT_EQ(again.selection_frequency, r.selection_frequency);
  SelectionConfig other = cfg;
  other.bootstrap.seed = 5;
  EXPECT_NE(selectFeatures(experts, {}, kNames, "planted", other).selection_frequency, r.selection_frequency);
  // prefer: the terms are the candidates with the highest frequencies (ties: higher F)
  SelectionConfig pref = cfg;
  pref.bootstrap.prefer = true;
  const SelectionResult p = selectFeatures(experts, {}, kNames, "planted", pref);
  EXPECT_EQ(p.selection_frequency, r.selection_frequency);  // measured on the F ranking
  std::vector<double> sorted(r.selection_frequency.data(), r.selection_frequency.data() + r.selection_frequency.size());
  std::sort(sorted.rbegin(), sorted.rend());
  for (std::size_t t = 0; t < p.term_frequency.size(); ++t) EXPECT_EQ(p.term_frequency[t], sorted[t]) << t;
  // off: nothing measured; prefer without resamples is a config error
  SelectionConfig off = cfg;
  off.bootstrap.resamples = 0;
  EXPECT_EQ(selectFeatures(experts, {}, kNames, "planted", off).selection_frequency.size(), 0);
  off.bootstrap.prefer = true;
  EXPECT_THROW(off.validate(), std::invalid_argument);
}
