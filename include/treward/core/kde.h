#pragma once
/// @file kde.h
/// @brief Exact multivariate Gaussian kernel density estimation with blocked matrix products.
///
/// Two bandwidth conventions are supported:
///  - **scipy** (`scipy.stats.gaussian_kde`, default): kernel covariance = factor^2 * C, where C
///    is the data covariance (ddof = 1) and factor is Scott's n^(-1/(d+4)) or Silverman's
///    (n (d+2) / 4)^(-1/(d+4)) rule, or a given number.
///  - **sklearn** (`sklearn.neighbors.KernelDensity`, the authors' code): isotropic kernel with
///    standard deviation h on the data as given; h is the same Scott / Silverman expression
///    (sklearn's bandwidth="scott" / "silverman") or a given number.
///
/// log p(x) = log( 1/n sum_j N(x; x_j, Sigma) ), with the same normalisation constants as
/// scipy's logpdf and sklearn's score_samples. It is computed exactly (no tree, no truncation):
/// points are whitened with the Cholesky factor of Sigma, the exponents
/// -|y_i - y_j|^2 / 2 = y_i.y_j - |y_i|^2/2 - |y_j|^2/2 come out of one GEMM per block of
/// queries x block of references, and each query's sum of exponentials is accumulated block by
/// block (never an n x n matrix). Because every exponent is <= 0 the sum cannot overflow; a
/// query whose sum would underflow (all references further than ~37 kernel widths) is redone
/// with an explicit running-maximum log-sum-exp, so the result is the exact log-density to
/// rounding (relative error ~1e-13 in the density) for every query. Results are bitwise
/// reproducible: they do not depend on the number of threads or on scheduling.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "treward/core/strings.h"
#include "treward/core/types.h"

namespace treward::core {

/// Bandwidth rule.
enum class BandwidthRule {
  Scott,     ///< n^(-1/(d+4))
  Silverman  ///< (n (d+2) / 4)^(-1/(d+4))
};

/// Which library's bandwidth convention to follow.
enum class KdeConvention {
  Scipy,   ///< kernel covariance = factor^2 * data covariance (ddof = 1)
  Sklearn  ///< kernel covariance = h^2 * identity
};

/// @brief Parse "scott" / "silverman" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
BandwidthRule parseBandwidthRule(const std::string& name);
/// Name as accepted by parseBandwidthRule().
std::string toString(BandwidthRule rule);
/// @brief Parse "scipy" / "sklearn" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
KdeConvention parseKdeConvention(const std::string& name);
/// Name as accepted by parseKdeConvention().
std::string toString(KdeConvention convention);
/// The names of the conventions and rules, for config readers.
const EnumNames<KdeConvention>& kdeConventionNames();
const EnumNames<BandwidthRule>& bandwidthRuleNames();

/// @brief The rule's factor for @p n points in @p d dimensions (scipy's scotts_factor /
///        silverman_factor with n_eff = n; sklearn's bandwidth="scott"/"silverman").
/// @throw std::invalid_argument if n < 1 or d < 1.
double bandwidthFactor(BandwidthRule rule, double n, int d);

/// Options of a GaussianKde.
struct KdeOptions {
  BandwidthRule rule = BandwidthRule::Scott;  ///< used when bandwidth == 0
  KdeConvention convention = KdeConvention::Scipy;
  /// > 0: explicit value instead of the rule (scipy: the factor; sklearn: h).
  double bandwidth = 0.0;
  /// @brief 0 = exact over all data points. Otherwise at most this many reference points are
  ///        drawn uniformly without replacement (seeded by @c seed); the bandwidth and the
  ///        covariance still come from all data points. The result then estimates the full KDE:
  ///        the density estimate is unbiased, with relative standard error
  ///        sqrt((1 - m/n) / m) * sd_j(K(x, x_j)) / mean_j(K(x, x_j)) for m references, and the
  ///        log-density is biased low by about half its squared relative error (see
  ///        GaussianKde::logDensity() for a per-query estimate of that error). At the data
  ///        points themselves (logDensityAtData()) each point's own kernel is kept exactly and
  ///        only the others are sampled. docs/selection.md has measured errors.
  std::size_t max_reference_points = 0;
  uint64_t seed = 0;  ///< subsampling seed
  int threads = 0;    ///< worker threads, 0 = all cores
};

/// @brief Gaussian KDE fitted on a set of points (one per row). Immutable after construction;
///        evaluation is thread-safe and itself uses KdeOptions::threads threads.
class GaussianKde {
 public:
  GaussianKde() = default;
  /// @brief Fit on @p data (n x d, one point per row).
  ///
  /// In the scipy convention a kernel covariance that is not positive definite (a constant
  /// dimension, collinear dimensions, fewer points than dimensions) is handled by an
  /// eigen-decomposition: directions with variance below 1e-12 x the largest are dropped and
  /// the KDE is the (normalised) density on the remaining subspace; rank() tells the number of
  /// directions kept. (scipy raises a LinAlgError in that case.)
  /// @throw std::invalid_argument if data has no rows or no columns, a value is not finite, the
  ///        bandwidth is not finite or <= 0, or the data have zero variance in every direction
  ///        (scipy convention).
  explicit GaussianKde(const Eigen::Ref<const RowMatrixXd>& data, const KdeOptions& options = {});

