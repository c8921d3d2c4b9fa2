#pragma once
// Helpers shared by the learn layer's tests (test/learn/*.cpp): a temporary folder, a small
// HalfCheetah reward, a tiny IRL configuration, a temporary file, and expert trajectories that
// hold a state where no learner can be.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include "treward/core/feature_expectations.h"
#include "treward/io/files.h"
#include "treward/learn/irl.h"
#include "treward/learn/learning_job.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_dir.h"
#include "treward/learn/sac_trainer.h"

namespace treward::learn_test {

inline std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "treward_learn_" + name + "_" + std::to_string(::getpid());
  io::makeDirectories(d);
  return d;
}

// A 3-term reward on HalfCheetah's 17-dim state (rootx_vel, rootz_vel^2, rooty*bthigh).
inline core::RewardModel cheetahModel() {
  std::vector<core::Monomial> m = {core::Monomial::fromFactors({8}), core::Monomial::fromFactors({9, 9}),
                                   core::Monomial::fromFactors({1, 2})};
  Eigen::VectorXd w(3);
  w << 0.5, -0.2, 0.1;
  return core::RewardModel("half_cheetah", {}, core::Normalizer::identity(17), m, w);
}

inline learn::RunConfig tinyConfig() {
  learn::RunConfig c;  // the paper's IRL settings (the recipe's defaults need expert states)
  c.induction.every = 0;  // the paper's: no feature induction (its tests turn it on)
  c.keep = learn::KeepRule::Last;  // the paper's: the last iteration's reward (its tests turn the check on)
  c.check_episodes = 0;
  c.learning_rate = 0.05;
  c.lr_decay = 0.985;
  c.deterministic_rollouts = true;
  c.precondition = false;
  c.expert_reset_prob = 0.0;
  c.iterations = 2;
  c.rollouts = 2;
  c.sac_steps_first = 400;
  c.sac_steps_per_iteration = 200;
  c.train.task = "half_cheetah";
  c.train.num_envs = 2;
  c.train.learning_starts = 100;
  c.train.updates_per_transition = 0.25;
  c.train.buffer_capacity = 5000;
  c.train.max_episode_steps = 100;
  c.train.sac.hidden = {16, 16};
  c.train.sac.batch_size = 32;
  return c;
}


inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(testing::TempDir()) + "/treward_" + name;
  std::ofstream(path) << text;
  return path;
}

// Expert trajectories on HalfCheetah's 17-dim state that hold bshin (s3) at 3 rad, beyond its
// joint range, with a small spread: a learner cannot be there, so s3's gap is the largest.
inline std::vector<StateTrajectory> bshinExpert() {
  std::vector<StateTrajectory> t;
  for (int e = 0; e < 3; ++e) {
    StateTrajectory s = 0.3 * StateTrajectory::Random(60, 17);
    s.col(3) = Eigen::VectorXd::Constant(60, 3.0) + 0.05 * Eigen::VectorXd::Random(60);
    t.push_back(s);
  }
  return t;
}

/// A selection of cheetahModel()'s three terms for config @p c, mu_e from @p expert
/// (bshinExpert()), unit feature scales.
inline io::SelectionRecord tinySelection(const learn::RunConfig& c, const std::vector<StateTrajectory>& expert) {
  io::SelectionRecord sel;
  sel.model = cheetahModel();
  sel.expectation = c.expectation;
  sel.mu_e = core::meanFeatureExpectation(sel.model.features(), sel.model.normalizer(), expert, sel.expectation);
  sel.expert_mean_length = 60;
  sel.scores.assign(3, 1.0);
  sel.feature_scale = Eigen::VectorXd::Ones(3);
  return sel;
}

/// The IRL's inputs from the selection's model, mu_e, mean expert length and expert states
/// (no per-feature scale, no per-trajectory lengths).
inline learn::IrlInputs irlInputs(core::RewardModel initial, Eigen::VectorXd mu_e, double expert_mean_length,
                                  RowMatrixXd expert_states = {}) {
  learn::IrlInputs in;
  in.initial = std::move(initial);
  in.mu_e = std::move(mu_e);
  in.expert_mean_length = expert_mean_length;
  in.expert_states = std::move(expert_states);
  return in;
}

}  // namespace treward::learn_test
