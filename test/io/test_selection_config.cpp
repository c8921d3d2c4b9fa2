// io::selectionConfigFromYaml / selectionConfigToYaml (the `selection:` mapping) and the
// selection file (io::saveSelectionYaml / loadSelectionYaml).
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "treward/core/selection.h"
#include "treward/io/selection_config.h"
#include "treward/io/selection_file.h"
#include "treward/io/task_file.h"
#include "../core/model_helpers.h"

using namespace treward;
using namespace treward::core;
using namespace treward::io;
using treward::test::errorOf;

TEST(SelectionConfig, NewKeysRoundTripAndErrors) {
  const YAML::Node n = YAML::Load(
      "normalizer: box\nbox: {low: [-1, 0], high: [1, 2], margin: 1.3}\n"
      "ranking: {heredity: strong, max_correlation: 0.95}\ninit_weights: informed\ninit_gap: 3\n"
      "kde: {leave_one_out: true}\n");
  const SelectionConfig c = io::selectionConfigFromYaml(n);
  EXPECT_EQ(c.normalizer, NormalizerKind::Box);
  EXPECT_EQ(c.box_low, (std::vector<double>{-1, 0}));
  EXPECT_DOUBLE_EQ(c.box_margin, 1.3);
  EXPECT_TRUE(c.ranking.heredity);
  EXPECT_DOUBLE_EQ(c.ranking.max_correlation, 0.95);
  EXPECT_EQ(c.init_weights, InitWeightsMode::Informed);
  EXPECT_TRUE(c.leave_one_out);
  EXPECT_TRUE(c.box_symmetric);  // the recipe's default
  EXPECT_FALSE(io::selectionConfigFromYaml(YAML::Load("box: {symmetric: false}")).box_symmetric);
  const SelectionConfig back = io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(c)));
  EXPECT_EQ(io::selectionConfigToYaml(back), io::selectionConfigToYaml(c));
  const auto error = [](const std::string& y) {
    try {
      io::selectionConfigFromYaml(YAML::Load(y));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("ranking: {heredity: weak}").find("selection.ranking.heredity"), std::string::npos);
  EXPECT_NE(error("ranking: {max_correlation: 0}").find("ranking.max_correlation"), std::string::npos);
  EXPECT_NE(error("box: {low: [0], high: [0]}").find("box.low[0]"), std::string::npos);
  EXPECT_NE(error("box: {low: [0, 1], high: [2]}").find("box"), std::string::npos);
  EXPECT_NE(error("init_weights: clever").find("selection.init_weights"), std::string::npos);
  EXPECT_NE(error("box: {size: 3}").find("selection.box.size"), std::string::npos);
  EXPECT_NE(error("box: {symmetric: maybe}").find("selection.box.symmetric"), std::string::npos);
}