  int dim() const { return dim_; }
  /// Number of directions the kernel spans (dim() unless the covariance was degenerate).
  int rank() const { return rank_; }
  std::size_t numData() const { return n_data_; }
  /// Number of reference points summed over (numData() unless subsampled).
  std::size_t numReference() const { return n_ref_; }
  bool subsampled() const { return n_ref_ != n_data_; }
  /// scipy convention: the covariance factor; sklearn convention: h.
  double factor() const { return factor_; }
  /// Kernel covariance (dim x dim).
  const Eigen::MatrixXd& kernelCovariance() const { return kernel_cov_; }
  const KdeOptions& options() const { return options_; }

  /// @brief log p(x) for every row of @p queries (m x dim()).
  /// @param subsample_rel_error if not null and the KDE is subsampled, receives per query the
  ///        estimated relative standard error of the density (= standard error of the
  ///        log-density to first order) caused by subsampling; zeros when not subsampled.
  /// @throw std::invalid_argument if the column count differs from dim() or a value is not
  ///        finite (the message names the row).
  Eigen::VectorXd logDensity(const Eigen::Ref<const RowMatrixXd>& queries,
                             Eigen::VectorXd* subsample_rel_error = nullptr) const;

  /// @brief log p(x_i) at every fitted data point, in input order. When not subsampled this
  ///        uses the symmetry of the kernel (each pair is computed once), about twice as fast
  ///        as logDensity() on the same points; the results agree to rounding.
  ///
  /// When subsampled, each point's own kernel K(0) is added exactly and only the other points
  /// are sampled: p(x_i) ~ (K(0) + (n - 1) mean_{j in S, j != i} K(x_i, x_j)) / n, again an
  /// unbiased estimate of the full KDE. (At a data point in many dimensions the own kernel is
  /// often the largest term by far; leaving it to chance, as logDensity() on the data points
  /// would, makes the error huge for the points that are not drawn.) @p subsample_rel_error
  /// then estimates the relative error of that estimate.
  Eigen::VectorXd logDensityAtData(Eigen::VectorXd* subsample_rel_error = nullptr) const;

  /// Block sizes of the blocked evaluation (queries x references per GEMM).
  static constexpr int kQueryBlock = 128;
  static constexpr int kReferenceBlock = 512;
  static constexpr int kSymmetricBlock = 256;

  /// @brief Leave-one-group-out log-density at every data point: for point i of group g,
  ///        log( 1/(n - n_g) sum_{j not in g} N(x_i; x_j, Sigma) ) with the kernel fitted on
  ///        all points. Used with one group per trajectory, it scores a trajectory's states by
  ///        the other trajectories only, so a point's own kernel (and its trajectory's
  ///        neighbours) cannot dominate. Always exact (ignores subsampling).
  /// @param group one id per data row (any integers)
  /// @throw std::invalid_argument if group has another size than numData(), or a group holds
  ///        every point (nothing is left out of it).
  Eigen::VectorXd logDensityAtDataLeaveGroupOut(const std::vector<int>& group) const;

 private:
  // Augmented reference rows [y, 1, -|y|^2/2] and the matching query rows [y, -|y|^2/2, 1]
  // make one GEMM produce -|y_q - y_r|^2 / 2 directly.
  void whitenRows(const Eigen::Ref<const RowMatrixXd>& x, RowMatrixXd& aug_query) const;
  // self_pos: per query its row in the reference set (-1: not a reference) for the
  // exact-self-term estimator at data points; nullptr for arbitrary queries.
  Eigen::VectorXd evaluate(const Eigen::Ref<const RowMatrixXd>& query_aug,
                           Eigen::VectorXd* rel_error, const Eigen::Index* self_pos) const;
  Eigen::VectorXd evaluateSymmetric() const;
  // sum_j exp(-|y_i - y_j|^2 / 2) at every data point over all data points (group: only those
  // of another group), each pair computed once
  Eigen::VectorXd symmetricKernelSums(const std::vector<int>* group) const;

  KdeOptions options_;
  int dim_ = 0;
  int rank_ = 0;
  std::size_t n_data_ = 0;
  std::size_t n_ref_ = 0;
  double factor_ = 0.0;
  double log_norm_ = 0.0;
  Eigen::VectorXd mean_;
  Eigen::MatrixXd kernel_cov_;
  Eigen::MatrixXd whiten_;  ///< rank x dim: y = whiten_ * (x - mean_)
  RowMatrixXd data_aug_;    ///< n_data x (rank + 2), reference form, all data points
  RowMatrixXd ref_aug_;     ///< n_ref x (rank + 2) when subsampled (else empty: data_aug_)
  std::vector<Eigen::Index> ref_index_;  ///< data row of each reference when subsampled
};

}  // namespace treward::core
