#include "treward/core/f_test.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/fisher_f.hpp>

namespace treward::core {

namespace {
// A column whose centred norm is at most this fraction of its uncentred norm is constant up to
// rounding of its mean.
constexpr double kConstantTolerance = 1e-12;

using NoThrowPolicy = boost::math::policies::policy<
    boost::math::policies::domain_error<boost::math::policies::errno_on_error>,
    boost::math::policies::overflow_error<boost::math::policies::errno_on_error>,
    boost::math::policies::underflow_error<boost::math::policies::errno_on_error>,
    boost::math::policies::evaluation_error<boost::math::policies::errno_on_error>>;
}  // namespace

double fisherSurvival(double f, double d1, double d2) {
  if (!(d1 > 0.0) || !(d2 > 0.0) || !std::isfinite(d1) || !std::isfinite(d2))
    throw std::invalid_argument("F distribution: degrees of freedom must be finite and > 0 (got " +
                                std::to_string(d1) + ", " + std::to_string(d2) + ")");
  if (std::isnan(f)) throw std::invalid_argument("F distribution: statistic is NaN");
  if (f <= 0.0) return 1.0;
  if (f >= std::numeric_limits<double>::max()) return 0.0;
  const boost::math::fisher_f_distribution<double, NoThrowPolicy> dist(d1, d2);
  const double p = boost::math::cdf(boost::math::complement(dist, f));
  if (std::isnan(p)) return 0.0;
  return std::min(1.0, std::max(0.0, p));
}

FTestResult fRegression(const Eigen::Ref<const Eigen::MatrixXd>& X,
                        const Eigen::Ref<const Eigen::VectorXd>& y) {
  const Eigen::Index n = X.rows();
  const Eigen::Index K = X.cols();
  if (y.size() != n)
    throw std::invalid_argument("F-test: y has " + std::to_string(y.size()) + " values but X has " +
                                std::to_string(n) + " rows");
  if (n < 3)
    throw std::invalid_argument("F-test: needs at least 3 samples (got " + std::to_string(n) +
                                "), the test has n - 2 degrees of freedom");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(y[i]))
      throw std::invalid_argument("F-test: y[" + std::to_string(i) + "] is not finite");
  if (!X.allFinite()) {
    for (Eigen::Index k = 0; k < K; ++k)
      for (Eigen::Index i = 0; i < n; ++i)
        if (!std::isfinite(X(i, k)))
          throw std::invalid_argument("F-test: X(" + std::to_string(i) + ", " + std::to_string(k) +
                                      ") is not finite");
  }
  FTestResult out;
  out.f.setZero(K);
  out.p_value.setOnes(K);
  const double dof = static_cast<double>(n - 2);
  const Eigen::VectorXd yc = y.array() - y.mean();
  const double ynorm = yc.stableNorm();
  if (!(ynorm > kConstantTolerance * y.stableNorm()) || ynorm == 0.0) return out;  // constant y
  Eigen::VectorXd xc(n);
  for (Eigen::Index k = 0; k < K; ++k) {
    const auto x = X.col(k);
    xc = x.array() - x.mean();
    const double xnorm = xc.stableNorm();
    if (xnorm == 0.0 || !(xnorm > kConstantTolerance * x.stableNorm()))
      continue;  // constant column
    double r = xc.dot(yc) / xnorm / ynorm;
    r = std::max(-1.0, std::min(1.0, r));
    const double r2 = r * r;
    if (r2 >= 1.0) {
      out.f[k] = std::numeric_limits<double>::max();
      out.p_value[k] = 0.0;
      continue;
    }
    const double f = r2 / (1.0 - r2) * dof;
    out.f[k] = f;
    out.p_value[k] = fisherSurvival(f, 1.0, dof);
  }
  return out;
}

}  // namespace treward::core
