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

}  // namespace treward::core
