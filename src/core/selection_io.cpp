#include "treward/core/selection_io.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "treward/core/io.h"

namespace treward::core {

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
  validateExpectationOptions(s.expectation);
}

void saveSelectionYaml(const SelectionRecord& s, const std::string& path) {
  validateSelection(s);
  std::ostringstream os;
  os << rewardModelToYaml(s.model);
  os.precision(17);
  os << "selection:\n  scores: [";
  for (std::size_t i = 0; i < s.scores.size(); ++i) os << (i ? ", " : "") << s.scores[i];
  os << "]\n  expert_feature_expectations: [";
  for (Eigen::Index i = 0; i < s.mu_e.size(); ++i) os << (i ? ", " : "") << s.mu_e[i];
  os << "]\n  expert_mean_length: " << s.expert_mean_length
     << "\n  expectation: " << toString(s.expectation.kind)
     << "\n  expectation_gamma: " << s.expectation.gamma
     << "\n  candidates_evaluated: " << s.candidates_evaluated
     << "\n  mode: " << toString(s.mode) << "\n";
  if (s.feature_scale.size() > 0) {
    os << "  feature_scale: [";
    for (Eigen::Index i = 0; i < s.feature_scale.size(); ++i) os << (i ? ", " : "") << s.feature_scale[i];
    os << "]\n";
  }
  writeFileAtomic(path, os.str());
}

SelectionRecord loadSelectionYaml(const std::string& path) {
  const std::string text = readFile(path);
  SelectionRecord s;
  s.model = rewardModelFromYaml(text, path);
  try {
    const YAML::Node n = YAML::Load(text)["selection"];
    if (!n || !n.IsMap()) throw std::runtime_error(path + ": selection: missing (is this a selection file?)");
    s.scores = n["scores"].as<std::vector<double>>();
    const auto mu = n["expert_feature_expectations"].as<std::vector<double>>();
    s.mu_e = Eigen::Map<const Eigen::VectorXd>(mu.data(), static_cast<Eigen::Index>(mu.size()));
    s.expert_mean_length = n["expert_mean_length"].as<double>();
    s.expectation.kind = parseExpectationKind(n["expectation"].as<std::string>("sum"));
    s.expectation.gamma = n["expectation_gamma"].as<double>(0.99);
    s.candidates_evaluated = n["candidates_evaluated"].as<std::size_t>(0);
    s.mode = parseSelectionMode(n["mode"].as<std::string>("proposed"));
    if (n["feature_scale"]) {
      const auto fs = n["feature_scale"].as<std::vector<double>>();
      s.feature_scale = Eigen::Map<const Eigen::VectorXd>(fs.data(), static_cast<Eigen::Index>(fs.size()));
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": selection: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": selection: " + e.what());
  }
  try {
    validateSelection(s);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return s;
}

}  // namespace treward::core
