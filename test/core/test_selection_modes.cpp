// Selection modes (baselines): linear, random, manual, and that proposed is unchanged; the
// rest of the pipeline (normalizer, labels, mu_e, initial weights) is shared by every mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <unistd.h>


#include "model_helpers.h"
#include "selection_test_util.h"
#include "treward/core/f_test.h"
#include "treward/core/selection.h"

using namespace treward;
using namespace treward::core;
using treward::test::errorOf;

namespace {

constexpr int kDim = 4;
const std::vector<std::string> kNames = {"a", "b", "c", "d"};

std::vector<StateTrajectory> experts(int n = 8, int T = 40, uint64_t seed = 51) {
  std::mt19937_64 rng(seed);
  std::vector<StateTrajectory> out;
  for (int i = 0; i < n; ++i) out.push_back(test::smoothTrajectory(rng, T, kDim, 0.8));
  return out;
}

std::vector<StateTrajectory> others(int n = 3, int T = 30, uint64_t seed = 52) {
  std::mt19937_64 rng(seed);
  std::vector<StateTrajectory> out;
  for (int i = 0; i < n; ++i) out.push_back(test::smoothTrajectory(rng, T, kDim, 0.3) * 1.5);
  return out;
}

SelectionConfig modeConfig(SelectionMode mode, int k = 5) {
  SelectionConfig c = SelectionConfig::preset(SelectionPreset::Paper);  // the paper's rules
  c.mode = mode;
  c.num_features = k;
  return c;
}

// mu_e must be the mean of the expert rows of X at the terms' columns (same options in all modes)
void expectMuEFromX(const SelectionResult& r, std::size_t n_expert) {
  ASSERT_EQ(r.expert_feature_expectations.size(), r.model.numTerms());
  for (int t = 0; t < r.model.numTerms(); ++t) {
    const int c = r.selected[static_cast<std::size_t>(t)];
    if (c < 0) continue;
    const double want = r.X.col(c).head(static_cast<Eigen::Index>(n_expert)).mean();
    EXPECT_NEAR(r.expert_feature_expectations[t], want, 1e-12 * std::max(1.0, std::abs(want)))
        << "term " << t;
  }
}

}  // namespace

TEST(SelectionModes, ParseAndPrint) {
  for (const SelectionMode m : {SelectionMode::Proposed, SelectionMode::Linear,
                                SelectionMode::Random, SelectionMode::Manual})
    EXPECT_EQ(parseSelectionMode(toString(m)), m);
  EXPECT_EQ(parseSelectionMode("Linear"), SelectionMode::Linear);
  const std::string e = errorOf([] { parseSelectionMode("greedy"); });
  EXPECT_NE(e.find("'greedy'"), std::string::npos) << e;
  EXPECT_NE(e.find("proposed, linear, random, manual"), std::string::npos) << e;
  EXPECT_EQ(SelectionConfig().mode, SelectionMode::Proposed);
}

