#pragma once
/// @file metrics.h
/// @brief Evaluation measurements: Pearson correlation, exact Wasserstein distances between
///        empirical state distributions (optimal assignment), and the 1-D Wasserstein distance.
///
/// ROS-free, Eigen only. Checked against scipy (pearsonr, wasserstein_distance,
/// linear_sum_assignment) by test/core/test_metrics.cpp with the fixtures written by
/// test/fixtures/make_metrics_fixtures.py.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "treward/core/types.h"

namespace treward::core {

/// @brief Pearson correlation coefficient of @p x and @p y (two-pass, centred sums; clamped
///        to [-1, 1]).
/// @throw std::invalid_argument when the sizes differ, there are fewer than 2 values, a value
///        is NaN/Inf (names the vector and index) or a vector is constant (zero variance;
///        names which one).
double pearson(const Eigen::VectorXd& x, const Eigen::VectorXd& y);

/// A solution of a square linear assignment problem.
struct Assignment {
  std::vector<int> row_to_col;  ///< row i is assigned column row_to_col[i] (a permutation)
  double total_cost = 0;        ///< sum_i cost(i, row_to_col[i])
};

/// @brief Exact minimum-cost perfect matching of a dense square cost matrix: shortest
///        augmenting paths with dual potentials (Hungarian / Jonker-Volgenant form), O(n^3)
///        time, O(n) memory besides the matrix.
/// @param cost n x n, finite values (any sign)
/// @throw std::invalid_argument if @p cost is not square, is empty or holds NaN/Inf.
Assignment solveAssignment(const Eigen::Ref<const RowMatrixXd>& cost);

/// @brief 1-D Wasserstein-1 distance of two samples with uniform weights, from the sorted
///        CDFs: integral |F_x(t) - F_y(t)| dt (what scipy.stats.wasserstein_distance computes).
///        Sizes may differ.
/// @throw std::invalid_argument if a sample is empty or holds NaN/Inf.
double wasserstein1d(const Eigen::VectorXd& x, const Eigen::VectorXd& y);

/// @brief Exact p-Wasserstein distance between two equal-size point sets with uniform weights
///        and Euclidean ground distance: W_p = (min over permutations sigma of
///        mean_i |a_i - b_sigma(i)|^p)^(1/p), solved as an optimal assignment (solveAssignment
///        on the dense cost matrix |a_i - b_j|^p, n^2 doubles: 8 MB at n = 1000, 32 MB at
///        n = 2000). Measured on the 2-core development machine (Release, -mavx2, load ~4,
///        17-D Gaussian point sets of different mean and spread): n = 500 0.07 s, n = 1000
///        0.24 s (p = 1) / 0.19 s (p = 2), n = 2000 1.9 s (p = 1 and 2); roughly n^3.
/// @param a n x d, one point per row
/// @param b n x d
/// @param p exponent >= 1
/// @throw std::invalid_argument when the row counts differ, a set is empty, the dimensions
///        differ, p < 1 or a value is NaN/Inf.
double wassersteinExact(const Eigen::Ref<const RowMatrixXd>& a, const Eigen::Ref<const RowMatrixXd>& b,
                        int p = 1);

/// Options of wassersteinSubsampled().
struct WassersteinOptions {
  /// States drawn from each set. A set with more rows is subsampled without replacement; both
  /// sets are always brought to the same size m = min(n, rows(a), rows(b)).
  int n = 1000;
  int p = 1;          ///< exponent of W_p
  uint64_t seed = 0;  ///< seeds the std::mt19937_64 of the subsampling
  /// Optional per-dimension scale: column j of both sets is divided by scale[j] before the
  /// distance is computed (empty = raw units). Pass the reward model's Normalizer::scale() to
  /// measure in the normalizer's units (z-score: expert standard deviations; MinMax: expert
  /// half-ranges). An offset is not needed: it cancels in every difference.
  Eigen::VectorXd scale;
};

/// What wassersteinSubsampled() measured.
struct WassersteinResult {
  double distance = 0;  ///< W_p of the two (sub)samples
  int n_used = 0;       ///< states used from each set (m)
  int rows_a = 0;       ///< states available in a
  int rows_b = 0;       ///< states available in b
  int p = 1;
};

/// @brief wassersteinExact() on equal-size uniform subsamples (without replacement, seeded) of
///        two state sets of possibly different sizes, optionally scaled per dimension.
///        Default n = 1000 (about 0.25 s; n = 2000 about 2 s, see wassersteinExact()).
/// @throw std::invalid_argument for n < 1, p < 1, an empty set, differing dimensions, a scale
///        of the wrong size or a scale value that is not finite and > 0 (names the index).
WassersteinResult wassersteinSubsampled(const Eigen::Ref<const RowMatrixXd>& a,
                                        const Eigen::Ref<const RowMatrixXd>& b,
                                        const WassersteinOptions& options = {});

}  // namespace treward::core
