#include "treward/core/pseudo_labels.h"

#include "treward/core/random.h"
#include "treward/core/strings.h"

#include <algorithm>

#include <cctype>
#include <chrono>
#include <ctime>
#include <stdexcept>

namespace treward::core {

namespace {
double cpuSecondsSince(std::clock_t c0) {
  return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}
}  // namespace

namespace {
const EnumNames<LabelMode> kLabelModeNames{"label mode",
                                           {{"joint", LabelMode::Joint}, {"marginal", LabelMode::Marginal}}};
}  // namespace

LabelMode parseLabelMode(const std::string& name) { return kLabelModeNames.parse(name); }

std::string toString(LabelMode mode) { return kLabelModeNames.name(mode); }

const EnumNames<LabelMode>& labelModeNames() { return kLabelModeNames; }

double trajectoryLogProbability(const Eigen::Ref<const Eigen::VectorXd>& state_log_density,
                                const Eigen::Ref<const Eigen::VectorXd>& pair_log_density,
                                LabelMode mode) {
  const Eigen::Index T = state_log_density.size();
  if (T == 0) throw std::invalid_argument("log P(tau): trajectory has no states");
  if (mode == LabelMode::Marginal) return state_log_density.sum();
  if (pair_log_density.size() != T - 1)
    throw std::invalid_argument("log P(tau): " + std::to_string(T) + " states need " +
                                std::to_string(T - 1) + " pair densities, got " +
                                std::to_string(pair_log_density.size()));
  // log P(s_1) + sum_{t=1}^{T-1} [log P(s_t, s_t+1) - log P(s_t)]
  double y = state_log_density[0];
  for (Eigen::Index t = 0; t + 1 < T; ++t) y += pair_log_density[t] - state_log_density[t];
  return y;
}

namespace {

// [s_t, s_t+1] of every trajectory, stacked (trajectories in order): the points of P(s_t, s_t+1).
RowMatrixXd consecutivePairs(const std::vector<StateTrajectory>& trajectories) {
  const Eigen::Index d = trajectories.empty() ? 0 : trajectories[0].cols();
  Eigen::Index n = 0;
  for (const auto& t : trajectories) n += std::max<Eigen::Index>(t.rows() - 1, 0);
  RowMatrixXd pairs(n, 2 * d);
  Eigen::Index r = 0;
  for (const auto& t : trajectories) {
    const Eigen::Index m = t.rows() - 1;
    if (m <= 0) continue;
    pairs.block(r, 0, m, d) = t.topRows(m);
    pairs.block(r, d, m, d) = t.bottomRows(m);
    r += m;
  }
  return pairs;
}

}  // namespace

PseudoLabels computePseudoLabels(const std::vector<StateTrajectory>& trajectories,
                                 const PseudoLabelOptions& options) {
  if (trajectories.empty()) throw std::invalid_argument("pseudo-labels: no trajectories");
  const Eigen::Index d = trajectories[0].cols();
  Eigen::Index n_states = 0, n_pairs = 0;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const auto& tr = trajectories[i];
    if (tr.rows() == 0)
      throw std::invalid_argument("pseudo-labels: trajectory " + std::to_string(i) +
                                  " has no states");
    if (tr.cols() != d)
      throw std::invalid_argument("pseudo-labels: trajectory " + std::to_string(i) + " has " +
                                  std::to_string(tr.cols()) + " dimensions, trajectory 0 has " +
                                  std::to_string(d));
    n_states += tr.rows();
    n_pairs += tr.rows() - 1;
  }
  if (options.mode == LabelMode::Joint && n_pairs < 2)
    throw std::invalid_argument(
        "pseudo-labels: the joint KDE needs at least 2 consecutive state "
        "pairs, the trajectories have " +
        std::to_string(n_pairs) + " (use label mode 'marginal' for single-state trajectories)");
  PseudoLabels out;
  out.num_states = static_cast<std::size_t>(n_states);
  {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    RowMatrixXd states = stackTrajectories(trajectories);
    const GaussianKde kde(states, options.kde);
    states.resize(0, 0);
    Eigen::VectorXd err;
    if (options.leave_one_out) {
      std::vector<int> group;
      for (std::size_t i = 0; i < trajectories.size(); ++i)
        group.insert(group.end(), static_cast<std::size_t>(trajectories[i].rows()), static_cast<int>(i));
      out.state_log_density = kde.logDensityAtDataLeaveGroupOut(group);
    } else {
      out.state_log_density = kde.logDensityAtData(&err);
    }
    out.marginal_factor = kde.factor();
    out.marginal_rank = kde.rank();
    out.marginal_subsample_error = err.size() ? err.mean() : 0.0;
    out.marginal_seconds = secondsSince(t0);
    out.marginal_cpu_seconds = cpuSecondsSince(c0);
  }
  if (options.mode == LabelMode::Joint) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    out.num_pairs = static_cast<std::size_t>(n_pairs);
    RowMatrixXd pairs = consecutivePairs(trajectories);
    KdeOptions ko = options.kde;
    ko.seed = streams::kPairKde.derive(options.kde.seed);
    const GaussianKde kde(pairs, ko);
    pairs.resize(0, 0);
    Eigen::VectorXd err;
    if (options.leave_one_out) {
      std::vector<int> group;
      for (std::size_t i = 0; i < trajectories.size(); ++i)
        group.insert(group.end(), static_cast<std::size_t>(std::max<Eigen::Index>(trajectories[i].rows() - 1, 0)),
                     static_cast<int>(i));
      out.pair_log_density = kde.logDensityAtDataLeaveGroupOut(group);
    } else {
      out.pair_log_density = kde.logDensityAtData(&err);
    }
    out.joint_factor = kde.factor();
    out.joint_rank = kde.rank();
    out.joint_subsample_error = err.size() ? err.mean() : 0.0;
    out.joint_seconds = secondsSince(t0);
    out.joint_cpu_seconds = cpuSecondsSince(c0);
  }
  out.log_p.resize(static_cast<Eigen::Index>(trajectories.size()));
  Eigen::Index s0 = 0, p0 = 0;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const Eigen::Index T = trajectories[i].rows();
    const Eigen::VectorXd none;
    out.log_p[static_cast<Eigen::Index>(i)] = trajectoryLogProbability(
        out.state_log_density.segment(s0, T),
        options.mode == LabelMode::Joint
            ? Eigen::Ref<const Eigen::VectorXd>(out.pair_log_density.segment(p0, T - 1))
            : Eigen::Ref<const Eigen::VectorXd>(none),
        options.mode);
    s0 += T;
    p0 += T - 1;
  }
  return out;
}

