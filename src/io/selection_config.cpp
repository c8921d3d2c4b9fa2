#include "treward/io/selection_config.h"

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "treward/core/strings.h"
#include "treward/io/config.h"

namespace treward::io {

// The math this layer reads and writes.
using namespace core;

namespace {

const EnumNames<bool> kHeredityNames{"heredity", {{"strong", true}, {"none", false}}};
const EnumNames<bool> kDropSideNames{"drop side", {{"highest", false}, {"lowest", true}}};
const EnumNames<InitWeightsMode> kInitWeightsNames{
    "init_weights", {{"uniform", InitWeightsMode::Uniform}, {"informed", InitWeightsMode::Informed}}};

using config::readString;
[[noreturn]] void yamlError(const std::string& key, const std::string& problem) { config::fail(key, problem); }

// The keys of the `selection:` mapping, in one table: what a task file may set, in the order
// selectionConfigToYaml() writes them (a section's keys together). Ranges are checked by
// SelectionConfig::validate().
const config::FieldTable<SelectionConfig>& selectionFields() {
  static const config::FieldTable<SelectionConfig> table = [] {
    using C = SelectionConfig;
    using config::FieldTable;
    constexpr long kMax = std::numeric_limits<int>::max(), kMin = std::numeric_limits<int>::min();
    // The keys and types only: every range is SelectionConfig::validate()'s
    // (selectionConfigFromYaml() calls it), so a config built in code and one read from a file
    // are checked alike.
    FieldTable<C> t;
    t.choice<SelectionMode>("mode", [](C& c) -> SelectionMode& { return c.mode; }, selectionModeNames())
        .strings("manual", [](C& c) -> std::vector<std::string>& { return c.manual; })
        .integer<int>("max_degree", [](C& c) -> int& { return c.max_degree; }, kMin, kMax)
        .integer<int>("num_features", [](C& c) -> int& { return c.num_features; }, kMin, kMax)
        .choice<NormalizerKind>("normalizer", [](C& c) -> NormalizerKind& { return c.normalizer; }, normalizerNames())
        .numbers("box.low", [](C& c) -> std::vector<double>& { return c.box_low; })
        .numbers("box.high", [](C& c) -> std::vector<double>& { return c.box_high; })
        .number("box.margin", [](C& c) -> double& { return c.box_margin; })
        .flag("box.symmetric", [](C& c) -> bool& { return c.box_symmetric; })
        .choice<bool>("ranking.heredity", [](C& c) -> bool& { return c.ranking.heredity; }, kHeredityNames)
        .number("ranking.max_correlation", [](C& c) -> double& { return c.ranking.max_correlation; })
        .custom(
            "ranking.expectation",
            [](C& c, const YAML::Node& n, const std::string& key) {
              const std::string e = lower(readString(n, key));
              if (e == "same") {
                c.ranking.expectation.reset();
                return;
              }
              try {
                c.ranking.expectation = parseExpectationKind(e);  // the kinds' one list of names
              } catch (const std::invalid_argument&) {
                yamlError(key, "expected same (as selection.expectation), sum, mean or discounted, got '" + e + "'");
              }
            },
            [](YAML::Emitter& y, const C& c) {
              y << (c.ranking.expectation ? toString(*c.ranking.expectation) : std::string("same"));
            },
            [](const C& c) { return c.ranking.expectation ? toString(*c.ranking.expectation) : std::string("same"); })
        .choice<ExpectationKind>("expectation", [](C& c) -> ExpectationKind& { return c.expectation.kind; },
                                 expectationNames())
        .number("gamma", [](C& c) -> double& { return c.expectation.gamma; })
        .choice<LabelMode>("labels", [](C& c) -> LabelMode& { return c.label_mode; }, labelModeNames())
        .custom(
            "kde.bandwidth",
            [](C& c, const YAML::Node& b, const std::string& key) {
              if (!b.IsScalar()) yamlError(key, "expected scott, silverman or a number > 0");
              const std::string t = b.Scalar();
              if (!t.empty() && t.find_first_not_of("0123456789+-.eE") == std::string::npos) {
                const double v = config::readNumber(b, key);
                if (!(v > 0.0)) yamlError(key, "a numeric bandwidth must be finite and > 0, got '" + t + "'");
                c.kde.bandwidth = v;
                return;
              }
              try {
                c.kde.rule = parseBandwidthRule(t);
                c.kde.bandwidth = 0.0;
              } catch (const std::invalid_argument&) {
                yamlError(key, "expected scott, silverman or a number > 0, got '" + t + "'");
              }
            },
            [](YAML::Emitter& y, const C& c) {
              if (c.kde.bandwidth > 0.0)
                y << c.kde.bandwidth;
              else
                y << toString(c.kde.rule);
            },
            [](const C& c) { return c.kde.bandwidth > 0.0 ? config::numberText(c.kde.bandwidth) : toString(c.kde.rule); })
        .choice<KdeConvention>("kde.convention", [](C& c) -> KdeConvention& { return c.kde.convention; },
                               kdeConventionNames())
        .integer<std::size_t>("kde.max_reference_points", [](C& c) -> std::size_t& { return c.kde.max_reference_points; },
                              0, std::numeric_limits<long>::max())
        .flag("kde.leave_one_out", [](C& c) -> bool& { return c.leave_one_out; })
        .choice<NoiseMode>("noise.mode", [](C& c) -> NoiseMode& { return c.noise_mode; }, noiseModeNames())
        .number("noise.percentile", [](C& c) -> double& { return c.noise_percentile; })
        .integer<int>("noise.num_trajectories", [](C& c) -> int& { return c.num_non_expert; }, kMin, kMax)
        .flag("stability.enabled", [](C& c) -> bool& { return c.stability.enabled; })
        .integer<int>("stability.folds", [](C& c) -> int& { return c.stability.folds; }, kMin, kMax)
        .seed("stability.seed", [](C& c) -> uint64_t& { return c.stability.seed; })
        .number("stability.threshold", [](C& c) -> double& { return c.stability.threshold; })
        .integer<int>("bootstrap.resamples", [](C& c) -> int& { return c.bootstrap.resamples; }, kMin, kMax)
        .seed("bootstrap.seed", [](C& c) -> uint64_t& { return c.bootstrap.seed; })
        .number("bootstrap.warn_below", [](C& c) -> double& { return c.bootstrap.warn_below; })
        .flag("bootstrap.prefer", [](C& c) -> bool& { return c.bootstrap.prefer; })
        .integer<int>("drop_top_outliers", [](C& c) -> int& { return c.drop_top_outliers; }, kMin, kMax)
        .number("drop_top_fraction", [](C& c) -> double& { return c.drop_top_fraction; })
        .choice<bool>("drop_side", [](C& c) -> bool& { return c.drop_lowest; }, kDropSideNames)
        .seed("seed", [](C& c) -> uint64_t& { return c.seed; })
        .custom(
            "init_weights",
            [](C& c, const YAML::Node& w, const std::string& key) {
              if (w.IsSequence()) {
                c.init_weights = InitWeightsMode::Given;
                c.initial_weights = config::readNumbers(w, key);
                return;
              }
              const std::string s = readString(w, key);
              try {
                c.init_weights = kInitWeightsNames.parse(s);
              } catch (const std::invalid_argument&) {
                yamlError(key, "expected 'uniform', 'informed' or a list of numbers, got '" + s + "'");
              }
            },
            [](YAML::Emitter& y, const C& c) {
              if (c.init_weights == InitWeightsMode::Given)
                y << YAML::Flow << c.initial_weights;
              else
                y << kInitWeightsNames.name(c.init_weights);
            },
            [](const C& c) {
              if (c.init_weights != InitWeightsMode::Given) return kInitWeightsNames.name(c.init_weights);
              std::vector<std::string> w;
              for (double v : c.initial_weights) w.push_back(config::numberText(v));
              return "[" + join(w) + "]";
            })
        .number("init_gap", [](C& c) -> double& { return c.init_gap; })
        .integer<int>("threads", [](C& c) -> int& { return c.threads; }, kMin, kMax);
    return t;
  }();
  return table;
}

}  // namespace

SelectionConfig selectionConfigFromYaml(const YAML::Node& node) {
  const std::string root = "selection";
  if (!node || node.IsNull()) return SelectionConfig{};
  config::requireMap(node, root);
  SelectionConfig c = SelectionConfig::preset(node["preset"] ? config::readEnum(node["preset"], root + ".preset", selectionPresetNames())
                                            : SelectionPreset::Recipe);
  selectionFields().readNested(node, root, c, {"preset"});
  c.validate();
  return c;
}

std::string selectionConfigToYaml(const SelectionConfig& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  selectionFields().emit(out, c);
  return std::string(out.c_str()) + "\n";
}

}  // namespace treward::io
