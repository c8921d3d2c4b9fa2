#include "treward/io/learner_files.h"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "treward/io/config.h"
#include "treward/io/reward_model_file.h"

namespace treward::io {

std::string runSettingsText(const std::vector<std::pair<std::string, std::string>>& settings) {
  YAML::Emitter y;
  y << YAML::Comment("treward run settings (RunConfig::settings(): profile keys as the run used them)");
  y << YAML::BeginMap;
  for (const auto& [key, value] : settings) y << YAML::Key << key << YAML::Value << value;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string irlInputsText(const IrlInputsRecord& r) {
  if (!r.initial_model) throw std::invalid_argument("irlInputsText: no initial model");
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::Comment("IRL inputs: the initial model (selection) and the expert feature expectations");
  y << YAML::BeginMap;
  y << YAML::Key << "expert_mean_length" << YAML::Value << r.expert_mean_length;
  y << YAML::Key << "mu_e" << YAML::Value << YAML::Flow << r.mu_e;
  y << YAML::Key << "expectation" << YAML::Value << r.expectation;
  y << YAML::Key << "initial_model" << YAML::Value
    << config::parseText(rewardModelToYaml(*r.initial_model), "initial model");
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string inductionText(const InductionRecord& r) {
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::Comment("Feature induction: the terms added during IRL to the selection's (selection.yaml), with the "
                     "gap that chose each;\nreward.yaml holds the current set");
  y << YAML::BeginMap;
  y << YAML::Key << "gap" << YAML::Value << r.gap;
  y << YAML::Key << "selected_terms" << YAML::Value << r.selected_terms;
  y << YAML::Key << "terms" << YAML::Value << r.terms;
  y << YAML::Key << "induced" << YAML::Value << YAML::BeginSeq;
  for (const InducedTermRow& t : r.induced)
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "iteration" << YAML::Value << t.iteration << YAML::Key << "term"
      << YAML::Value << t.term << YAML::Key << "gap" << YAML::Value << t.gap << YAML::Key << "expert_mean"
      << YAML::Value << t.expert_mean << YAML::Key << "learner_mean" << YAML::Value << t.learner_mean << YAML::Key
      << "expert_std" << YAML::Value << t.expert_std << YAML::EndMap;
  y << YAML::EndSeq << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string keptText(const KeptRecord& r) {
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::Comment("treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained "
                     "on are\npolicy.bin and reward.yaml; the last iteration's are named below");
  y << YAML::BeginMap;
  y << YAML::Key << "kept_iteration" << YAML::Value << r.kept_iteration;
  y << YAML::Key << "iterations" << YAML::Value << r.iterations;
  y << YAML::Key << "rule" << YAML::Value << r.rule;
  y << YAML::Key << "check_episodes" << YAML::Value << r.episodes;
  y << YAML::Key << "verdict" << YAML::Value << (r.does ? "does" : "does_not");
  y << YAML::Key << "summary" << YAML::Value << r.verdict;
  y << YAML::Key << "length_ratio" << YAML::Value << r.length_ratio;
  y << YAML::Key << "progress_ratio" << YAML::Value << r.progress_ratio;
  y << YAML::Key << "wasserstein" << YAML::Value << r.wasserstein;
  y << YAML::Key << "policy" << YAML::Value << r.policy;
  y << YAML::Key << "reward" << YAML::Value << r.reward;
  y << YAML::Key << "last_policy" << YAML::Value << r.last_policy;
  y << YAML::Key << "last_reward" << YAML::Value << r.last_reward;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string discriminatorSummaryText(const DiscriminatorSummary& d) {
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::Comment("treward adversarial baseline: the network (discriminator.bin holds its parameters)");
  y << YAML::BeginMap;
  y << YAML::Key << "kind" << YAML::Value << d.kind;
  y << YAML::Key << "task" << YAML::Value << d.task;
  y << YAML::Key << "description" << YAML::Value << d.description;
  y << YAML::Key << "parameters" << YAML::Value << d.parameters;
  y << YAML::Key << "hidden" << YAML::Value << YAML::Flow << d.hidden;
  y << YAML::Key << "input" << YAML::Value << d.input;
  y << YAML::Key << "learner_reward" << YAML::Value << d.learner_reward;
  y << YAML::Key << "recovered_reward" << YAML::Value << d.recovered_reward;
  y << YAML::Key << "gamma" << YAML::Value << d.gamma;
  y << YAML::Key << "iterations" << YAML::Value << d.iterations;
  y << YAML::Key << "discriminator_steps" << YAML::Value << d.discriminator_steps;
  y << YAML::Key << "input_mean" << YAML::Value << YAML::Flow << d.input_mean;
  y << YAML::Key << "input_scale" << YAML::Value << YAML::Flow << d.input_scale;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace treward::io
