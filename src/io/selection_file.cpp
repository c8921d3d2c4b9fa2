#include "treward/io/selection_file.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "treward/io/config.h"
#include "treward/io/files.h"
#include "treward/io/reward_model_file.h"

namespace treward::io {

// The math this layer reads and writes.
using namespace core;

void validateSelection(const SelectionRecord& s) {
  const std::size_t k = static_cast<std::size_t>(s.model.numTerms());
  if (s.scores.size() != k)
    throw std::invalid_argument("selection: " + std::to_string(s.scores.size()) + " scores for " +
                                std::to_string(k) + " terms");
  if (static_cast<std::size_t>(s.mu_e.size()) != k)
    throw std::invalid_argument("selection: expert_feature_expectations has " +
                                std::to_string(s.mu_e.size()) + " values for " + std::to_string(k) + " terms");
  for (std::size_t i = 0; i < k; ++i) {
    if (!std::isfinite(s.scores[i]))
      throw std::invalid_argument("selection: scores[" + std::to_string(i) + "] is not finite");
    if (!std::isfinite(s.mu_e[static_cast<Eigen::Index>(i)]))
      throw std::invalid_argument("selection: expert_feature_expectations[" + std::to_string(i) +
                                  "] is not finite");
  }
  if (!(s.expert_mean_length > 0) || !std::isfinite(s.expert_mean_length))
    throw std::invalid_argument("selection: expert_mean_length must be > 0");
  if (s.feature_scale.size() != 0) {
    if (static_cast<std::size_t>(s.feature_scale.size()) != k)
      throw std::invalid_argument("selection: feature_scale has " + std::to_string(s.feature_scale.size()) +
                                  " values for " + std::to_string(k) + " terms");
    for (Eigen::Index i = 0; i < s.feature_scale.size(); ++i)
      if (!(s.feature_scale[i] > 0) || !std::isfinite(s.feature_scale[i]))
        throw std::invalid_argument("selection: feature_scale[" + std::to_string(i) + "] must be finite and > 0");
  }
  if (!s.selection_frequency.empty()) {
    if (s.selection_frequency.size() != k)
      throw std::invalid_argument("selection: selection_frequency has " + std::to_string(s.selection_frequency.size()) +
                                  " values for " + std::to_string(k) + " terms");
    for (std::size_t i = 0; i < k; ++i) {
      const double f = s.selection_frequency[i];
      if (!(f == -1.0 || (f >= 0.0 && f <= 1.0)))
        throw std::invalid_argument("selection: selection_frequency[" + std::to_string(i) +
                                    "] must be in [0, 1] (or -1: not a candidate)");
    }
  }
  validateExpectationOptions(s.expectation);
}

namespace {
std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

void saveSelectionYaml(const SelectionRecord& s, const std::string& path) {
  validateSelection(s);
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap << YAML::Key << "selection" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "scores" << YAML::Value << YAML::Flow << s.scores;
  y << YAML::Key << "expert_feature_expectations" << YAML::Value << YAML::Flow << toStd(s.mu_e);
  y << YAML::Key << "expert_mean_length" << YAML::Value << s.expert_mean_length;
  y << YAML::Key << "expectation" << YAML::Value << toString(s.expectation.kind);
  y << YAML::Key << "expectation_gamma" << YAML::Value << s.expectation.gamma;
  y << YAML::Key << "candidates_evaluated" << YAML::Value << s.candidates_evaluated;
  y << YAML::Key << "mode" << YAML::Value << toString(s.mode);
  if (s.feature_scale.size() > 0) y << YAML::Key << "feature_scale" << YAML::Value << YAML::Flow << toStd(s.feature_scale);
  if (!s.selection_frequency.empty())
    y << YAML::Key << "selection_frequency" << YAML::Value << YAML::Flow << s.selection_frequency;
  y << YAML::EndMap << YAML::EndMap;
  // The reward model's own document (with its comment) first, then the selection's mapping.
  writeFileAtomic(path, rewardModelToYaml(s.model) + y.c_str() + "\n");
}

SelectionRecord loadSelectionYaml(const std::string& path) {
  const std::string text = readFile(path);
  SelectionRecord s;
  s.model = rewardModelFromYaml(text, path);
  try {
    const YAML::Node n = config::parseText(text, path)["selection"];
    if (!n || !n.IsMap()) throw std::runtime_error(path + ": selection: missing (is this a selection file?)");
    s.scores = config::readNumbers(config::require(n, "scores", "selection"), "selection.scores");
    s.mu_e = config::readVector(n["expert_feature_expectations"], "selection.expert_feature_expectations");
    s.expert_mean_length =
        config::readNumber(config::require(n, "expert_mean_length", "selection"), "selection.expert_mean_length");
    if (n["expectation"])
      s.expectation.kind = config::readEnum(n["expectation"], "selection.expectation", expectationNames());
    if (n["expectation_gamma"])
      s.expectation.gamma = config::readNumber(n["expectation_gamma"], "selection.expectation_gamma", 0.0, 1.0);
    if (n["candidates_evaluated"])
      s.candidates_evaluated = static_cast<std::size_t>(
          config::readInteger(n["candidates_evaluated"], "selection.candidates_evaluated", 0));
    if (n["mode"]) s.mode = config::readChoice(n["mode"], "selection.mode", parseSelectionMode);
    if (n["feature_scale"]) s.feature_scale = config::readVector(n["feature_scale"], "selection.feature_scale");
    if (n["selection_frequency"])
      s.selection_frequency = config::readNumbers(n["selection_frequency"], "selection.selection_frequency");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  try {
    validateSelection(s);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return s;
}

}  // namespace treward::io
