#pragma once
/// @file adversarial_config.h
/// @brief Settings of the adversarial baselines (state-only GAIL and AIRL over the IRL's SAC):
///        the `adversarial:` section of a profile. ROS-free.
#include <string>
#include <vector>

#include "treward/core/strings.h"

namespace treward::learn {

/// Which learner a run is: the transparent reward's IRL, or an adversarial baseline.
enum class LearnerKind {
  Irl,   ///< max-ent IRL on the selected monomials (the proposed method and its baselines)
  Gail,  ///< state-only GAIL: discriminator D(s, s'), learner reward -log(1 - D)
  Airl,  ///< state-only AIRL: f(s, s') = g(s) + gamma h(s') - h(s), learner reward f
  /// The reference: the same SAC, budget and expert-state resets on the task's ground-truth
  /// reward (the ceiling of an imitation learner at this budget); nothing is learned but SAC.
  GroundTruth
};
/// "irl", "gail", "airl", "ground_truth".
const core::EnumNames<LearnerKind>& learnerKindNames();

/// @brief The discriminator and its schedule. The SAC budget is the IRL's: irl.sac_steps_first
///        + (irl.iterations - 1) x irl.sac_steps_per_iteration env steps, the same iterations
///        (each ends with the learner's rollouts and a metrics row).
struct AdversarialConfig {
  std::vector<int> hidden{64, 64};      ///< hidden layers of D (GAIL) and of g and h (AIRL)
  double lr = 3e-4;                     ///< Adam step of the discriminator
  double logit_penalty = 0.01;          ///< penalty * mean(logit^2): the stabiliser
  long update_every = 1000;             ///< env steps between discriminator rounds
  int updates = 50;                     ///< discriminator steps per round: one per 10 SAC updates
                                        ///< at the recipe's 0.5 updates per env step
  int batch_size = 256;                 ///< expert and learner rows per step (each)
  /// Learner rows are drawn from the newest this many transitions of the replay buffer (the
  /// current policy's distribution, not the whole history).
  long learner_window = 50000;
  /// Random env steps before the first discriminator round (its reward is meaningless before;
  /// SAC's own learning_starts keeps the policy random meanwhile).
  long warmup = 5000;
  /// AIRL: the discriminator's logit is f(s, s') - log pi(a | s) (true, the AIRL form) or f(s, s')
  /// alone (false). Off-policy, log pi of a stored action under the current policy can be far
  /// from its value when it was taken, and the expert's actions are unknown (docs/baselines.md).
  bool airl_log_pi = true;
};

}  // namespace treward::learn
