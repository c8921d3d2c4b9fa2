#pragma once
/// @file monomial.h
/// @brief Monomials of the normalized state, candidate sets, and a batch evaluator that shares
///        partial products between monomials.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "treward/core/types.h"

namespace treward::core {

/// Largest exponent of one factor (parseMonomial(), validateMonomial()).
inline constexpr int kMaxMonomialPower = 64;
/// @brief Largest total degree of one monomial (validateMonomial()). Evaluation multiplies once
///        per unit of degree, so this bounds the cost of every term.
inline constexpr int kMaxMonomialDegree = 64;
/// @brief Largest state dimension candidateMonomials() (the feature selection) accepts.
///
/// The selection fits KDEs on the full state (and on pairs of consecutive states, 2d dimensions):
/// each holds a dense d x d (2d x 2d) kernel covariance, factorised in O(d^3), and a whitened
/// copy of every state. The candidate count alone (~max_candidates) does not bound d: degree 1
/// on d = 1e5 gives "only" 1e5 candidates but a 80 GB covariance. The robots this package
/// targets have 11..27 state dimensions; 1000 keeps the covariance at 32 MB and its
/// factorisation at seconds, and a KDE in more dimensions carries no density information.
inline constexpr int kMaxSelectionDim = 1000;

/// @brief An invalid part of a monomial or a reward model: std::invalid_argument that also
///        says where, so a caller can point at its own input (a YAML path, a message field).
class ModelPartError : public std::invalid_argument {
 public:
  /// @param term  0-based term number, -1 when the problem is not in one term
  /// @param field the field, e.g. "power[0]", "expr", "weight", "state_names[2]", "normalizer"
  /// @param what  the whole message
  ModelPartError(int term, std::string field, const std::string& what)
      : std::invalid_argument(what), term_(term), field_(std::move(field)) {}
  int term() const { return term_; }                  ///< term number, -1 = none
  const std::string& field() const { return field_; }  ///< field within the term / model

 private:
  int term_;
  std::string field_;
};

/// @brief One monomial prod_j z[index[j]]^power[j] of the normalized state z.
///
/// Canonical form: @c index strictly increasing, every @c power >= 1. Two monomials are equal
/// when their canonical forms are.
struct Monomial {
  std::vector<uint16_t> index;  ///< state dimensions, strictly increasing
  std::vector<uint16_t> power;  ///< exponent per index, >= 1

  /// Total degree (sum of powers).
  int degree() const;
  /// @brief Build from a multiset of state indices, e.g. {0, 0, 11} -> z0^2 * z11.
  /// @throw std::invalid_argument if @p factors is empty or holds a negative index.
  static Monomial fromFactors(std::vector<int> factors);
  /// The monomial as a sorted multiset of indices ({0, 0, 11} for z0^2 * z11).
  std::vector<int> factors() const;
  /// @brief Readable form with state names, e.g. "rootx_vel*rooty^2". Names are taken from
  ///        @p names when it covers the index, "s<i>" otherwise.
  std::string expr(const std::vector<std::string>& names) const;
  /// Value at the normalized state @p z (length > max index). No allocation.
  double evaluate(const double* z) const;

  bool operator==(const Monomial& o) const { return index == o.index && power == o.power; }
  bool operator!=(const Monomial& o) const { return !(*this == o); }
};

/// @brief Check a monomial: at least one factor, as many powers as indices, every index < @p dim
///        and strictly increasing (no index twice), every power in 1..kMaxMonomialPower, total
///        degree <= kMaxMonomialDegree.
/// @throw ModelPartError (term -1, field e.g. "power[1]") naming the offending entry.
void validateMonomial(const Monomial& m, int dim);

/// @brief Parse a monomial written with state names or s<i>, e.g. "rootx_vel*rooty^2",
///        "s8*s8*s0", "z3^2". Whitespace is ignored; repeated factors are merged.
/// @throw std::invalid_argument naming the unknown name or the malformed part, and naming the
///        token for a number that is too large (an s<i> index above 65535, an exponent above
///        kMaxMonomialPower, a total degree above kMaxMonomialDegree).
Monomial parseMonomial(const std::string& text, const std::vector<std::string>& names);

/// Default state names s0, s1, ..., s<dim-1>.
std::vector<std::string> defaultStateNames(int dim);

/// @brief Number of monomials of degree 1..max_degree in @p dim variables
///        (combinations with replacement): 363 / 1139 / 4059 for dim 11 / 17 / 27 at degree 3.
///        Saturates at the largest std::size_t instead of overflowing.
std::size_t candidateCount(int dim, int max_degree);

/// @brief All monomials of degree 1..@p max_degree in @p dim variables.
///
/// Order (documented, stable): by degree, then lexicographically by the sorted factor list.
/// For dim = 3, degree 2: z0, z1, z2, z0^2, z0*z1, z0*z2, z1^2, z1*z2, z2^2.
/// @throw std::invalid_argument if dim < 1, dim > kMaxSelectionDim or max_degree < 1.
std::vector<Monomial> candidateMonomials(int dim, int max_degree);

/// @brief Evaluates a fixed list of monomials on normalized states, sharing partial products.
///
/// The monomials are arranged in a prefix tree over their sorted factor lists: every node is
/// its parent times one z component, so each distinct prefix is multiplied once. For the full
/// degree-3 candidate set this is one multiplication per candidate.
class FeatureEvaluator {
 public:
  FeatureEvaluator() = default;
  /// @throw std::invalid_argument if a monomial is invalid for @p dim (see validateMonomial()).
  FeatureEvaluator(const std::vector<Monomial>& monomials, int dim);

  int dim() const { return dim_; }
  int numFeatures() const { return num_features_; }

  /// @brief phi for one normalized state: @p z has dim() values, @p phi receives
  ///        numFeatures() values. Uses a per-thread scratch buffer; no allocation once warm.
  void evaluate(const double* z, double* phi) const;

  /// @brief phi for many normalized states. @p z is n x dim (row-major); @p phi is resized to
  ///        n x numFeatures (column-major, so each feature is a contiguous column).
  ///        Scratch is reused across calls on the same thread (no allocation once warm).
  void evaluateBatch(const Eigen::Ref<const RowMatrixXd>& z, Eigen::MatrixXd& phi) const;

  /// @brief Sum over rows of phi(z): the feature expectation (sum form) of a block of states,
  ///        accumulated into @p sums (numFeatures() values) with row weights @p w (nullptr = 1).
  void accumulateBatch(const Eigen::Ref<const RowMatrixXd>& z, const double* w,
                       double* sums) const;

 private:
  struct Node {
    int parent;  ///< -1: root (value = z[var])
    int var;     ///< state component multiplied in
    int slot;    ///< output feature index, or -1 for an internal-only node
  };
  /// Per-thread n x (dim + nodes) scratch holding z and every node's value for each row.
  const Eigen::MatrixXd& nodeValues(const Eigen::Ref<const RowMatrixXd>& z) const;

  int dim_ = 0;
  int num_features_ = 0;
  std::vector<Node> nodes_;         ///< topological order: parents before children
  std::vector<int> feature_node_;   ///< node of each feature (features may repeat)
};

}  // namespace treward::core
