// Gaussian KDE: exactness against a brute-force implementation and against scipy/sklearn.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include "selection_test_util.h"
#include "treward/core/kde.h"
#include "treward/core/parallel.h"

using namespace treward;
using namespace treward::core;

namespace {

RowMatrixXd correlatedCloud(std::mt19937_64& rng, int n, int d, double offset = 0.0) {
  std::normal_distribution<double> nd;
  RowMatrixXd x(n, d);
  for (int i = 0; i < n; ++i) {
    double prev = 0.0;
    for (int j = 0; j < d; ++j) {
      prev = 0.6 * prev + nd(rng) * (1.0 + 0.3 * j);
      x(i, j) = prev + offset * j;
    }
  }
  return x;
}

// |a - b| <= tol * max(1, |b|)
void expectClose(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double tol,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], b[i], tol * std::max(1.0, std::abs(b[i]))) << what << " row " << i;
}

}  // namespace

TEST(Kde, BandwidthRules) {
  EXPECT_DOUBLE_EQ(bandwidthFactor(BandwidthRule::Scott, 1000, 3), std::pow(1000.0, -1.0 / 7));
  EXPECT_DOUBLE_EQ(bandwidthFactor(BandwidthRule::Silverman, 1000, 3),
                   std::pow(1000.0 * 5 / 4, -1.0 / 7));
  EXPECT_THROW(bandwidthFactor(BandwidthRule::Scott, 0, 3), std::invalid_argument);
  EXPECT_EQ(parseBandwidthRule("Silverman"), BandwidthRule::Silverman);
  EXPECT_EQ(parseKdeConvention("SKLEARN"), KdeConvention::Sklearn);
  EXPECT_THROW(parseBandwidthRule("silvermann"), std::invalid_argument);
  EXPECT_THROW(parseKdeConvention("statsmodels"), std::invalid_argument);
}

TEST(Kde, ScipyKernelCovarianceIsFactorSquaredTimesDataCovariance) {
  std::mt19937_64 rng(1);
  const RowMatrixXd x = correlatedCloud(rng, 300, 4);
  const GaussianKde kde(x);
  const double f = std::pow(300.0, -1.0 / 8);
  EXPECT_DOUBLE_EQ(kde.factor(), f);
  EXPECT_LT((kde.kernelCovariance() - f * f * test::covarianceDdof1(x)).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_EQ(kde.rank(), 4);
  EXPECT_FALSE(kde.subsampled());
}

// Sizes chosen to cover several full and one partial block in both the query and the
// reference direction, and several symmetric blocks.
TEST(Kde, MatchesBruteForceScipyConvention) {
  std::mt19937_64 rng(2);
  const RowMatrixXd x = correlatedCloud(rng, 700, 5, 0.7);
  RowMatrixXd q = correlatedCloud(rng, 300, 5, 0.7) * 1.3;
  for (const BandwidthRule rule : {BandwidthRule::Scott, BandwidthRule::Silverman}) {
    KdeOptions o;
    o.rule = rule;
    const GaussianKde kde(x, o);
    const double f = bandwidthFactor(rule, 700, 5);
    const Eigen::MatrixXd cov = f * f * test::covarianceDdof1(x);
    expectClose(kde.logDensity(q), test::bruteForceLogDensity(x, cov, q), 1e-11, "queries");
    expectClose(kde.logDensityAtData(), test::bruteForceLogDensity(x, cov, x), 1e-11, "at data");
  }
}

TEST(Kde, MatchesBruteForceSklearnConvention) {
  std::mt19937_64 rng(3);
  const RowMatrixXd x = correlatedCloud(rng, 600, 6);
  const RowMatrixXd q = correlatedCloud(rng, 150, 6);
  for (const double h : {0.0, 0.35}) {  // 0 = Silverman rule
    KdeOptions o;
    o.convention = KdeConvention::Sklearn;
    o.rule = BandwidthRule::Silverman;
    o.bandwidth = h;
    const GaussianKde kde(x, o);
    const double hh = h > 0 ? h : std::pow(600.0 * 8 / 4, -1.0 / 10);
    EXPECT_DOUBLE_EQ(kde.factor(), hh);
    const Eigen::MatrixXd cov = Eigen::MatrixXd::Identity(6, 6) * hh * hh;
    expectClose(kde.logDensity(q), test::bruteForceLogDensity(x, cov, q), 1e-11, "queries");
    expectClose(kde.logDensityAtData(), test::bruteForceLogDensity(x, cov, x), 1e-11, "at data");
  }
}

// Queries so far away that exp() of every kernel exponent underflows: the exact fallback.
TEST(Kde, FarQueriesUseTheExactLogSumExp) {
  std::mt19937_64 rng(4);
  const RowMatrixXd x = correlatedCloud(rng, 200, 3);
  RowMatrixXd q(3, 3);
  q << 200.0, -150.0, 90.0, 0.0, 0.0, 400.0, 1e3, 1e3, 1e3;
  const GaussianKde kde(x);
  const Eigen::VectorXd got = kde.logDensity(q);
  const double f = std::pow(200.0, -1.0 / 7);
  const Eigen::VectorXd want = test::bruteForceLogDensity(x, f * f * test::covarianceDdof1(x), q);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::isfinite(got[i]));
    EXPECT_LT(got[i], -1000.0);  // really in the underflow regime
    EXPECT_NEAR(got[i], want[i], 1e-11 * std::abs(want[i]));
  }
}

