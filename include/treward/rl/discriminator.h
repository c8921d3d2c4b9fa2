#pragma once
/// @file discriminator.h
/// @brief The classifiers of the adversarial baselines (state-only GAIL and AIRL): networks
///        that tell expert transitions from learner transitions, their loss and its gradient,
///        one Adam step, and the reward a learner gets from them. ROS-free, on the project's
///        MLP (mlp.h) and Adam (adam.h), in double precision.
///
/// Both are trained on binary cross-entropy with the expert as class 1. Each class weighs half
/// whatever its batch size, and a logit penalty `logit_penalty * mean(logit^2)` keeps the
/// logits from running away once the classes separate (the stabiliser; a gradient penalty would
/// need a second-order pass through the hand-written MLP).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/types.h"
#include "treward/rl/adam.h"
#include "treward/rl/mlp.h"

namespace treward::rl {

/// log(1 + e^x), without overflow.
double softplus(double x);

/// Loss of one batch and how well each class is told apart (share with the right sign).
struct ClassifierLoss {
  double loss = 0;
  double accuracy_expert = 0;   ///< share of expert rows with logit > 0
  double accuracy_learner = 0;  ///< share of learner rows with logit < 0
};

/// The classification loss of expert logits @p le and learner logits @p la, and its derivative
/// with respect to each logit (@p dle, @p dla; may be null).
ClassifierLoss classifierLoss(const Eigen::VectorXd& le, const Eigen::VectorXd& la, double logit_penalty,
                              Eigen::VectorXd* dle, Eigen::VectorXd* dla);

/// @brief GAIL's discriminator, state-only: logit l(x) = MLP(x), D(x) = sigmoid(l(x)) the
///        probability that x is the expert's. x is a transition's features; the caller passes
///        (s, s') concatenated, so the learner's actions are never seen (observation-only
///        imitation; a state-only x = s' alone cannot tell a transition the dynamics allow from
///        one they do not).
class GailDiscriminator {
 public:
  /// @throw std::invalid_argument for input_dim < 1, an empty or non-positive hidden layer,
  ///        lr <= 0 or logit_penalty < 0.
  GailDiscriminator(int input_dim, const std::vector<int>& hidden, double lr, double logit_penalty, uint64_t seed);

  /// Logits of the rows of @p x (rows x input_dim).
  Eigen::VectorXd logits(const RowMatrixXd& x) const;
  /// @brief The loss on an expert and a learner batch, and its gradient with respect to
  ///        params() (written into @p grad when not null).
  ClassifierLoss lossAndGradient(const RowMatrixXd& expert, const RowMatrixXd& learner,
                                 std::vector<double>* grad) const;
  /// One Adam step on the batches; returns the loss before the step.
  ClassifierLoss update(const RowMatrixXd& expert, const RowMatrixXd& learner);
  /// @brief The learner's reward, -log(1 - D(x)) = softplus(l(x)): positive, the original
  ///        GAIL form (a learner is paid for every transition that looks like the expert's, so a
  ///        task with termination is not taught to end its episodes early).
  Eigen::VectorXd reward(const RowMatrixXd& x) const;

  std::vector<double>& params() { return params_; }
  const std::vector<double>& params() const { return params_; }
  const MlpShape& shape() const { return shape_; }
  int inputDim() const { return shape_.inputDim(); }
  /// The optimiser (moments and step count, for checkpoints).
  Adam<double>& optimiser() { return adam_; }
  const Adam<double>& optimiser() const { return adam_; }

