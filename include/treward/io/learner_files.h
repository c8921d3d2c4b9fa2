#pragma once
/// @file learner_files.h
/// @brief The YAML files of a learner's run directory beyond the checkpoint
///        (checkpoint_file.h), as plain structs that the learn layer fills: settings.yaml,
///        IRL's inputs.yaml and induction.yaml, an adversarial baseline's discriminator.yaml.
#include <string>
#include <utility>
#include <vector>

#include "treward/core/reward_model.h"

namespace treward::io {

/// @brief The text of settings.yaml: every setting of a run, @p settings as (key, text) in
///        order (learn::RunConfig::settings()).
std::string runSettingsText(const std::vector<std::pair<std::string, std::string>>& settings);

/// IRL's inputs.yaml: what a run learns from.
struct IrlInputsRecord {
  double expert_mean_length = 0;
  std::vector<double> mu_e;       ///< the selection's expert feature expectations
  std::string expectation;        ///< the feature expectation's kind (core::toString)
  const core::RewardModel* initial_model = nullptr;  ///< the selection's model (required)
};
/// The text of inputs.yaml (numbers with 17 significant digits).
std::string irlInputsText(const IrlInputsRecord& r);

/// One term feature induction added, as induction.yaml lists it.
struct InducedTermRow {
  int iteration = 0;
  std::string term;
  double gap = 0, expert_mean = 0, learner_mean = 0, expert_std = 0;
};
/// induction.yaml: the terms feature induction added to the selection's.
struct InductionRecord {
  std::string gap;          ///< the gap's name (induction.gap)
  int selected_terms = 0;   ///< the selection's terms
  int terms = 0;            ///< the model's terms now
  std::vector<InducedTermRow> induced;
};
/// The text of induction.yaml (numbers with 10 significant digits).
std::string inductionText(const InductionRecord& r);

/// discriminator.yaml: an adversarial baseline's network in words and numbers.
struct DiscriminatorSummary {
  std::string kind, task, description;
  int parameters = 0;
  std::vector<int> hidden;
  std::string input, learner_reward, recovered_reward;  ///< what the network reads and gives
  double gamma = 0;
  int iterations = 0;
  long discriminator_steps = 0;
  std::vector<double> input_mean, input_scale;
};
/// The text of discriminator.yaml (numbers with 10 significant digits).
std::string discriminatorSummaryText(const DiscriminatorSummary& d);

/// kept.yaml: the iteration a finished run keeps (learn::KeepRule::Verdict) and why.
struct KeptRecord {
  int kept_iteration = 0, iterations = 0;
  std::string rule;              ///< the keep rule's words
  std::string verdict;           ///< the check's verdict summary (core::Verdict::summary)
  bool does = false;             ///< the check's verdict: does what the demos do
  double length_ratio = 0, progress_ratio = 0, wasserstein = 0;  ///< NaN where not measured
  int episodes = 0;              ///< the check's episodes
  std::string policy, reward;    ///< the files that hold the kept policy and reward
  std::string last_policy, last_reward;  ///< and the last iteration's ("" = none)
};
/// The text of kept.yaml (numbers with 10 significant digits).
std::string keptText(const KeptRecord& r);

}  // namespace treward::io
