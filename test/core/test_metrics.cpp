// Tests of the evaluation metrics: Pearson correlation, the exact assignment solver, the exact
// and subsampled Wasserstein distances and the 1-D Wasserstein distance. Reference values come
// from scipy (test/fixtures/make_metrics_fixtures.py); small cases are computed by hand.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "selection_test_util.h"
#include "treward/core/metrics.h"

using namespace treward;
using treward::test::readCsv;

namespace {

// Rows of a long-format fixture grouped by the value of column "case" (and optionally "set").
std::map<int, std::vector<Eigen::Index>> rowsByCase(const test::Csv& csv, int set = -1) {
  std::map<int, std::vector<Eigen::Index>> out;
  const Eigen::Index cc = csv.col("case");
  const Eigen::Index sc = set >= 0 ? csv.col("set") : -1;
  for (Eigen::Index i = 0; i < csv.data.rows(); ++i)
    if (sc < 0 || static_cast<int>(csv.data(i, sc)) == set) out[static_cast<int>(csv.data(i, cc))].push_back(i);
  return out;
}

Eigen::VectorXd column(const test::Csv& csv, const std::vector<Eigen::Index>& rows, const std::string& name) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) v[static_cast<Eigen::Index>(k)] = csv.data(rows[k], csv.col(name));
  return v;
}

RowMatrixXd block(const test::Csv& csv, const std::vector<Eigen::Index>& rows, Eigen::Index first_col, int cols) {
  RowMatrixXd m(static_cast<Eigen::Index>(rows.size()), cols);
  for (std::size_t k = 0; k < rows.size(); ++k)
    m.row(static_cast<Eigen::Index>(k)) = csv.data.row(rows[k]).segment(first_col, cols);
  return m;
}

