// F-test: the numbers of sklearn.feature_selection.f_regression, never NaN.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "selection_test_util.h"
#include "treward/core/f_test.h"

using namespace treward;
using namespace treward::core;

TEST(FTest, MatchesSklearnFRegressionFixture) {
  const test::Csv X = test::readCsv("ftest_X.csv");
  const test::Csv y = test::readCsv("ftest_y.csv");
  const test::Csv expected = test::readCsv("ftest_expected.csv");
  const FTestResult r = fRegression(X.data, y.data.col(0));
  const Eigen::Index n = X.data.rows();
  ASSERT_EQ(r.f.size(), X.data.cols());
  for (Eigen::Index k = 0; k < X.data.cols(); ++k) {
    const double want_f = expected.data(k, 0), want_p = expected.data(k, 1);
    const double two_pass = expected.data(k, 2);
    // Rounding in r is amplified by 1 / (1 - r^2) = 1 + F / (n - 2) in F ...
    const double cond = 1.0 + two_pass / double(n - 2);
    // ... and sklearn's moment form sum x^2 - n mean^2 loses (mean / sd)^2 ulps of the variance.
    const auto x = X.data.col(k);
    const double var = (x.array() - x.mean()).square().mean();
    const double moment = var > 0 ? x.mean() * x.mean() / var : 0.0;
    EXPECT_NEAR(r.f[k], two_pass, 1e-12 * std::max(1.0, two_pass) + 1e-15 * cond * two_pass)
        << "column " << k << " vs centred sums";
    EXPECT_NEAR(r.f[k], want_f,
                1e-10 * std::max(1.0, want_f) + (1e-13 * cond + 4e-15 * moment) * want_f)
        << "column " << k << " vs sklearn";
    if (k == 3 || k == 4) continue;  // constant columns: see below
    if (want_p > 1e-100)
      EXPECT_NEAR(r.p_value[k], want_p, 1e-8 * want_p + 1e-13 + 1e-13 * cond * want_p)
          << "column " << k;
    else
      EXPECT_NEAR(std::log(r.p_value[k]), std::log(want_p), 0.05 * std::abs(std::log(want_p)))
          << "column " << k;
  }
  // The constant and the all-zero columns: F = 0, p = 1 exactly (sklearn: F ~1e-14 from
  // rounding for the constant 3.7, 0 for the zero column).
  EXPECT_EQ(r.f[3], 0.0);
  EXPECT_EQ(r.p_value[3], 1.0);
  EXPECT_EQ(r.f[4], 0.0);
  EXPECT_EQ(r.p_value[4], 1.0);
}

// For one numerator degree of freedom F(1, m) is the square of Student's t(m); for m = 1 and
// m = 2 its tail has a closed form.
TEST(FTest, PValueMatchesClosedForms) {
  for (const double f : {0.01, 0.5, 1.0, 3.7, 25.0, 1e4}) {
    const double t = std::sqrt(f);
    EXPECT_NEAR(fisherSurvival(f, 1, 1), 1.0 - 2.0 / M_PI * std::atan(t), 1e-14) << f;
    EXPECT_NEAR(fisherSurvival(f, 1, 2), 1.0 - t / std::sqrt(2.0 + f), 1e-14) << f;
  }
  EXPECT_EQ(fisherSurvival(0.0, 1, 10), 1.0);
  EXPECT_EQ(fisherSurvival(std::numeric_limits<double>::max(), 1, 10), 0.0);
  EXPECT_THROW(fisherSurvival(1.0, 0, 10), std::invalid_argument);
}

TEST(FTest, PerfectCorrelationAndConstantTarget) {
  Eigen::MatrixXd X(6, 3);
  Eigen::VectorXd y(6);
  y << 1, 2, 3, 4, 5, 7;
  X.col(0) = 2.0 * y.array() + 1.0;
  X.col(1) = -y;
  X.col(2) << 1, -1, 1, -1, 1, -1;
  const FTestResult r = fRegression(X, y);
  EXPECT_EQ(r.f[0], std::numeric_limits<double>::max());
  EXPECT_EQ(r.p_value[0], 0.0);
  EXPECT_EQ(r.f[1], std::numeric_limits<double>::max());
  EXPECT_GT(r.f[2], 0.0);
  EXPECT_LT(r.f[2], 10.0);
  const FTestResult c = fRegression(X, Eigen::VectorXd::Constant(6, -3.25));
  EXPECT_EQ(c.f, Eigen::VectorXd::Zero(3));
  EXPECT_EQ(c.p_value, Eigen::VectorXd::Ones(3));
}

TEST(FTest, NeverNaNOnDegenerateColumns) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> nd;
  const int n = 30;
  Eigen::MatrixXd X(n, 6);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    y[i] = nd(rng);
    X(i, 0) = 1e300;                  // huge constant
    X(i, 1) = 1e-300;                 // tiny constant
    X(i, 2) = 0.1 + 1e-17 * nd(rng);  // constant up to rounding
    X(i, 3) = nd(rng) * 1e-150;       // tiny but genuine
    X(i, 4) = nd(rng) * 1e150;        // huge but genuine
    X(i, 5) = 3.0 * y[i];
  }
  const FTestResult r = fRegression(X, y);
  EXPECT_TRUE(r.f.allFinite());
  EXPECT_TRUE(r.p_value.allFinite());
  EXPECT_EQ(r.f[0], 0.0);
  EXPECT_EQ(r.f[1], 0.0);
  EXPECT_EQ(r.f[2], 0.0);
  EXPECT_GT(r.f[3], 0.0);
  EXPECT_GT(r.f[4], 0.0);
  EXPECT_GT(r.f[5], 1e10);
  for (Eigen::Index k = 0; k < 6; ++k) {
    EXPECT_GE(r.p_value[k], 0.0);
    EXPECT_LE(r.p_value[k], 1.0);
  }
}

TEST(FTest, BadInputIsRejected) {
  EXPECT_THROW(fRegression(Eigen::MatrixXd::Random(2, 3), Eigen::VectorXd::Random(2)),
               std::invalid_argument);
  EXPECT_THROW(fRegression(Eigen::MatrixXd::Random(5, 3), Eigen::VectorXd::Random(4)),
               std::invalid_argument);
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 3);
  X(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    fRegression(X, Eigen::VectorXd::Random(5));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("X(2, 1)"), std::string::npos) << e.what();
  }
}
