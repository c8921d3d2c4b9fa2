#include "treward/core/induction.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace treward::core {

namespace {

constexpr Eigen::Index kBlockRows = 1024;  // rows per feature block (1024 x 4059 doubles = 33 MB)
constexpr double kConstantStd = 1e-9;
constexpr Eigen::Index kSampleRows = 10000;  // states per side that choose() correlates terms on

// Up to kSampleRows evenly spaced states of @p trajs, normalised.
RowMatrixXd sampleStates(const Normalizer& norm, const std::vector<StateTrajectory>& trajs) {
  Eigen::Index total = 0;
  for (const auto& t : trajs) total += t.rows();
  const Eigen::Index stride = std::max<Eigen::Index>(1, (total + kSampleRows - 1) / kSampleRows);
  RowMatrixXd raw((total + stride - 1) / stride, norm.dim());
  Eigen::Index k = 0, at = 0;
  for (const auto& t : trajs)
    for (Eigen::Index r = 0; r < t.rows(); ++r, ++at)
      if (at % stride == 0) raw.row(k++) = t.row(r);
  RowMatrixXd z;
  norm.applyRows(raw.topRows(k), z);
  return z;
}

// Every monomial made of a proper, non-empty part of @p m's factors, lowest degree first.
std::vector<Monomial> divisors(const Monomial& m) {
  const std::vector<int> f = m.factors();
  std::vector<Monomial> out;
  const unsigned n = static_cast<unsigned>(f.size());
  for (unsigned mask = 1; mask + 1 < (1u << n); ++mask) {
    std::vector<int> part;
    for (unsigned i = 0; i < n; ++i)
      if (mask & (1u << i)) part.push_back(f[i]);
    Monomial d = Monomial::fromFactors(part);
    if (std::find(out.begin(), out.end(), d) == out.end()) out.push_back(std::move(d));
  }
  std::stable_sort(out.begin(), out.end(), [](const Monomial& a, const Monomial& b) { return a.degree() < b.degree(); });
  return out;
}

// |Pearson r| of two columns (0 when either is constant).
double absCorrelation(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::ArrayXd x = a.array() - a.mean(), y = b.array() - b.mean();
  const double den = std::sqrt((x * x).sum() * (y * y).sum());
  return den > 0 ? std::abs((x * y).sum()) / den : 0.0;
}

// Per-state sums of phi and phi^2 over @p trajs, in blocks of kBlockRows states.
void moments(const FeatureEvaluator& f, const Normalizer& norm, const std::vector<StateTrajectory>& trajs,
             const char* who, Eigen::VectorXd& sum, Eigen::VectorXd& sq, double& n) {
  const int K = f.numFeatures();
  sum = Eigen::VectorXd::Zero(K);
  sq = Eigen::VectorXd::Zero(K);
  n = 0;
  RowMatrixXd z;
  Eigen::MatrixXd phi;
  for (std::size_t t = 0; t < trajs.size(); ++t) {
    const StateTrajectory& tr = trajs[t];
    if (tr.rows() > 0 && tr.cols() != norm.dim())
      throw std::invalid_argument(std::string(who) + " trajectory " + std::to_string(t) + " has " +
                                  std::to_string(tr.cols()) + " state dimensions, the reward model " +
                                  std::to_string(norm.dim()));
    for (Eigen::Index r0 = 0; r0 < tr.rows(); r0 += kBlockRows) {
      const Eigen::Index rows = std::min(kBlockRows, tr.rows() - r0);
      norm.applyRows(tr.middleRows(r0, rows), z);
      f.evaluateBatch(z, phi);
      sum += phi.colwise().sum().transpose();
      sq += phi.array().square().matrix().colwise().sum().transpose();
      n += static_cast<double>(rows);
    }
  }
}

}  // namespace

GapRanker::GapRanker(Normalizer normalizer, int max_degree, const std::vector<StateTrajectory>& expert,
                     ExpectationOptions expectation)
    : normalizer_(std::move(normalizer)), expectation_(expectation) {
  if (max_degree < 1) throw std::invalid_argument("induction: max_degree must be >= 1, got " + std::to_string(max_degree));
  candidates_ = candidateMonomials(normalizer_.dim(), max_degree);
  evaluator_ = FeatureEvaluator(candidates_, normalizer_.dim());
  Eigen::VectorXd sum;
  moments(evaluator_, normalizer_, expert, "expert", sum, sq_e_, n_e_);
  if (n_e_ <= 0) throw std::invalid_argument("induction: no expert states (the gaps are measured against them)");
  mean_e_ = sum / n_e_;
  sq_e_ /= n_e_;
  std_e_ = (sq_e_.array() - mean_e_.array().square()).cwiseMax(0.0).sqrt().matrix();
  std::vector<StateTrajectory> nonempty;
  for (const auto& t : expert)
    if (t.rows() > 0) nonempty.push_back(t);
  const Eigen::MatrixXd phi = featureExpectations(evaluator_, normalizer_, nonempty, expectation_, 2);
  traj_mean_e_ = phi.colwise().mean().transpose();
  traj_std_e_ = ((phi.rowwise() - traj_mean_e_.transpose()).array().square().colwise().sum() /
                 static_cast<double>(phi.rows()))
                    .sqrt()
                    .transpose();
  sample_e_ = sampleStates(normalizer_, expert);
}

