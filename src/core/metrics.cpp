#include "treward/core/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "treward/core/random.h"

namespace treward::core {

namespace {

void requireFinite(const Eigen::VectorXd& v, const char* what, const char* fn) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(std::string(fn) + ": " + what + "[" + std::to_string(i) + "] is not finite");
}

void requireFinite(const Eigen::Ref<const RowMatrixXd>& m, const char* what, const char* fn) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j)))
        throw std::invalid_argument(std::string(fn) + ": " + what + "(" + std::to_string(i) + ", " +
                                    std::to_string(j) + ") is not finite");
}

// |a_i - b_j|^p for every pair (the assignment cost matrix).
RowMatrixXd costMatrix(const Eigen::Ref<const RowMatrixXd>& a, const Eigen::Ref<const RowMatrixXd>& b, int p) {
  const Eigen::Index n = a.rows(), m = b.rows(), d = a.cols();
  RowMatrixXd c(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* ai = a.row(i).data();
    double* ci = c.row(i).data();
    for (Eigen::Index j = 0; j < m; ++j) {
      const double* bj = b.row(j).data();
      double s = 0;
      for (Eigen::Index k = 0; k < d; ++k) {
        const double t = ai[k] - bj[k];
        s += t * t;
      }
      ci[j] = p == 2 ? s : std::pow(std::sqrt(s), p);
    }
  }
  return c;
}

}  // namespace