TEST(Kde, ResultDoesNotDependOnThreadCount) {
  std::mt19937_64 rng(5);
  const RowMatrixXd x = correlatedCloud(rng, 900, 4);
  KdeOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const GaussianKde a(x, one), b(x, two);
  // bitwise: every sum is accumulated in an order fixed by the block structure only
  EXPECT_EQ(a.logDensity(x), b.logDensity(x));
  EXPECT_EQ(a.logDensityAtData(), b.logDensityAtData());
  expectClose(a.logDensity(x), a.logDensityAtData(), 1e-12, "general vs symmetric");
}

namespace {
struct FixtureCase {
  const char* name;
  int n;
  int d;
};

void checkFixture(const FixtureCase& c, const std::string& which) {
  const test::Csv data = test::readCsv(std::string("kde_") + c.name + "_data.csv");
  const test::Csv queries = test::readCsv(std::string("kde_") + c.name + "_queries.csv");
  const bool at_data = which == "at_data";
  const test::Csv expected = test::readCsv(std::string("kde_") + c.name + "_" + which + ".csv");
  ASSERT_EQ(data.data.rows(), c.n);
  ASSERT_EQ(data.data.cols(), c.d);
  struct Variant {
    const char* column;
    KdeConvention convention;
    BandwidthRule rule;
    double bandwidth;
  };
  const Variant variants[] = {
      {"scipy_scott", KdeConvention::Scipy, BandwidthRule::Scott, 0.0},
      {"scipy_silverman", KdeConvention::Scipy, BandwidthRule::Silverman, 0.0},
      {"sklearn_scott", KdeConvention::Sklearn, BandwidthRule::Scott, 0.0},
      {"sklearn_silverman", KdeConvention::Sklearn, BandwidthRule::Silverman, 0.0},
      {"sklearn_h0.7", KdeConvention::Sklearn, BandwidthRule::Scott, 0.7},
  };
  for (const Variant& v : variants) {
    KdeOptions o;
    o.convention = v.convention;
    o.rule = v.rule;
    o.bandwidth = v.bandwidth;
    const GaussianKde kde(data.data, o);
    const Eigen::VectorXd got = at_data ? kde.logDensityAtData() : kde.logDensity(queries.data);
    const Eigen::VectorXd want = expected.data.col(expected.col(v.column));
    const std::string what = std::string(c.name) + " " + which + " " + v.column;
    if (v.convention == KdeConvention::Scipy) {
      expectClose(got, want, 1e-9, what);
    } else {
      // sklearn's tree is not exact far from the data; the fixture also holds the exact
      // log-sum-exp: we must match it tightly and sklearn within sklearn's own deviation.
      const Eigen::VectorXd exact =
          expected.data.col(expected.col(std::string("exact_") + v.column));
      expectClose(got, exact, 1e-11, what + " (exact)");
      for (Eigen::Index i = 0; i < got.size(); ++i)
        EXPECT_NEAR(got[i], want[i],
                    1e-9 * std::max(1.0, std::abs(want[i])) + 1.01 * std::abs(exact[i] - want[i]))
            << what << " row " << i;
    }
  }
}
}  // namespace

