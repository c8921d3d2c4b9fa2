#pragma once
/// @file selection_file.h
/// @brief A feature selection as a file: what the IRL learner starts from.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/feature_expectations.h"
#include "treward/core/reward_model.h"
#include "treward/core/selection.h"

namespace treward::io {

/// The result of a selection as stored and exchanged (FeatureSelection message, YAML file).
struct SelectionRecord {
  core::RewardModel model;                 ///< selected terms with initial weights, normalizer, names
  std::vector<double> scores;        ///< F-statistic per selected term
  Eigen::VectorXd mu_e;              ///< expert feature expectations per selected term
  double expert_mean_length = 0;     ///< mean expert trajectory length (states)
  core::ExpectationOptions expectation;    ///< how mu_e was computed
  std::size_t candidates_evaluated = 0;
  core::SelectionMode mode = core::SelectionMode::Proposed;  ///< how the terms were chosen (baselines)
  /// Pooled per-state std of each term over expert and non-expert states (the IRL update's
  /// per-feature scale); empty in files written before it existed (then no scaling).
  Eigen::VectorXd feature_scale;
  /// Bootstrap selection frequency of each term in [0, 1] (SelectionResult::term_frequency);
  /// empty when not measured.
  std::vector<double> selection_frequency;
};

/// @brief Check sizes (scores and mu_e match the terms) and finiteness.
/// @throw std::invalid_argument naming the field.
void validateSelection(const SelectionRecord& s);

/// @brief Save as YAML: the reward-model keys (so the file also loads as a RewardModel) plus
///        `selection: {scores, expert_feature_expectations, expert_mean_length, expectation,
///        expectation_gamma, candidates_evaluated, mode, feature_scale, selection_frequency}`.
///        Atomic write. (`mode` is optional
///        when loading: files written before it existed are `proposed`.)
void saveSelectionYaml(const SelectionRecord& s, const std::string& path);
/// @brief Load and validate. @throw std::runtime_error "<path>: <field>: <problem>".
SelectionRecord loadSelectionYaml(const std::string& path);

}  // namespace treward::io