double pearson(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("pearson: x has " + std::to_string(x.size()) + " values but y has " +
                                std::to_string(y.size()));
  if (x.size() < 2)
    throw std::invalid_argument("pearson: need at least 2 values, got " + std::to_string(x.size()));
  requireFinite(x, "x", "pearson");
  requireFinite(y, "y", "pearson");
  if (x.minCoeff() == x.maxCoeff()) throw std::invalid_argument("pearson: x is constant (zero variance)");
  if (y.minCoeff() == y.maxCoeff()) throw std::invalid_argument("pearson: y is constant (zero variance)");
  const Eigen::ArrayXd dx = x.array() - x.mean(), dy = y.array() - y.mean();
  const double sxx = dx.square().sum(), syy = dy.square().sum(), sxy = (dx * dy).sum();
  if (!(sxx > 0)) throw std::invalid_argument("pearson: x has zero variance");
  if (!(syy > 0)) throw std::invalid_argument("pearson: y has zero variance");
  return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

Assignment solveAssignment(const Eigen::Ref<const RowMatrixXd>& cost) {
  const int n = static_cast<int>(cost.rows());
  if (n == 0) throw std::invalid_argument("solveAssignment: the cost matrix is empty");
  if (cost.cols() != n)
    throw std::invalid_argument("solveAssignment: the cost matrix is " + std::to_string(cost.rows()) + " x " +
                                std::to_string(cost.cols()) + ", not square");
  requireFinite(cost, "cost", "solveAssignment");
  // Shortest augmenting paths with potentials u (rows) and v (columns), one row added per
  // round; reduced costs c(i, j) - u_i - v_j stay >= 0 on every edge and 0 on matched edges.
  // Column index 0 is a virtual column holding the row being inserted; rows are 1-based in
  // `match` (0 = unmatched).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0), minv(n + 1);
  std::vector<int> match(n + 1, 0), way(n + 1, 0);
  std::vector<char> used(n + 1);
  std::vector<int> free_cols(n);  // columns not yet on the current tree (compacted list)
  for (int i = 1; i <= n; ++i) {
    match[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    std::iota(free_cols.begin(), free_cols.end(), 1);
    int n_free = n;
    do {
      used[j0] = 1;
      const int i0 = match[j0];
      const double* row = cost.row(i0 - 1).data();
      const double ui = u[i0];
      double delta = inf;
      int j1 = -1, k1 = -1;
      for (int k = 0; k < n_free; ++k) {
        const int j = free_cols[k];
        const double cur = row[j - 1] - ui - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
          k1 = k;
        }
      }
      // Every column on the tree moves its potential by delta; the others lower their slack.
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[match[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      free_cols[k1] = free_cols[--n_free];
      j0 = j1;
    } while (match[j0] != 0);
    do {  // augment along the path back to the virtual column
      const int j1 = way[j0];
      match[j0] = match[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  Assignment out;
  out.row_to_col.assign(n, -1);
  for (int j = 1; j <= n; ++j) out.row_to_col[match[j] - 1] = j - 1;
  for (int i = 0; i < n; ++i) out.total_cost += cost(i, out.row_to_col[i]);
  return out;
}

double wasserstein1d(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  if (x.size() == 0 || y.size() == 0) throw std::invalid_argument("wasserstein1d: a sample is empty");
  requireFinite(x, "x", "wasserstein1d");
  requireFinite(y, "y", "wasserstein1d");
  std::vector<double> a(x.data(), x.data() + x.size()), b(y.data(), y.data() + y.size());
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  // Walk the merged sorted values; between consecutive values t_k < t_{k+1} both CDFs are
  // constant (F(t) = #{values <= t_k} / n).
  std::size_t ia = 0, ib = 0;
  double t = std::min(a.front(), b.front()), sum = 0;
  while (ia < a.size() || ib < b.size()) {
    while (ia < a.size() && a[ia] <= t) ++ia;
    while (ib < b.size() && b[ib] <= t) ++ib;
    if (ia == a.size() && ib == b.size()) break;
    const double next = std::min(ia < a.size() ? a[ia] : std::numeric_limits<double>::infinity(),
                                 ib < b.size() ? b[ib] : std::numeric_limits<double>::infinity());
    sum += std::abs(ia / na - ib / nb) * (next - t);
    t = next;
  }
  return sum;
}

double wassersteinExact(const Eigen::Ref<const RowMatrixXd>& a, const Eigen::Ref<const RowMatrixXd>& b, int p) {
  if (a.rows() == 0 || b.rows() == 0) throw std::invalid_argument("wassersteinExact: a point set is empty");
  if (a.rows() != b.rows())
    throw std::invalid_argument("wassersteinExact: a has " + std::to_string(a.rows()) + " points but b has " +
                                std::to_string(b.rows()) + " (equal sizes needed; see wassersteinSubsampled)");
  if (a.cols() != b.cols())
    throw std::invalid_argument("wassersteinExact: a has dimension " + std::to_string(a.cols()) + " but b has " +
                                std::to_string(b.cols()));
  if (p < 1) throw std::invalid_argument("wassersteinExact: p must be >= 1, got " + std::to_string(p));
  requireFinite(a, "a", "wassersteinExact");
  requireFinite(b, "b", "wassersteinExact");
  const RowMatrixXd c = costMatrix(a, b, p);
  const Assignment as = solveAssignment(c);
  const double mean = std::max(0.0, as.total_cost / static_cast<double>(a.rows()));
  return p == 1 ? mean : std::pow(mean, 1.0 / p);
}

WassersteinResult wassersteinSubsampled(const Eigen::Ref<const RowMatrixXd>& a, const Eigen::Ref<const RowMatrixXd>& b,
                                        const WassersteinOptions& options) {
  if (options.n < 1) throw std::invalid_argument("wassersteinSubsampled: n must be >= 1, got " + std::to_string(options.n));
  if (options.p < 1) throw std::invalid_argument("wassersteinSubsampled: p must be >= 1, got " + std::to_string(options.p));
  if (a.rows() == 0 || b.rows() == 0) throw std::invalid_argument("wassersteinSubsampled: a state set is empty");
  if (a.cols() != b.cols())
    throw std::invalid_argument("wassersteinSubsampled: a has dimension " + std::to_string(a.cols()) + " but b has " +
                                std::to_string(b.cols()));
  const Eigen::Index d = a.cols();
  if (options.scale.size() != 0) {
    if (options.scale.size() != d)
      throw std::invalid_argument("wassersteinSubsampled: scale has " + std::to_string(options.scale.size()) +
                                  " values for dimension " + std::to_string(d));
    for (Eigen::Index j = 0; j < d; ++j)
      if (!std::isfinite(options.scale[j]) || !(options.scale[j] > 0))
        throw std::invalid_argument("wassersteinSubsampled: scale[" + std::to_string(j) + "] must be finite and > 0");
  }
  WassersteinResult r;
  r.rows_a = static_cast<int>(a.rows());
  r.rows_b = static_cast<int>(b.rows());
  r.p = options.p;
  const Eigen::Index m = std::min<Eigen::Index>({options.n, a.rows(), b.rows()});
  r.n_used = static_cast<int>(m);
  std::mt19937_64 rng(options.seed);
  // First m entries of a partial Fisher-Yates shuffle = a uniform subset without replacement.
  const auto pick = [&](const Eigen::Ref<const RowMatrixXd>& s) {
    std::vector<Eigen::Index> idx(static_cast<std::size_t>(s.rows()));
    std::iota(idx.begin(), idx.end(), Eigen::Index(0));
    if (m < s.rows())
      for (Eigen::Index k = 0; k < m; ++k) {
        std::swap(idx[static_cast<std::size_t>(k)],
                  idx[static_cast<std::size_t>(uniformInt<Eigen::Index>(rng, k, s.rows() - 1))]);
      }
    RowMatrixXd out(m, d);
    for (Eigen::Index k = 0; k < m; ++k) {
      out.row(k) = s.row(idx[static_cast<std::size_t>(k)]);
      if (options.scale.size() != 0) out.row(k).array() /= options.scale.transpose().array();
    }
    return out;
  };
  const RowMatrixXd sa = pick(a);
  const RowMatrixXd sb = pick(b);
  r.distance = wassersteinExact(sa, sb, options.p);
  return r;
}

}  // namespace treward::core