// Brute force over all permutations (n <= 8).
double bruteForceAssignment(const RowMatrixXd& c) {
  std::vector<int> perm(static_cast<std::size_t>(c.rows()));
  std::iota(perm.begin(), perm.end(), 0);
  double best = INFINITY;
  do {
    double s = 0;
    for (Eigen::Index i = 0; i < c.rows(); ++i) s += c(i, perm[static_cast<std::size_t>(i)]);
    best = std::min(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace

// ------------------------------------------------------------------------------------------
// Pearson
// ------------------------------------------------------------------------------------------

TEST(Pearson, HandComputed) {
  Eigen::VectorXd x(3), y(3), z(3);
  x << 1, 2, 3;
  y << 2, 4, 6;
  z << 3, 1, 2;
  EXPECT_NEAR(core::pearson(x, y), 1.0, 1e-15);
  EXPECT_NEAR(core::pearson(x, -y), -1.0, 1e-15);
  // x centred (-1, 0, 1), z centred (1, -1, 0): sxy = -1, sxx = syy = 2 -> -0.5.
  EXPECT_NEAR(core::pearson(x, z), -0.5, 1e-15);
  EXPECT_NEAR(core::pearson(z, x), -0.5, 1e-15);
}

TEST(Pearson, MatchesScipy) {
  const test::Csv csv = readCsv("metrics_pearson.csv");
  const test::Csv exp = readCsv("metrics_pearson_expected.csv");
  const auto cases = rowsByCase(csv);
  ASSERT_EQ(static_cast<Eigen::Index>(cases.size()), exp.data.rows());
  for (Eigen::Index k = 0; k < exp.data.rows(); ++k) {
    const int c = static_cast<int>(exp.data(k, exp.col("case")));
    const auto& rows = cases.at(c);
    ASSERT_EQ(static_cast<double>(rows.size()), exp.data(k, exp.col("n")));
    EXPECT_NEAR(core::pearson(column(csv, rows, "x"), column(csv, rows, "y")), exp.data(k, exp.col("r")), 1e-12)
        << "case " << c;
  }
}

TEST(Pearson, Errors) {
  Eigen::VectorXd a(3), b(2), c(3), one(1);
  a << 1, 2, 3;
  b << 1, 2;
  c << 5, 5, 5;
  one << 1;
  const auto msg = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    try {
      core::pearson(x, y);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(msg(a, b).find("3 values but y has 2"), std::string::npos) << msg(a, b);
  EXPECT_NE(msg(one, one).find("at least 2"), std::string::npos);
  EXPECT_NE(msg(a, c).find("y is constant"), std::string::npos) << msg(a, c);
  EXPECT_NE(msg(c, a).find("x is constant"), std::string::npos);
  Eigen::VectorXd n = a;
  n[1] = NAN;
  EXPECT_NE(msg(n, a).find("x[1]"), std::string::npos) << msg(n, a);
}

// ------------------------------------------------------------------------------------------
// Assignment solver
// ------------------------------------------------------------------------------------------

TEST(Assignment, HandComputedAndBruteForce) {
  RowMatrixXd c(3, 3);
  c << 4, 1, 3,  //
      2, 0, 5,   //
      3, 2, 2;
  // Optimum: row 0 -> 1 (1), row 1 -> 0 (2), row 2 -> 2 (2): total 5.
  const core::Assignment a = core::solveAssignment(c);
  EXPECT_EQ(a.row_to_col, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(a.total_cost, 5.0);

  std::mt19937_64 rng(3);
  std::normal_distribution<double> nd(0, 1);
  std::uniform_int_distribution<int> small(0, 3);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 7;
    RowMatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = trial % 2 ? nd(rng) : small(rng);  // odd: reals, even: ties
    const core::Assignment s = core::solveAssignment(m);
    std::set<int> cols(s.row_to_col.begin(), s.row_to_col.end());
    ASSERT_EQ(static_cast<int>(cols.size()), n);
    ASSERT_EQ(*cols.begin(), 0);
    ASSERT_EQ(*cols.rbegin(), n - 1);
    EXPECT_NEAR(s.total_cost, bruteForceAssignment(m), 1e-12) << "trial " << trial;
  }
}

TEST(Assignment, MatchesScipyLinearSumAssignment) {
  const test::Csv csv = readCsv("metrics_cost.csv");
  const test::Csv exp = readCsv("metrics_cost_expected.csv");
  const auto cases = rowsByCase(csv);
  for (Eigen::Index k = 0; k < exp.data.rows(); ++k) {
    const int c = static_cast<int>(exp.data(k, exp.col("case")));
    const int n = static_cast<int>(exp.data(k, exp.col("n")));
    const RowMatrixXd m = block(csv, cases.at(c), csv.col("c0"), n);
    ASSERT_EQ(m.rows(), n);
    EXPECT_NEAR(core::solveAssignment(m).total_cost, exp.data(k, exp.col("total")), 1e-9) << "case " << c;
  }
}

TEST(Assignment, Errors) {
  EXPECT_THROW(core::solveAssignment(RowMatrixXd(2, 3)), std::invalid_argument);
  EXPECT_THROW(core::solveAssignment(RowMatrixXd(0, 0)), std::invalid_argument);
  RowMatrixXd m = RowMatrixXd::Zero(2, 2);
  m(1, 0) = INFINITY;
  EXPECT_THROW(core::solveAssignment(m), std::invalid_argument);
}

// ------------------------------------------------------------------------------------------
// Wasserstein
// ------------------------------------------------------------------------------------------

TEST(WassersteinExact, HandComputedCases) {
  // Three points in 2-D; b is a shuffled copy of a with a small shift of each point, so the
  // optimal matching pairs each point with its own shifted copy.
  RowMatrixXd a(3, 2), b(3, 2);
  a << 0, 0, 10, 0, 0, 10;
  b << 0.3, 10.4, 0, 0.5, 10, -0.2;  // (0,10)+(0.3,0.4), (0,0)+(0,0.5), (10,0)+(0,-0.2)
  EXPECT_NEAR(core::wassersteinExact(a, b, 1), (0.5 + 0.5 + 0.2) / 3, 1e-14);
  EXPECT_NEAR(core::wassersteinExact(a, b, 2), std::sqrt((0.25 + 0.25 + 0.04) / 3), 1e-14);
  // Identical sets -> 0; a translated set -> the translation length (for every p).
  EXPECT_EQ(core::wassersteinExact(a, a, 1), 0.0);
  RowMatrixXd t = a;
  t.rowwise() += Eigen::RowVector2d(0.3, -0.4);  // |(0.3, -0.4)| = 0.5, smaller than the spacing
  EXPECT_NEAR(core::wassersteinExact(a, t, 1), 0.5, 1e-14);
  EXPECT_NEAR(core::wassersteinExact(a, t, 2), 0.5, 1e-14);
  EXPECT_NEAR(core::wassersteinExact(a, t, 3), 0.5, 1e-14);
  // Single point each: the distance between them.
  RowMatrixXd p(1, 2), q(1, 2);
  p << 1, 1;
  q << 4, 5;
  EXPECT_DOUBLE_EQ(core::wassersteinExact(p, q, 1), 5.0);
}

TEST(WassersteinExact, PermutationInvariantAndSymmetric) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> nd(0, 1);
  RowMatrixXd a(50, 4), b(50, 4);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = nd(rng), b.data()[i] = 0.7 + 1.5 * nd(rng);
  const double w = core::wassersteinExact(a, b, 1);
  std::vector<int> perm(50);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  RowMatrixXd bp(50, 4);
  for (int i = 0; i < 50; ++i) bp.row(i) = b.row(perm[i]);
  EXPECT_NEAR(core::wassersteinExact(a, bp, 1), w, 1e-12);
  EXPECT_NEAR(core::wassersteinExact(b, a, 1), w, 1e-12);
  // Triangle inequality with a third set.
  RowMatrixXd c(50, 4);
  for (Eigen::Index i = 0; i < c.size(); ++i) c.data()[i] = -0.5 + nd(rng);
  EXPECT_LE(w, core::wassersteinExact(a, c, 1) + core::wassersteinExact(c, b, 1) + 1e-12);
  // W1 <= W2 (Jensen).
  EXPECT_LE(w, core::wassersteinExact(a, b, 2) + 1e-12);
}

TEST(WassersteinExact, MatchesScipyAssignment) {
  const test::Csv csv = readCsv("metrics_points.csv");
  const test::Csv exp = readCsv("metrics_points_expected.csv");
  const auto set_a = rowsByCase(csv, 0), set_b = rowsByCase(csv, 1);
  for (Eigen::Index k = 0; k < exp.data.rows(); ++k) {
    const int c = static_cast<int>(exp.data(k, exp.col("case")));
    const int d = static_cast<int>(exp.data(k, exp.col("dim")));
    const RowMatrixXd a = block(csv, set_a.at(c), csv.col("x0"), d);
    const RowMatrixXd b = block(csv, set_b.at(c), csv.col("x0"), d);
    ASSERT_EQ(static_cast<double>(a.rows()), exp.data(k, exp.col("n")));
    EXPECT_NEAR(core::wassersteinExact(a, b, 1), exp.data(k, exp.col("w1")), 1e-10) << "case " << c;
    EXPECT_NEAR(core::wassersteinExact(a, b, 2), std::sqrt(exp.data(k, exp.col("w2sq"))), 1e-10) << "case " << c;
  }
}

TEST(Wasserstein1d, HandComputedAndMatchesScipy) {
  Eigen::VectorXd u(2), v(3);
  u << 0, 1;
  v << 0, 0, 3;
  // F_u - F_v: on [0,1) 1/2 - 2/3, on [1,3) 1 - 2/3: (1/6)*1 + (1/3)*2 = 5/6.
  EXPECT_NEAR(core::wasserstein1d(u, v), 5.0 / 6.0, 1e-15);
  EXPECT_EQ(core::wasserstein1d(u, u), 0.0);

  const test::Csv csv = readCsv("metrics_w1d.csv");
  const test::Csv exp = readCsv("metrics_w1d_expected.csv");
  const auto su = rowsByCase(csv, 0), sv = rowsByCase(csv, 1);
  int equal_cases = 0;
  for (Eigen::Index k = 0; k < exp.data.rows(); ++k) {
    const int c = static_cast<int>(exp.data(k, exp.col("case")));
    const Eigen::VectorXd x = column(csv, su.at(c), "value"), y = column(csv, sv.at(c), "value");
    const double ref = exp.data(k, exp.col("distance"));
    EXPECT_NEAR(core::wasserstein1d(x, y), ref, 1e-12) << "case " << c;
    if (x.size() == y.size()) {  // the assignment solver on 1-column matrices gives the same
      ++equal_cases;
      EXPECT_NEAR(core::wassersteinExact(RowMatrixXd(x), RowMatrixXd(y), 1), ref, 1e-12) << "case " << c;
    }
  }
  EXPECT_GE(equal_cases, 2);
}

TEST(WassersteinSubsampled, SubsetsScaleAndSeeds) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> nd(0, 1);
  RowMatrixXd a(300, 3), b(120, 3);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = nd(rng);
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = 1.0 + nd(rng);
  // No subsampling when both sets are at most n and equal: the exact distance.
  core::WassersteinOptions o;
  o.n = 1000;
  const core::WassersteinResult full = core::wassersteinSubsampled(b, b.colwise().reverse().eval(), o);
  EXPECT_EQ(full.n_used, 120);
  EXPECT_NEAR(full.distance, 0.0, 1e-12);
  // Unequal sizes: both brought to min(n, rows).
  const core::WassersteinResult r = core::wassersteinSubsampled(a, b, o);
  EXPECT_EQ(r.n_used, 120);
  EXPECT_EQ(r.rows_a, 300);
  EXPECT_EQ(r.rows_b, 120);
  EXPECT_GT(r.distance, 0.5);
  // Same seed, same result; the distance is between the subsets.
  EXPECT_EQ(core::wassersteinSubsampled(a, b, o).distance, r.distance);
  o.n = 40;
  o.seed = 9;
  const core::WassersteinResult s = core::wassersteinSubsampled(a, b, o);
  EXPECT_EQ(s.n_used, 40);
  EXPECT_TRUE(std::isfinite(s.distance));
  // A per-dimension scale equals dividing the columns beforehand.
  o.scale = Eigen::Vector3d(2.0, 0.5, 4.0);
  const Eigen::RowVector3d inv(0.5, 2.0, 0.25);
  const RowMatrixXd as = a.array().rowwise() * inv.array(), bs = b.array().rowwise() * inv.array();
  core::WassersteinOptions o2 = o;
  o2.scale.resize(0);
  EXPECT_NEAR(core::wassersteinSubsampled(a, b, o).distance, core::wassersteinSubsampled(as, bs, o2).distance, 1e-12);
  // Errors.
  o.scale = Eigen::Vector2d(1, 1);
  EXPECT_THROW(core::wassersteinSubsampled(a, b, o), std::invalid_argument);
  o.scale = Eigen::Vector3d(1, 0, 1);
  EXPECT_THROW(core::wassersteinSubsampled(a, b, o), std::invalid_argument);
  o.scale.resize(0);
  o.n = 0;
  EXPECT_THROW(core::wassersteinSubsampled(a, b, o), std::invalid_argument);
  EXPECT_THROW(core::wassersteinExact(a, b, 1), std::invalid_argument);  // sizes differ
  EXPECT_THROW(core::wassersteinExact(b, b.leftCols(2), 1), std::invalid_argument);
  EXPECT_THROW(core::wassersteinExact(b, b, 0), std::invalid_argument);
}