TEST(Kde, MatchesScipyAndSklearnFixtures3d) {
  checkFixture({"3d", 150, 3}, "expected");
  checkFixture({"3d", 150, 3}, "at_data");
}

TEST(Kde, MatchesScipyAndSklearnFixtures8d) {
  checkFixture({"8d", 200, 8}, "expected");
  checkFixture({"8d", 200, 8}, "at_data");
}

// A constant dimension: scipy would fail (singular covariance); here the KDE lives on the
// other dimensions, i.e. equals the KDE of the data without that column.
TEST(Kde, DegenerateCovarianceUsesTheNonDegenerateSubspace) {
  std::mt19937_64 rng(6);
  const RowMatrixXd x3 = correlatedCloud(rng, 250, 3);
  RowMatrixXd x4(250, 4);
  x4.leftCols(3) = x3;
  x4.col(3).setConstant(2.5);
  const GaussianKde degenerate(x4);
  EXPECT_EQ(degenerate.rank(), 3);
  // The bandwidth rule uses d = 4, so compare with an explicit factor.
  KdeOptions o;
  o.bandwidth = degenerate.factor();
  const GaussianKde reference(x3, o);
  expectClose(degenerate.logDensityAtData(), reference.logDensityAtData(), 1e-8, "constant dim");
  // a duplicated (collinear) dimension
  RowMatrixXd dup(250, 4);
  dup.leftCols(3) = x3;
  dup.col(3) = 2.0 * x3.col(1);
  const GaussianKde collinear(dup);
  EXPECT_EQ(collinear.rank(), 3);
  EXPECT_TRUE(collinear.logDensityAtData().allFinite());
}

TEST(Kde, SubsamplingIsSeededAndItsErrorEstimateIsRealistic) {
  std::mt19937_64 rng(7);
  const RowMatrixXd x = correlatedCloud(rng, 4000, 2);
  const GaussianKde exact(x);
  KdeOptions o;
  o.max_reference_points = 1000;
  o.seed = 11;
  const GaussianKde sub(x, o), sub_again(x, o);
  o.seed = 12;
  const GaussianKde sub_other(x, o);
  EXPECT_TRUE(sub.subsampled());
  EXPECT_EQ(sub.numReference(), 1000u);
  EXPECT_EQ(sub.factor(), exact.factor());  // bandwidth from all points
  Eigen::VectorXd err;
  const Eigen::VectorXd ls = sub.logDensityAtData(&err);
  EXPECT_EQ(ls, sub_again.logDensityAtData());
  EXPECT_GT((ls - sub_other.logDensityAtData()).cwiseAbs().maxCoeff(), 1e-6);
  const Eigen::VectorXd le = exact.logDensityAtData();
  const double rms = std::sqrt((ls - le).array().square().mean());
  const double predicted = std::sqrt(err.array().square().mean());
  EXPECT_GT(rms, 1e-4);
  EXPECT_GT(rms, predicted / 3) << "rms " << rms << " predicted " << predicted;
  EXPECT_LT(rms, predicted * 3) << "rms " << rms << " predicted " << predicted;
  Eigen::VectorXd zero;
  exact.logDensityAtData(&zero);
  EXPECT_EQ(zero.cwiseAbs().maxCoeff(), 0.0);
}