std::vector<CandidateGap> GapRanker::rank(const std::vector<StateTrajectory>& learner,
                                          const std::vector<Monomial>& exclude, InductionGap how) const {
  Eigen::VectorXd sum, sq;
  double n = 0;
  moments(evaluator_, normalizer_, learner, "learner", sum, sq, n);
  if (n <= 0) throw std::invalid_argument("induction: the learner's rollouts hold no states");
  const Eigen::VectorXd mean_a = sum / n;
  const Eigen::VectorXd sq_a = sq / n;
  Eigen::VectorXd traj_mean_a;
  if (how == InductionGap::Trajectory) {
    std::vector<StateTrajectory> nonempty;
    for (const auto& t : learner)
      if (t.rows() > 0) nonempty.push_back(t);
    traj_mean_a = featureExpectations(evaluator_, normalizer_, nonempty, expectation_, 2).colwise().mean().transpose();
  }
  std::vector<CandidateGap> out;
  out.reserve(candidates_.size());
  for (int j = 0; j < numCandidates(); ++j) {
    if (!(std_e_[j] > kConstantStd)) continue;
    if (std::find(exclude.begin(), exclude.end(), candidates_[j]) != exclude.end()) continue;
    CandidateGap g;
    g.term = candidates_[j];
    g.expert_mean = mean_e_[j];
    g.learner_mean = mean_a[j];
    g.expert_std = std_e_[j];
    const double pooled_mean = (n_e_ * mean_e_[j] + n * mean_a[j]) / (n_e_ + n);
    const double pooled_sq = (n_e_ * sq_e_[j] + n * sq_a[j]) / (n_e_ + n);
    g.pooled_std = std::sqrt(std::max(0.0, pooled_sq - pooled_mean * pooled_mean));
    g.learner_std = std::sqrt(std::max(0.0, sq_a[j] - mean_a[j] * mean_a[j]));
    if (how == InductionGap::Gain) {
      g.gap = (g.expert_mean - g.learner_mean) / std::max({g.learner_std, 0.1 * g.expert_std, kConstantStd});
    } else if (how == InductionGap::Trajectory) {
      if (!(traj_std_e_[j] > kConstantStd)) continue;  // the same on every demo: no spread to measure by
      g.expert_mean = traj_mean_e_[j];
      g.learner_mean = traj_mean_a[j];
      g.expert_std = traj_std_e_[j];
      g.gap = (g.expert_mean - g.learner_mean) / g.expert_std;
    } else {
      const double denom = how == InductionGap::ExpertStd ? g.expert_std : std::max(g.pooled_std, kConstantStd);
      g.gap = (g.expert_mean - g.learner_mean) / denom;
    }
    if (!std::isfinite(g.gap)) continue;
    out.push_back(std::move(g));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const CandidateGap& a, const CandidateGap& b) { return std::abs(a.gap) > std::abs(b.gap); });
  return out;
}

std::vector<CandidateGap> GapRanker::choose(const std::vector<StateTrajectory>& learner,
                                            const std::vector<Monomial>& model_terms, InductionGap how, int count,
                                            double min_gap, double max_correlation) const {
  if (!(max_correlation > 0))
    throw std::invalid_argument("induction: max_correlation must be > 0, got " + std::to_string(max_correlation));
  const std::vector<CandidateGap> ranked = rank(learner, model_terms, how);
  std::vector<CandidateGap> chosen;
  if (count <= 0) return chosen;
  const bool simplify = max_correlation <= 1.0;
  RowMatrixXd pooled;
  if (simplify) {
    const RowMatrixXd sample_a = sampleStates(normalizer_, learner);
    pooled.resize(sample_e_.rows() + sample_a.rows(), normalizer_.dim());
    pooled << sample_e_, sample_a;
  }
  const auto column = [&](const Monomial& m) {
    Eigen::MatrixXd phi;
    FeatureEvaluator({m}, normalizer_.dim()).evaluateBatch(pooled, phi);
    return Eigen::VectorXd(phi.col(0));
  };
  std::vector<Eigen::VectorXd> kept;  // the columns of model_terms and of the terms chosen
  if (simplify)
    for (const Monomial& m : model_terms) kept.push_back(column(m));
  for (const CandidateGap& c : ranked) {
    if (static_cast<int>(chosen.size()) >= count || std::abs(c.gap) < min_gap) break;
    if (!simplify) {
      chosen.push_back(c);
      continue;
    }
    CandidateGap pick = c;
    Eigen::VectorXd col = column(c.term);
    for (const Monomial& d : divisors(c.term)) {
      const auto it = std::find_if(ranked.begin(), ranked.end(), [&](const CandidateGap& g) { return g.term == d; });
      if (it == ranked.end() || std::abs(it->gap) < min_gap) continue;
      Eigen::VectorXd dcol = column(d);
      if (absCorrelation(col, dcol) >= max_correlation) {
        pick = *it;
        col = std::move(dcol);
        break;  // lowest degree first
      }
    }
    bool copy = false;
    for (const Eigen::VectorXd& k : kept) copy = copy || absCorrelation(col, k) >= max_correlation;
    for (const CandidateGap& g : chosen) copy = copy || g.term == pick.term;
    if (copy) continue;
    kept.push_back(std::move(col));
    chosen.push_back(std::move(pick));
  }
  return chosen;
}

}  // namespace treward::core
