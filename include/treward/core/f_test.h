#pragma once
/// @file f_test.h
/// @brief Univariate linear-regression F-test per column, the statistic of
///        sklearn.feature_selection.f_regression(X, y) (center=True, force_finite=True).
#include <Eigen/Core>

namespace treward::core {

/// F-statistics and p-values, one per column of X.
struct FTestResult {
  Eigen::VectorXd f;        ///< F = r^2 / (1 - r^2) * (n - 2), r = Pearson correlation
  Eigen::VectorXd p_value;  ///< survival function of F(1, n - 2) at f
};

/// @brief Survival function P(F > f) of the Fisher F(d1, d2) distribution (boost.math).
///        f <= 0 gives 1, f = +inf (or the largest double) gives 0.
/// @throw std::invalid_argument if d1 or d2 is not > 0 or f is NaN.
double fisherSurvival(double f, double d1, double d2);

/// @brief Per-column F-test of X (n x K, one sample per row) against y (n values).
///
/// r_k = sum_i (x_ik - mean_k)(y_i - mean_y) / (|x_k - mean_k| |y - mean_y|), computed with
/// centred (two-pass) sums, F_k = r_k^2 / (1 - r_k^2) * (n - 2) and p_k = P(F(1, n-2) > F_k).
/// This is sklearn's f_regression to rounding (sklearn uses the moment form
/// sum x^2 - n mean^2 for the column norms, which only matters for columns whose mean is many
/// orders of magnitude above their spread). Like sklearn with force_finite=True the result is
/// never NaN:
///  - a constant column (centred norm <= 1e-12 x its uncentred norm, or zero) or a constant y
///    gives F = 0, p = 1;
///  - a perfectly (anti-)correlated column (r^2 >= 1 after rounding) gives
///    F = std::numeric_limits<double>::max(), p = 0.
/// @throw std::invalid_argument if X has fewer than 3 rows, y's length differs from X's rows,
///        or a value is not finite (the message names row and column).
FTestResult fRegression(const Eigen::Ref<const Eigen::MatrixXd>& X,
                        const Eigen::Ref<const Eigen::VectorXd>& y);

}  // namespace treward::core