Eigen::VectorXd labelTrajectories(const std::vector<StateTrajectory>& reference,
                                  const std::vector<StateTrajectory>& queries,
                                  const PseudoLabelOptions& options) {
  if (reference.empty()) throw std::invalid_argument("labelTrajectories: no reference trajectories");
  const Eigen::Index d = reference[0].cols();
  for (std::size_t i = 0; i < queries.size(); ++i) {
    if (queries[i].cols() != d)
      throw std::invalid_argument("labelTrajectories: query trajectory " + std::to_string(i) + " has " +
                                  std::to_string(queries[i].cols()) + " dimensions, the reference " +
                                  std::to_string(d));
    if (queries[i].rows() == 0)
      throw std::invalid_argument("labelTrajectories: query trajectory " + std::to_string(i) + " has no states");
  }
  const GaussianKde marginal(stackTrajectories(reference), options.kde);
  const Eigen::VectorXd state_ld = marginal.logDensity(stackTrajectories(queries));
  Eigen::VectorXd pair_ld;
  if (options.mode == LabelMode::Joint) {
    KdeOptions ko = options.kde;
    ko.seed = streams::kPairKde.derive(options.kde.seed);
    const GaussianKde joint(consecutivePairs(reference), ko);
    pair_ld = joint.logDensity(consecutivePairs(queries));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(queries.size()));
  Eigen::Index s0 = 0, p0 = 0;
  const Eigen::VectorXd none;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const Eigen::Index T = queries[i].rows();
    out[static_cast<Eigen::Index>(i)] = trajectoryLogProbability(
        state_ld.segment(s0, T),
        options.mode == LabelMode::Joint ? Eigen::Ref<const Eigen::VectorXd>(pair_ld.segment(p0, T - 1))
                                         : Eigen::Ref<const Eigen::VectorXd>(none),
        options.mode);
    s0 += T;
    p0 += T - 1;
  }
  return out;
}

}  // namespace treward::core