TEST(SelectionConfig, YamlRoundTripAndErrors) {
  const YAML::Node node = YAML::Load(R"(
max_degree: 2
num_features: 7
normalizer: minmax
expectation: discounted
gamma: 0.95
labels: marginal
kde: {bandwidth: silverman, convention: sklearn, max_reference_points: 5000}
noise: {mode: code, percentile: 20, num_trajectories: 50}
stability: {enabled: true, folds: 5, seed: 7, threshold: 0.3}
drop_top_outliers: 20
drop_top_fraction: 0
seed: 99
init_weights: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]
threads: 1
)");
  const SelectionConfig c = io::selectionConfigFromYaml(node);
  EXPECT_EQ(c.max_degree, 2);
  EXPECT_EQ(c.num_features, 7);
  EXPECT_EQ(c.normalizer, NormalizerKind::MinMax);
  EXPECT_EQ(c.expectation.kind, ExpectationKind::Discounted);
  EXPECT_EQ(c.expectation.gamma, 0.95);
  EXPECT_EQ(c.label_mode, LabelMode::Marginal);
  EXPECT_EQ(c.kde.rule, BandwidthRule::Silverman);
  EXPECT_EQ(c.kde.convention, KdeConvention::Sklearn);
  EXPECT_EQ(c.kde.max_reference_points, 5000u);
  EXPECT_EQ(c.noise_mode, NoiseMode::Code);
  EXPECT_EQ(c.noise_percentile, 20.0);
  EXPECT_EQ(c.num_non_expert, 50);
  EXPECT_TRUE(c.stability.enabled);
  EXPECT_EQ(c.stability.folds, 5);
  EXPECT_EQ(c.stability.seed, 7u);
  EXPECT_EQ(c.stability.threshold, 0.3);
  EXPECT_EQ(c.drop_top_outliers, 20);
  EXPECT_EQ(c.seed, 99u);
  EXPECT_EQ(c.init_weights, InitWeightsMode::Given);
  EXPECT_EQ(c.initial_weights.size(), 7u);
  EXPECT_EQ(c.threads, 1);
  // round trip through selectionConfigToYaml()
  const SelectionConfig back = io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(c)));
  EXPECT_EQ(io::selectionConfigToYaml(back), io::selectionConfigToYaml(c));
  EXPECT_EQ(back.initial_weights, c.initial_weights);
  EXPECT_FALSE(c.ranking.expectation.has_value());  // same as selection.expectation
  const SelectionConfig ranked = io::selectionConfigFromYaml(YAML::Load("ranking: {expectation: mean}"));
  ASSERT_TRUE(ranked.ranking.expectation.has_value());
  EXPECT_EQ(*ranked.ranking.expectation, ExpectationKind::Mean);
  EXPECT_EQ(ranked.rankingExpectation().kind, ExpectationKind::Mean);
  EXPECT_EQ(ranked.expectation.kind, ExpectationKind::Sum);
  EXPECT_EQ(io::selectionConfigToYaml(io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(ranked)))), io::selectionConfigToYaml(ranked));
  EXPECT_FALSE(io::selectionConfigFromYaml(YAML::Load("ranking: {expectation: same}")).ranking.expectation);
  // a discounted ranking checks the (otherwise unused) gamma
  EXPECT_NO_THROW(io::selectionConfigFromYaml(YAML::Load("gamma: 1.5")));
  EXPECT_THROW(io::selectionConfigFromYaml(YAML::Load("gamma: 1.5\nranking: {expectation: discounted}")),
               std::invalid_argument);
  const SelectionConfig numeric = io::selectionConfigFromYaml(YAML::Load("kde: {bandwidth: 0.25}"));
  EXPECT_EQ(numeric.kde.bandwidth, 0.25);
  EXPECT_EQ(io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(numeric))).kde.bandwidth, 0.25);
  // defaults: the shipped recipe
  const SelectionConfig d = io::selectionConfigFromYaml(YAML::Node());
  EXPECT_EQ(d.num_features, 12);
  EXPECT_EQ(d.label_mode, LabelMode::Marginal);
  EXPECT_EQ(d.normalizer, NormalizerKind::Box);
  EXPECT_TRUE(d.box_symmetric);
  EXPECT_TRUE(d.ranking.heredity);
  EXPECT_EQ(d.init_weights, InitWeightsMode::Informed);
  EXPECT_EQ(d.kde.convention, KdeConvention::Scipy);
  EXPECT_FALSE(d.stability.enabled);
  // the paper's text as a preset; later keys override it
  const SelectionConfig p = io::selectionConfigFromYaml(YAML::Load("preset: paper\nnum_features: 7"));
  EXPECT_EQ(p.label_mode, LabelMode::Joint);
  EXPECT_EQ(p.normalizer, NormalizerKind::ZScore);
  EXPECT_FALSE(p.ranking.heredity);
  EXPECT_EQ(p.init_weights, InitWeightsMode::Uniform);
  EXPECT_EQ(p.num_features, 7);
  EXPECT_EQ(io::selectionConfigToYaml(p), [] {
    SelectionConfig e = SelectionConfig::preset(SelectionPreset::Paper);
    e.num_features = 7;
    return io::selectionConfigToYaml(e);
  }());
  EXPECT_EQ(io::selectionConfigFromYaml(YAML::Load("preset: paper\nlabels: marginal")).label_mode, LabelMode::Marginal);
  EXPECT_EQ(io::selectionConfigToYaml(io::selectionConfigFromYaml(YAML::Load("preset: recipe"))), io::selectionConfigToYaml(SelectionConfig{}));

  auto error = [](const std::string& text) {
    try {
      io::selectionConfigFromYaml(YAML::Load(text));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_NE(error("kde: {bandwith: scott}").find("selection.kde.bandwith: unknown key"),
            std::string::npos);
  EXPECT_NE(error("num_feature: 3").find("selection.num_feature: unknown key"), std::string::npos);
  EXPECT_NE(error("num_features: many").find("selection.num_features: expects an integer"),
            std::string::npos);
  EXPECT_NE(error("labels: conditional").find("selection.labels"), std::string::npos);
  EXPECT_NE(error("kde: {bandwidth: -1}").find("selection.kde.bandwidth"), std::string::npos);
  EXPECT_NE(error("kde: {bandwidth: wide}").find("scott, silverman or a number"),
            std::string::npos);
  EXPECT_NE(error("num_features: 0").find("num_features"), std::string::npos);
  EXPECT_NE(error("noise: {percentile: 0}").find("noise.percentile"), std::string::npos);
  EXPECT_NE(error("init_weights: random").find("selection.init_weights"), std::string::npos);
  EXPECT_NE(error("seed: -3").find("selection.seed"), std::string::npos);
  EXPECT_NE(error("stability: {enabled: maybe}").find("selection.stability.enabled"),
            std::string::npos);
  EXPECT_NE(error("[1, 2]").find("expected a mapping"), std::string::npos);
  EXPECT_NE(error("ranking: {expectation: median}")
                .find("selection.ranking.expectation: expected same (as selection.expectation), sum, mean or discounted, got 'median'"),
            std::string::npos)
      << error("ranking: {expectation: median}");
}

// config/task_template.yaml lists every selection key at its default: it cannot drift from the code.
TEST(SelectionConfig, TemplateListsEveryKeyAtItsDefault) {
  const std::string path = std::string(TREWARD_TEST_DIR) + "/../config/task_template.yaml";
  EXPECT_EQ(io::selectionConfigToYaml(TaskFile::load(path)->selection), io::selectionConfigToYaml(SelectionConfig{}));
  const YAML::Node tmpl = YAML::LoadFile(path)["selection"];
  const YAML::Node all = YAML::Load(io::selectionConfigToYaml(SelectionConfig{}));
  for (const auto& kv : all) {
    const std::string key = kv.first.as<std::string>();
    ASSERT_TRUE(tmpl[key]) << "config/task_template.yaml lacks selection." << key;
    if (kv.second.IsMap()) {
      for (const auto& sub : kv.second) {
        EXPECT_TRUE(tmpl[key][sub.first.as<std::string>()])
            << "config/task_template.yaml lacks selection." << key << "." << sub.first.as<std::string>();
      }
    }
  }
  EXPECT_TRUE(TaskFile::load(path)->state_names.empty());
}

TEST(SelectionConfig, ShippedTaskFiles) {
  const std::string dir = std::string(TREWARD_TEST_DIR) + "/../config/tasks/";
  const struct {
    const char* task;
    int k;
    std::size_t dim;
  } tasks[] = {{"half_cheetah", 12, 17}, {"walker2d", 16, 17}, {"hopper", 12, 11}, {"ant", 20, 27}};
  for (const auto& t : tasks) {
    const std::string path = dir + t.task + ".yaml";
    const SelectionConfig c = TaskFile::load(path)->selection;
    EXPECT_EQ(c.num_features, t.k) << t.task;
    EXPECT_EQ(c.max_degree, 3) << t.task;
    // everything else is the recipe (the defaults), except what the task file says it changes;
    // the manual list parses
    EXPECT_EQ(c.mode, SelectionMode::Proposed) << t.task;
    SelectionConfig expected;
    expected.num_features = t.k;
    expected.manual = c.manual;
    const std::string task = t.task;
    if (task == "half_cheetah") expected.box_symmetric = false;  // as its results were measured
    if (task == "walker2d") {
      expected.drop_top_fraction = 0.1333;  // the authors' 20 of 150 (docs/RESULTS.md)
      expected.stability.threshold = 0.3;   // the authors' Walker2d threshold
    }
    if (task == "ant") expected.ranking.expectation = ExpectationKind::Mean;  // docs/RESULTS.md, Ant
    EXPECT_EQ(io::selectionConfigToYaml(c), io::selectionConfigToYaml(expected)) << t.task;
    const auto names = TaskFile::load(path)->state_names;
    EXPECT_EQ(names.size(), t.dim) << t.task;
    EXPECT_FALSE(c.manual.empty()) << t.task;
    EXPECT_EQ(parseManualTerms(c.manual, names, static_cast<int>(t.dim)).size(), c.manual.size())
        << t.task;
    EXPECT_EQ(candidateCount(static_cast<int>(names.size()), c.max_degree), t.dim == 11   ? 363u
                                                                            : t.dim == 17 ? 1139u
                                                                                          : 4059u);
  }
  EXPECT_THROW(TaskFile::load(dir + "no_such_task.yaml"), std::invalid_argument);
}

TEST(SelectionModes, YamlRoundTripAndErrors) {
  const SelectionConfig c = io::selectionConfigFromYaml(
      YAML::Load("mode: manual\nmanual: [rootx_vel, rooty^2, 'rootz*rootx_vel']\n"));
  EXPECT_EQ(c.mode, SelectionMode::Manual);
  EXPECT_EQ(c.manual, (std::vector<std::string>{"rootx_vel", "rooty^2", "rootz*rootx_vel"}));
  const SelectionConfig back = io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(c)));
  EXPECT_EQ(back.mode, SelectionMode::Manual);
  EXPECT_EQ(back.manual, c.manual);
  EXPECT_EQ(io::selectionConfigToYaml(back), io::selectionConfigToYaml(c));
  for (const char* m : {"proposed", "linear", "random"}) {
    const SelectionConfig x = io::selectionConfigFromYaml(YAML::Load(std::string("mode: ") + m));
    EXPECT_EQ(toString(x.mode), m);
    EXPECT_EQ(io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(x))).mode, x.mode);
  }
  const SelectionConfig d = io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(SelectionConfig())));
  EXPECT_EQ(d.mode, SelectionMode::Proposed);
  EXPECT_TRUE(d.manual.empty());

  auto error = [](const std::string& text) {
    return errorOf([&] { io::selectionConfigFromYaml(YAML::Load(text)); });
  };
  std::string e = error("mode: greedy");
  EXPECT_NE(e.find("selection.mode"), std::string::npos) << e;
  EXPECT_NE(e.find("proposed, linear, random, manual"), std::string::npos) << e;
  e = error("mode: manual");
  EXPECT_NE(e.find("manual"), std::string::npos) << e;
  e = error("manual: rootx_vel");
  EXPECT_NE(e.find("selection.manual: expected a list"), std::string::npos) << e;
  e = error("manual: [a, [b]]");
  EXPECT_NE(e.find("selection.manual[1]"), std::string::npos) << e;
  e = error("manual: [a, '  ']");
  EXPECT_NE(e.find("manual[1]"), std::string::npos) << e;
}

