#pragma once
/// @file reward_model.h
/// @brief The transparent reward R(s) = sum_k theta_k * phi_k(z(s)): evaluation, per-term
///        contributions, readable expressions, amendment. Its YAML form is
///        io/reward_model_file.h.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/monomial.h"
#include "treward/core/normalizer.h"
#include "treward/core/types.h"

namespace treward::core {

/// @brief A request to change weights of existing terms (mirrors treward/AmendWeights).
///
/// Terms are addressed by @c index or by @c expr (exactly one of the two is non-empty); new
/// values come from @c weight (absolute) or @c scale (factor on the current weight), with one
/// value per addressed term.
struct Amendment {
  std::vector<uint32_t> index;
  std::vector<std::string> expr;
  std::vector<double> weight;
  std::vector<double> scale;
};

/// @brief Largest state dimension of a reward model. Monomial indices are uint16 anyway; the
///        bound keeps a model from the topic or a file from making every user allocate
///        per-dimension tables (names, normalizer, scratch) of arbitrary size, and is far above
///        any robot state (11..27 dimensions for the MuJoCo tasks).
inline constexpr int kMaxRewardStateDim = 10000;

/// @brief The one validation of a reward model, run by the RewardModel constructor and therefore
///        by every way a model is made: the YAML loader, rosio::fromMsg (the reward_server's
///        model topic, the irl_learner's feature_selection), the selection and the services.
///
/// Checks, in this order: state dimension in 1..kMaxRewardStateDim; one non-empty state name
/// per dimension, without '*^+- ' and not repeated; one weight per term; then per term: the
/// monomial (validateMonomial(): index in range, no index twice, power in
/// 1..kMaxMonomialPower, total degree <= kMaxMonomialDegree), a finite weight, the readable
/// expression (if given) parsing to the same monomial as index/power, and no term repeating an
/// earlier one. The normalizer's own values (sizes, finite, scale > 0, clip low < high) are
/// checked where it is built, by the Normalizer constructors; here its dimension is.
///
/// @param state_names one per dimension, or empty for s0, s1, ...
/// @param normalizer  defines the state dimension
/// @param monomials   the terms
/// @param weights     one per term
/// @param term_exprs  empty, or one readable monomial per term ("" = not given), e.g. the
///                    `expr` of a message or file term
/// @throw ModelPartError naming the part: term number (-1 for names, dimension, sizes) and
///        field, e.g. "term 3 (rootx_vel^2): power[0] = 65535 is out of range 1..64".
void validateRewardModelParts(const std::vector<std::string>& state_names,
                              const Normalizer& normalizer, const std::vector<Monomial>& monomials,
                              const Eigen::VectorXd& weights,
                              const std::vector<std::string>& term_exprs = {});

/// @brief Transparent reward model.
///
/// Evaluation is the one code path used by the simulator loop, the reward_server node and the
/// evaluation tools.
class RewardModel {
 public:
  RewardModel() = default;
  /// @brief Build and validate a model.
  /// @param task        free text, e.g. "half_cheetah"
  /// @param state_names one per state dimension; empty = s0, s1, ...
  /// @param normalizer  z = (s - offset) / scale, dimension = state dimension
  /// @param monomials   the terms' monomials
  /// @param weights     one weight per monomial
  /// @param term_exprs  optional readable form of each term (see validateRewardModelParts());
  ///                    checked, not stored (the model prints its own, termExpr())
  /// @throw ModelPartError (a std::invalid_argument) from validateRewardModelParts(), naming
  ///        the term and field.
  RewardModel(std::string task, std::vector<std::string> state_names, Normalizer normalizer,
              std::vector<Monomial> monomials, Eigen::VectorXd weights,
              const std::vector<std::string>& term_exprs = {});

  const std::string& task() const { return task_; }
  const std::vector<std::string>& stateNames() const { return state_names_; }
  const Normalizer& normalizer() const { return normalizer_; }
  const std::vector<Monomial>& monomials() const { return monomials_; }
  const Eigen::VectorXd& weights() const { return weights_; }
  const FeatureEvaluator& features() const { return evaluator_; }
  int dim() const { return normalizer_.dim(); }
  int numTerms() const { return static_cast<int>(monomials_.size()); }
  uint32_t revision() const { return revision_; }
  void setRevision(uint32_t r) { revision_ = r; }

  /// @brief Replace all weights.
  /// @throw std::invalid_argument if the size differs from numTerms() or a value is not finite.
  void setWeights(const Eigen::VectorXd& weights);

  /// R(s) for one raw state of dim() values. No allocation once warm.
  double evaluate(const double* s) const;
  /// R(s) for one raw state. @throw std::invalid_argument if the size is not dim().
  double evaluate(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// @brief Per-term contributions weight_k * phi_k(z(s)) into @p term_values (numTerms()
  ///        values); returns their sum R(s). No allocation once warm.
  double evaluateTerms(const double* s, double* term_values) const;
  /// phi(z(s)) for one raw state into @p phi (numTerms() values). No allocation once warm.
  void featuresOf(const double* s, double* phi) const;
  /// @brief phi(z(s)) for many raw states (n x dim, row-major) into @p phi (n x numTerms,
  ///        column-major).
  void featuresBatch(const Eigen::Ref<const RowMatrixXd>& states, Eigen::MatrixXd& phi) const;
  /// R(s) for many raw states (n x dim).
  Eigen::VectorXd evaluateBatch(const Eigen::Ref<const RowMatrixXd>& states) const;

  /// Readable monomial of term @p k with the model's state names.
  std::string termExpr(int k) const;
  /// @brief Whole reward, e.g. "1.59*rootx_vel - 0.83*rooty*bthigh_vel", weights printed with
  ///        @p precision significant digits.
  std::string expression(int precision = 3) const;
  /// Index of the term whose monomial equals @p expr parsed with the state names; -1 if none.
  /// @throw std::invalid_argument if @p expr does not parse.
  int findTerm(const std::string& expr) const;

  /// @brief Apply an amendment all-or-nothing.
  /// @return a one-line description of what changed
  /// @throw std::invalid_argument naming the problem (empty request, both or neither of
  ///        index/expr, both or neither of weight/scale, length mismatch, unknown index or
  ///        expression, non-finite value, a term addressed twice); the model is then unchanged.
  std::string amend(const Amendment& a);

 private:
  std::string task_;
  std::vector<std::string> state_names_;
  Normalizer normalizer_;
  std::vector<Monomial> monomials_;
  Eigen::VectorXd weights_;
  FeatureEvaluator evaluator_;
  uint32_t revision_ = 0;
};

}  // namespace treward::core