 private:
  MlpShape shape_;
  std::vector<double> params_;
  double logit_penalty_;
  Adam<double> adam_;
};

/// One batch of AIRL transitions: states, next states, whether the next state is terminal, and
/// the learner policy's log-probability of the action taken.
struct AirlBatch {
  RowMatrixXd s, s_next;
  Eigen::VectorXd terminal;  ///< 1 where s_next ends the episode (no gamma h(s_next)), else 0
  Eigen::VectorXd log_pi;    ///< log pi(a | s) under the current learner policy
};

/// @brief AIRL's discriminator in the disentangled form: f(s, s') = g(s) + gamma h(s') - h(s)
///        (h(s') dropped at a terminal s'), logit = f - log pi(a|s), so
///        D = exp(f) / (exp(f) + pi(a|s)). g(s) is the recovered, state-only reward; h shapes.
class AirlDiscriminator {
 public:
  /// @throw std::invalid_argument as GailDiscriminator, or gamma outside [0, 1].
  AirlDiscriminator(int state_dim, const std::vector<int>& hidden, double gamma, double lr, double logit_penalty,
                    uint64_t seed);

  /// f(s, s') per row of @p b.
  Eigen::VectorXd f(const AirlBatch& b) const;
  /// The recovered reward g(s) per row of @p s.
  Eigen::VectorXd g(const RowMatrixXd& s) const;
  /// @brief The loss on an expert and a learner batch (logits f - log pi), and its gradient
  ///        with respect to params() = [g's parameters, h's parameters].
  ClassifierLoss lossAndGradient(const AirlBatch& expert, const AirlBatch& learner, std::vector<double>* grad) const;
  ClassifierLoss update(const AirlBatch& expert, const AirlBatch& learner);
  /// The learner's reward, log D - log(1 - D) = f(s, s') - log pi(a|s), per row.
  Eigen::VectorXd reward(const AirlBatch& b) const;

  std::vector<double>& params() { return params_; }
  const std::vector<double>& params() const { return params_; }
  const MlpShape& gShape() const { return g_shape_; }
  const MlpShape& hShape() const { return h_shape_; }
  double gamma() const { return gamma_; }
  Adam<double>& optimiser() { return adam_; }
  const Adam<double>& optimiser() const { return adam_; }

 private:
  Eigen::VectorXd logits(const AirlBatch& b) const;
  MlpShape g_shape_, h_shape_;
  std::vector<double> params_;  ///< g's, then h's
  double gamma_, logit_penalty_;
  Adam<double> adam_;
};

/// The two discriminators: GAIL's D on (s, s'), AIRL's g and h.
enum class DiscriminatorKind { Gail, Airl };
/// "gail", "airl" (the file's and the run files' names).
std::string discriminatorKindName(DiscriminatorKind kind);

/// @brief The discriminator file of an adversarial run (`discriminator.bin`; checkpoints use
///        the same format with the optimiser state), little-endian: magic "TRWDSC01" | u32
///        version = 1 | string kind ("gail" | "airl") | i32 state_dim | i32 n_hidden,
///        hidden[n_hidden] | f64 gamma | f64 input_mean[state_dim], input_scale[state_dim] |
///        vector f64 params | i64 adam_steps | vector f64 adam_m, adam_v | u64 checksum of all
///        preceding bytes. Vectors are (u64 count, data); the Adam vectors are empty when no
///        optimiser state is kept.
struct DiscriminatorFile {
  DiscriminatorKind kind = DiscriminatorKind::Gail;  ///< gail (params: D on (s, s')) or airl (g's, then h's)
  int state_dim = 0;
  std::vector<int> hidden;
  double gamma = 0.99;       ///< AIRL's discount in f (recorded for GAIL too)
  Eigen::VectorXd input_mean, input_scale;  ///< states enter the networks as (s - mean) / scale
  std::vector<double> params;
  long adam_steps = 0;
  std::vector<double> adam_m, adam_v;

  /// @brief Write atomically. @throw std::runtime_error naming the file.
  void save(const std::string& path) const;
  /// @brief Read and check a file (framing, checksum, sizes against the architecture).
  /// @throw std::runtime_error naming the file and the problem.
  static DiscriminatorFile load(const std::string& path);
};

}  // namespace treward::rl