TEST(SelectionModes, RecordKeepsTheMode) {
  SelectionRecord rec;  // the linear mode's terms z0, z1, z2
  rec.model = RewardModel("record", {"x", "vx", "theta"}, Normalizer::identity(3),
                          {Monomial::fromFactors({0}), Monomial::fromFactors({1}), Monomial::fromFactors({2})},
                          (Eigen::VectorXd(3) << 0.5, -1.0, 2.0).finished());
  rec.scores = {3.0, 2.0, 1.0};
  rec.mu_e = (Eigen::VectorXd(3) << 0.1, 0.2, 0.3).finished();
  rec.expert_mean_length = 20;
  rec.mode = SelectionMode::Linear;
  const std::string path =
      ::testing::TempDir() + "treward_selection_mode_" + std::to_string(::getpid()) + ".yaml";
  saveSelectionYaml(rec, path);
  const SelectionRecord back = loadSelectionYaml(path);
  EXPECT_EQ(back.mode, SelectionMode::Linear);
  EXPECT_EQ(back.scores, rec.scores);
  EXPECT_TRUE(back.selection_frequency.empty());  // not measured: not written
  // the bootstrap frequencies travel with the selection file, and bad ones are refused
  rec.selection_frequency.assign(static_cast<std::size_t>(rec.model.numTerms()), 0.25);
  rec.selection_frequency[0] = 1.0;
  saveSelectionYaml(rec, path);
  EXPECT_EQ(loadSelectionYaml(path).selection_frequency, rec.selection_frequency);
  rec.selection_frequency[0] = 1.5;
  EXPECT_THROW(saveSelectionYaml(rec, path), std::invalid_argument);
  rec.selection_frequency.pop_back();
  EXPECT_THROW(validateSelection(rec), std::invalid_argument);
  std::remove(path.c_str());
}

