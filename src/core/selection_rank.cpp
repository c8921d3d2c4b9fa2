// Ranking rules of the proposed selection (heredity, redundancy) and the informed initial
// weights: the stages of selectFeatures() that decide which terms a reward has and where its
// weights start.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "treward/core/selection.h"

namespace treward::core {

std::vector<Monomial> monomialDivisors(const Monomial& m) {
  // Every exponent vector e with 0 <= e_j <= power_j, not all zero and not m itself.
  std::vector<Monomial> out;
  const std::size_t n = m.index.size();
  std::vector<uint16_t> e(n, 0);
  while (true) {
    std::size_t j = 0;
    while (j < n && e[j] == m.power[j]) e[j++] = 0;
    if (j == n) break;
    ++e[j];
    Monomial d;
    for (std::size_t i = 0; i < n; ++i)
      if (e[i] > 0) {
        d.index.push_back(m.index[i]);
        d.power.push_back(e[i]);
      }
    if (d != m) out.push_back(std::move(d));
  }
  std::stable_sort(out.begin(), out.end(), [](const Monomial& a, const Monomial& b) {
    if (a.degree() != b.degree()) return a.degree() < b.degree();
    return a.factors() < b.factors();  // candidate order within a degree
  });
  return out;
}

namespace {

// Pearson correlation of two columns (0 if either is constant).
double columnCorrelation(const Eigen::Ref<const Eigen::MatrixXd>& X, int a, int b) {
  const Eigen::VectorXd ca = X.col(a).array() - X.col(a).mean();
  const Eigen::VectorXd cb = X.col(b).array() - X.col(b).mean();
  const double den = ca.norm() * cb.norm();
  return den > 0 ? ca.dot(cb) / den : 0.0;
}

}  // namespace

std::vector<int> rankProposed(const std::vector<Monomial>& candidates, const std::vector<int>& order,
                              const Eigen::Ref<const Eigen::MatrixXd>& X, const RankingOptions& options,
                              std::size_t k) {
  const bool redundancy = options.max_correlation < 1.0;
  if (redundancy && X.cols() != static_cast<Eigen::Index>(candidates.size()))
    throw std::invalid_argument("rankProposed: X has " + std::to_string(X.cols()) + " columns for " +
                                std::to_string(candidates.size()) + " candidates");
  std::map<std::vector<int>, int> index_of;  // factor multiset -> candidate index
  if (options.heredity)
    for (std::size_t i = 0; i < candidates.size(); ++i) index_of.emplace(candidates[i].factors(), static_cast<int>(i));
  std::vector<int> chosen;
  std::set<int> taken;
  const auto redundant = [&](int c) {
    if (!redundancy) return false;
    for (int s : chosen)
      if (std::abs(columnCorrelation(X, c, s)) > options.max_correlation) return true;
    return false;
  };
  for (int c : order) {
    if (chosen.size() >= k) break;
    if (taken.count(c)) continue;
    if (redundant(c)) continue;
    std::vector<int> add;
    if (options.heredity) {
      bool ok = true;
      for (const Monomial& d : monomialDivisors(candidates[static_cast<std::size_t>(c)])) {
        const auto it = index_of.find(d.factors());
        if (it == index_of.end()) {  // a divisor outside the candidates cannot be satisfied
          ok = false;
          break;
        }
        if (!taken.count(it->second)) add.push_back(it->second);
      }
      if (!ok || chosen.size() + add.size() + 1 > k) continue;
    }
    add.push_back(c);
    for (int a : add) {
      chosen.push_back(a);
      taken.insert(a);
    }
  }
  return chosen;
}

TermStatistics termStatistics(const FeatureEvaluator& features, const Normalizer& normalizer,
                              const std::vector<StateTrajectory>& expert,
                              const std::vector<StateTrajectory>& non_expert) {
  const int K = features.numFeatures();
  const auto moments = [&](const std::vector<StateTrajectory>& trajs, Eigen::VectorXd& sum,
                           Eigen::VectorXd& sq, double& n) {
    sum = Eigen::VectorXd::Zero(K);
    sq = Eigen::VectorXd::Zero(K);
    n = 0;
    RowMatrixXd z;
    Eigen::MatrixXd phi;
    for (const auto& tr : trajs) {
      normalizer.applyRows(tr, z);
      features.evaluateBatch(z, phi);
      sum += phi.colwise().sum().transpose();
      sq += phi.array().square().matrix().colwise().sum().transpose();
      n += static_cast<double>(tr.rows());
    }
  };
  TermStatistics st;
  Eigen::VectorXd se, qe, sn, qn;
  double ne = 0, nn = 0;
  moments(expert, se, qe, ne);
  moments(non_expert, sn, qn, nn);
  if (ne <= 0) throw std::invalid_argument("termStatistics: no expert states");
  st.expert_mean = se / ne;
  if (nn > 0) st.non_expert_mean = sn / nn;
  const Eigen::VectorXd mean = (se + sn) / (ne + nn);
  const Eigen::VectorXd var = ((qe + qn) / (ne + nn)).array() - mean.array().square();
  // Floor: a term (nearly) constant on all the data would otherwise get an unbounded
  // preconditioned step the first time a learner moves it.
  st.pooled_std = var.cwiseMax(0.0).cwiseSqrt();
  const double floor = std::max(1e-9, 1e-3 * st.pooled_std.maxCoeff());
  st.pooled_std = st.pooled_std.cwiseMax(floor);
  return st;
}

Eigen::VectorXd informedWeights(const TermStatistics& stats, double gap) {
  if (stats.non_expert_mean.size() != stats.expert_mean.size())
    throw std::invalid_argument("informed initial weights need non-expert trajectories");
  const Eigen::VectorXd diff = stats.expert_mean - stats.non_expert_mean;
  const Eigen::VectorXd dir = diff.cwiseQuotient(stats.pooled_std.cwiseAbs2());
  const double expected_gap = dir.dot(diff);  // sum_k d_k^2 / v_k >= 0
  if (!(expected_gap > 0)) return Eigen::VectorXd::Zero(diff.size());
  return dir * (gap / expected_gap);
}

}  // namespace treward::core