// In many dimensions a data point's own kernel dominates its density; the at-data estimator
// keeps it exactly, so its error is far below that of sampling all kernels (logDensity() on
// the same points), and its error estimate is of the right size.
TEST(Kde, SubsampledDensityAtDataKeepsTheOwnKernel) {
  std::mt19937_64 rng(8);
  const RowMatrixXd x = correlatedCloud(rng, 3000, 12);
  const GaussianKde exact(x);
  KdeOptions o;
  o.max_reference_points = 600;
  const GaussianKde sub(x, o);
  Eigen::VectorXd err;
  const Eigen::VectorXd le = exact.logDensityAtData();
  const Eigen::VectorXd at_data = sub.logDensityAtData(&err);
  const Eigen::VectorXd plain = sub.logDensity(x);
  const double rms_at_data = std::sqrt((at_data - le).array().square().mean());
  const double rms_plain = std::sqrt((plain - le).array().square().mean());
  EXPECT_LT(rms_at_data * 10, rms_plain) << rms_at_data << " vs " << rms_plain;
  const double predicted = std::sqrt(err.array().square().mean());
  EXPECT_GT(rms_at_data, predicted / 3) << "rms " << rms_at_data << " predicted " << predicted;
  EXPECT_LT(rms_at_data, predicted * 3) << "rms " << rms_at_data << " predicted " << predicted;
}

TEST(Kde, BadInputIsRejected) {
  RowMatrixXd x = RowMatrixXd::Random(20, 3);
  EXPECT_THROW(GaussianKde(RowMatrixXd(0, 3)), std::invalid_argument);
  KdeOptions neg;
  neg.bandwidth = -1.0;
  EXPECT_THROW(GaussianKde(x, neg), std::invalid_argument);
  RowMatrixXd bad = x;
  bad(7, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    GaussianKde kde(bad);
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 7"), std::string::npos) << e.what();
  }
  const GaussianKde kde(x);
  EXPECT_THROW(kde.logDensity(RowMatrixXd::Zero(2, 4)), std::invalid_argument);
  RowMatrixXd q = RowMatrixXd::Zero(2, 3);
  q(1, 0) = INFINITY;
  EXPECT_THROW(kde.logDensity(q), std::invalid_argument);
  EXPECT_THROW(GaussianKde(RowMatrixXd::Ones(10, 2)), std::invalid_argument);  // no variance
}

// Issue 13, item 7: a computation built on parallelFor stops when the calling thread's cancel
// flag is raised (a node's Ctrl-C), within one block of work.
TEST(Kde, CancelScopeStopsAnEvaluationWithinSeconds) {
  std::mt19937_64 rng(5);
  const RowMatrixXd data = correlatedCloud(rng, 150000, 17);
  KdeOptions o;
  o.threads = 2;
  const GaussianKde kde(data, o);
  std::atomic<bool> stop{false};
  const CancelScope scope(&stop);
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  // 150k x 150k kernel evaluations take about a minute here; the flag is checked per block
  // pair (about a millisecond of work), so the stop comes right after the flag: measured 0.21 s
  // from the start on a busy machine. The bound is loose on purpose (not a speed test); the
  // 16-chunk granularity it replaced took 1.7-4 s.
  EXPECT_THROW(kde.logDensityAtData(), OperationCancelled);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  raiser.join();
  RecordProperty("seconds_to_stop", std::to_string(s));
  EXPECT_LT(s, 2.0) << "the KDE did not stop within seconds of the flag";
  // Without a raised flag (and outside the scope) the same code runs to the end.
  stop = false;
  const GaussianKde small(data.topRows(500), o);
  EXPECT_EQ(small.logDensityAtData().size(), 500);
}