TEST(SelectionConfig, DropSideKey) {
  const SelectionConfig y = io::selectionConfigFromYaml(YAML::Load("{drop_top_outliers: 20, drop_side: Lowest}"));
  EXPECT_TRUE(y.drop_lowest);
  EXPECT_FALSE(io::selectionConfigFromYaml(YAML::Load("{drop_side: highest}")).drop_lowest);
  EXPECT_THROW(io::selectionConfigFromYaml(YAML::Load("{drop_side: middle}")), std::invalid_argument);
}

TEST(SelectionConfig, BootstrapKeys) {
  EXPECT_THROW(io::selectionConfigFromYaml(YAML::Load("bootstrap: {resamples: -1}")), std::invalid_argument);
  EXPECT_THROW(io::selectionConfigFromYaml(YAML::Load("bootstrap: {warn_below: 2}")), std::invalid_argument);
  const SelectionConfig y = io::selectionConfigFromYaml(YAML::Load("bootstrap: {resamples: 7, prefer: true, seed: 3}"));
  EXPECT_EQ(y.bootstrap.resamples, 7);
  EXPECT_TRUE(y.bootstrap.prefer);
  EXPECT_EQ(io::selectionConfigToYaml(io::selectionConfigFromYaml(YAML::Load(io::selectionConfigToYaml(y)))), io::selectionConfigToYaml(y));
}