TEST(SelectionModes, LinearGivesTheDegreeOneTermsInOrder) {
  const auto ex = experts();
  for (const int k : {2, 30}) {  // num_features is ignored either way
    std::string msgs;
    const SelectionResult r =
        selectFeatures(ex, others(), kNames, "linear", modeConfig(SelectionMode::Linear, k),
                       [&](const std::string& m) { msgs += m + "\n"; });
    ASSERT_EQ(r.model.numTerms(), kDim) << "k = " << k;
    for (int j = 0; j < kDim; ++j) {
      EXPECT_EQ(r.model.monomials()[j], Monomial::fromFactors({j}));
      EXPECT_EQ(r.model.termExpr(j), kNames[j]);
      EXPECT_EQ(r.selected[j], j);
      EXPECT_EQ(r.scores[j], r.all_scores[j]);  // F of the term, from the candidate F-test
    }
    EXPECT_NE(msgs.find("num_features = " + std::to_string(k) + " is ignored"), std::string::npos)
        << msgs;
    expectMuEFromX(r, ex.size());
    EXPECT_LE(r.model.weights().cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST(SelectionModes, RandomIsSeededWithoutDuplicates) {
  const auto ex = experts();
  SelectionConfig cfg = modeConfig(SelectionMode::Random, 6);
  const SelectionResult a = selectFeatures(ex, {}, kNames, "random", cfg);
  const SelectionResult b = selectFeatures(ex, {}, kNames, "random", cfg);
  EXPECT_EQ(a.selected, b.selected);
  ASSERT_EQ(a.selected.size(), 6u);
  const std::size_t K = a.candidates.size();
  ASSERT_EQ(K, 34u);
  EXPECT_TRUE(std::is_sorted(a.selected.begin(), a.selected.end()));
  EXPECT_EQ(std::set<int>(a.selected.begin(), a.selected.end()).size(), 6u);
  for (std::size_t t = 0; t < a.selected.size(); ++t) {
    const int c = a.selected[t];
    ASSERT_GE(c, 0);
    ASSERT_LT(static_cast<std::size_t>(c), K);
    EXPECT_EQ(a.model.monomials()[t], a.candidates[static_cast<std::size_t>(c)]);
    EXPECT_EQ(a.scores[t], a.all_scores[c]);
  }
  expectMuEFromX(a, ex.size());
  // other seeds draw other sets; over many seeds every candidate is drawn at some point
  std::set<std::vector<int>> sets = {a.selected};
  std::set<int> seen(a.selected.begin(), a.selected.end());
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    cfg.seed = seed;
    const SelectionResult r = selectFeatures(ex, {}, kNames, "random", cfg);
    EXPECT_EQ(std::set<int>(r.selected.begin(), r.selected.end()).size(), 6u);
    sets.insert(r.selected);
    seen.insert(r.selected.begin(), r.selected.end());
  }
  EXPECT_EQ(sets.size(), 13u);  // C(34, 6) = 1.3 M sets: a repeat would be a seeding bug
  EXPECT_GT(seen.size(), 20u);
  EXPECT_LT(*seen.rbegin(), 34);
  // k above the candidate count: clamped to all candidates
  cfg.num_features = 100;
  const SelectionResult all = selectFeatures(ex, {}, kNames, "random", cfg);
  ASSERT_EQ(all.selected.size(), K);
  for (std::size_t i = 0; i < K; ++i) EXPECT_EQ(all.selected[i], static_cast<int>(i));
}

TEST(SelectionModes, ManualGivesTheListedTermsInOrder) {
  const auto ex = experts();
  const auto ne = others();
  SelectionConfig cfg = modeConfig(SelectionMode::Manual, 9);
  // "a^4" has degree 4 > max_degree 3: not a candidate, its F is computed from its own column
  cfg.manual = {"d^2", "a", "b * c", "s2*s0*s0", "a^4"};
  std::string msgs;
  const SelectionResult r = selectFeatures(ex, ne, kNames, "manual", cfg,
                                           [&](const std::string& m) { msgs += m + "\n"; });
  ASSERT_EQ(r.model.numTerms(), 5);
  const std::vector<Monomial> want = {Monomial::fromFactors({3, 3}), Monomial::fromFactors({0}),
                                      Monomial::fromFactors({1, 2}),
                                      Monomial::fromFactors({0, 0, 2}),
                                      Monomial::fromFactors({0, 0, 0, 0})};
  for (int t = 0; t < 5; ++t) EXPECT_EQ(r.model.monomials()[t], want[t]) << t;
  EXPECT_EQ(r.model.termExpr(2), "b*c");
  EXPECT_NE(msgs.find("is ignored"), std::string::npos) << msgs;
  for (int t = 0; t < 4; ++t) {
    ASSERT_GE(r.selected[t], 0);
    EXPECT_EQ(r.candidates[r.selected[t]], want[t]);
    EXPECT_EQ(r.scores[t], r.all_scores[r.selected[t]]);
  }
  EXPECT_EQ(r.selected[4], -1);
  // the outside term's score: F of its feature-expectation column against the same labels
  const FeatureEvaluator ev({want[4]}, kDim);
  std::vector<StateTrajectory> rows = ex;
  rows.insert(rows.end(), ne.begin(), ne.end());
  const Eigen::MatrixXd x4 = featureExpectations(ev, r.model.normalizer(), rows, cfg.expectation);
  const double f4 = fRegression(x4, r.Y).f[0];
  EXPECT_NEAR(r.scores[4], f4, 1e-9 * std::max(1.0, f4));
  expectMuEFromX(r, ex.size());
  // mu_e of the outside term as well
  const double mu4 = x4.col(0).head(static_cast<Eigen::Index>(ex.size())).mean();
  EXPECT_NEAR(r.expert_feature_expectations[4], mu4, 1e-12 * std::max(1.0, std::abs(mu4)));
}

TEST(SelectionModes, ManualErrorsNameTheIndex) {
  const auto ex = experts(4, 20);
  SelectionConfig cfg = modeConfig(SelectionMode::Manual);
  cfg.manual = {"a", "b^2", "speed"};
  std::string e = errorOf([&] { selectFeatures(ex, {}, kNames, "bad", cfg); });
  EXPECT_NE(e.find("selection.manual[2] = 'speed'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown state name 'speed'"), std::string::npos) << e;
  cfg.manual = {"a", "s7"};
  e = errorOf([&] { selectFeatures(ex, {}, kNames, "bad", cfg); });
  EXPECT_NE(e.find("selection.manual[1]"), std::string::npos) << e;
  cfg.manual = {"a*b", "c", "b*a"};
  e = errorOf([&] { selectFeatures(ex, {}, kNames, "bad", cfg); });
  EXPECT_NE(e.find("selection.manual[2] = 'b*a': repeats selection.manual[0]"), std::string::npos)
      << e;
  cfg.manual = {"a", "b^x"};
  e = errorOf([&] { selectFeatures(ex, {}, kNames, "bad", cfg); });
  EXPECT_NE(e.find("selection.manual[1]"), std::string::npos) << e;
  cfg.manual.clear();
  e = errorOf([&] { selectFeatures(ex, {}, kNames, "bad", cfg); });
  EXPECT_NE(e.find("manual"), std::string::npos) << e;
  // given initial weights must match the number of listed terms
  cfg.manual = {"a", "b"};
  cfg.init_weights = InitWeightsMode::Given;
  cfg.initial_weights = {1.0, 2.0, 3.0};
  e = errorOf([&] { selectFeatures(ex, {}, kNames, "bad", cfg); });
  EXPECT_NE(e.find("init_weights lists 3 weights but 2 terms"), std::string::npos) << e;
  cfg.initial_weights = {1.0, -2.0};
  EXPECT_EQ(selectFeatures(ex, {}, kNames, "given", cfg).model.weights(),
            Eigen::Vector2d(1.0, -2.0));
  // default names s0.. when no state names are given
  cfg.init_weights = InitWeightsMode::Uniform;
  cfg.manual = {"s3", "s0^2"};
  const SelectionResult r = selectFeatures(ex, {}, {}, "default_names", cfg);
  EXPECT_EQ(r.model.monomials()[0], Monomial::fromFactors({3}));
  EXPECT_EQ(r.model.monomials()[1], Monomial::fromFactors({0, 0}));
}

TEST(SelectionModes, ProposedIsUnchangedAndThePipelineIsShared) {
  const auto ex = experts();
  const auto ne = others();
  SelectionConfig dflt = SelectionConfig::preset(SelectionPreset::Paper);
  dflt.num_features = kDim;
  SelectionConfig prop = dflt;
  prop.mode = SelectionMode::Proposed;
  prop.manual = {"a", "b"};  // ignored outside manual mode
  const SelectionResult d = selectFeatures(ex, ne, kNames, "t", dflt);
  const SelectionResult p = selectFeatures(ex, ne, kNames, "t", prop);
  EXPECT_EQ(d.selected, p.selected);
  EXPECT_EQ(d.scores, p.scores);
  EXPECT_EQ(d.model.weights(), p.model.weights());
  // proposed = top k by F
  EXPECT_EQ(p.selected, rankTopK(p.all_scores, Eigen::VectorXd(), kDim));
  // every mode: the same normalizer, labels, F-test and (for the same k) initial weights
  SelectionConfig lin = dflt, rnd = dflt, man = dflt;
  lin.mode = SelectionMode::Linear;
  rnd.mode = SelectionMode::Random;
  man.mode = SelectionMode::Manual;
  man.manual = {"a", "b", "c", "d^3"};
  for (const SelectionConfig& c : {lin, rnd, man}) {
    const SelectionResult r = selectFeatures(ex, ne, kNames, "t", c);
    const std::string m = toString(c.mode);
    EXPECT_EQ(r.model.normalizer().offset(), p.model.normalizer().offset()) << m;
    EXPECT_EQ(r.model.normalizer().scale(), p.model.normalizer().scale()) << m;
    EXPECT_EQ(r.Y, p.Y) << m;
    EXPECT_EQ(r.all_scores, p.all_scores) << m;
    EXPECT_EQ(r.model.weights(), p.model.weights()) << m;  // k = 4 Unif[-1, 1] draws, same seed
    EXPECT_EQ(r.model.numTerms(), kDim) << m;
  }
}
