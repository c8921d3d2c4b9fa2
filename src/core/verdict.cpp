#include "treward/core/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace treward::core {

namespace {

std::string fmt(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The values of dimension j of every trajectory, sorted.
Eigen::VectorXd sortedColumn(const std::vector<const StateTrajectory*>& ts, int j) {
  Eigen::Index n = 0;
  for (const StateTrajectory* t : ts) n += t->rows();
  Eigen::VectorXd v(n);
  n = 0;
  for (const StateTrajectory* t : ts) {
    v.segment(n, t->rows()) = t->col(j);
    n += t->rows();
  }
  std::sort(v.data(), v.data() + v.size());
  return v;
}

void checkTrajectories(const std::vector<const StateTrajectory*>& ts, int dim, const char* what) {
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const StateTrajectory& t = *ts[i];
    if (t.cols() != dim)
      throw std::invalid_argument(std::string(what) + " trajectory " + std::to_string(i) + " has " +
                                  std::to_string(t.cols()) + " state dimensions, the demos " + std::to_string(dim));
    if (!t.allFinite()) {
      for (Eigen::Index r = 0; r < t.rows(); ++r)
        if (!t.row(r).allFinite())
          throw std::invalid_argument(std::string(what) + " trajectory " + std::to_string(i) + ", state " +
                                      std::to_string(r) + ": a value is NaN or infinite");
    }
  }
}

}  // namespace

void VerdictOptions::validate() const {
  if (!(max_gap > 0) || !std::isfinite(max_gap)) throw std::invalid_argument("verdict.max_gap must be > 0");
  if (!(holdout_factor >= 0) || !std::isfinite(holdout_factor))
    throw std::invalid_argument("verdict.holdout_factor must be >= 0");
  if (!(min_length_ratio >= 0 && min_length_ratio <= 1))
    throw std::invalid_argument("verdict.min_length_ratio must be in [0, 1]");
  if (reported < 1) throw std::invalid_argument("verdict.reported must be >= 1");
  if (!(min_spread >= 0)) throw std::invalid_argument("verdict.min_spread must be >= 0");
  if (!(min_progress_ratio >= 0 && min_progress_ratio <= 1))
    throw std::invalid_argument("verdict.min_progress_ratio must be in [0, 1]");
  if (!(min_travel_speed >= 0) || !std::isfinite(min_travel_speed))
    throw std::invalid_argument("verdict.min_travel_speed must be >= 0");
}

double wasserstein1dSorted(const double* a, Eigen::Index n, const double* b, Eigen::Index m) {
  if (n < 1 || m < 1) throw std::invalid_argument("wasserstein1dSorted: an empty sample");
  // integral over t of |F_a(t) - F_b(t)|, walking both sorted samples in merged order
  Eigen::Index i = 0, j = 0;
  double fa = 0, fb = 0, total = 0;
  double prev = std::min(a[0], b[0]);
  while (i < n || j < m) {
    const double next = (j >= m || (i < n && a[i] <= b[j])) ? a[i] : b[j];
    total += std::abs(fa - fb) * (next - prev);
    while (i < n && a[i] == next) ++i;
    while (j < m && b[j] == next) ++j;
    fa = static_cast<double>(i) / static_cast<double>(n);
    fb = static_cast<double>(j) / static_cast<double>(m);
    prev = next;
  }
  return total;
}

DemoReference::DemoReference(const std::vector<StateTrajectory>& demos, std::vector<std::string> names,
                             VerdictOptions options)
    : opt_(options), names_(std::move(names)) {
  std::vector<const StateTrajectory*> p;
  for (const auto& t : demos)
    if (t.rows() > 0) p.push_back(&t);  // an empty demo holds no state
  build(p);
}

DemoReference::DemoReference(const RowMatrixXd& stacked, const std::vector<Eigen::Index>& lengths,
                             std::vector<std::string> names, VerdictOptions options)
    : opt_(options), names_(std::move(names)) {
  std::vector<StateTrajectory> own;
  if (lengths.empty()) {
    own.push_back(stacked);
  } else {
    Eigen::Index at = 0;
    for (Eigen::Index n : lengths) {
      if (n == 0) continue;  // an empty demo holds no state
      if (n < 0 || at + n > stacked.rows())
        throw std::invalid_argument("verdict: the demo lengths do not add up to the " +
                                    std::to_string(stacked.rows()) + " stacked demo states");
      own.push_back(stacked.middleRows(at, n));
      at += n;
    }
    if (at != stacked.rows())
      throw std::invalid_argument("verdict: the demo lengths sum to " + std::to_string(at) + " but " +
                                  std::to_string(stacked.rows()) + " demo states are stacked");
  }
  std::vector<const StateTrajectory*> p;
  for (const auto& t : own) p.push_back(&t);
  build(p);
}

void DemoReference::build(const std::vector<const StateTrajectory*>& demos) {
  opt_.validate();
  if (demos.empty()) throw std::invalid_argument("verdict: no demo holds a state");
  const int dim = static_cast<int>(demos.front()->cols());
  if (dim < 1) throw std::invalid_argument("verdict: the demos have no state dimension");
  checkTrajectories(demos, dim, "demo");
  if (names_.empty())
    for (int j = 0; j < dim; ++j) names_.push_back("s" + std::to_string(j));
  if (static_cast<int>(names_.size()) != dim)
    throw std::invalid_argument("verdict: " + std::to_string(names_.size()) + " state names for " +
                                std::to_string(dim) + " state dimensions");
  dim_ = dim;
  sorted_.clear();
  mean_.resize(dim);
  spread_.resize(dim);
  double total = 0;
  for (const StateTrajectory* t : demos) total += static_cast<double>(t->rows());
  mean_length_ = total / static_cast<double>(demos.size());
  for (int j = 0; j < dim; ++j) {
    sorted_.push_back(sortedColumn(demos, j));
    const Eigen::VectorXd& v = sorted_.back();
    mean_[j] = v.mean();
    spread_[j] = std::sqrt((v.array() - mean_[j]).square().mean());
  }
  // How far demos are from each other: odd trajectories against even ones.
  holdout_gap_ = Verdict::kNaN;
  if (demos.size() >= 2) {
    std::vector<const StateTrajectory*> even, odd;
    for (std::size_t i = 0; i < demos.size(); ++i) (i % 2 ? odd : even).push_back(demos[i]);
    double worst = 0;
    for (int j = 0; j < dim; ++j) {
      if (!(spread_[j] > opt_.min_spread)) continue;
      const Eigen::VectorXd a = sortedColumn(even, j), b = sortedColumn(odd, j);
      worst = std::max(worst, wasserstein1dSorted(a.data(), a.size(), b.data(), b.size()) / spread_[j]);
    }
    holdout_gap_ = worst;
  }
  // Does the base travel? Its mean horizontal velocity against the spread along that direction.
  travels_ = false;
  demo_speed_ = Verdict::kNaN;
  travel_name_.clear();
  const std::vector<int>& tr = opt_.travel_states;
  if (tr.empty()) return;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (tr[k] < 0 || tr[k] >= dim)
      throw std::invalid_argument("verdict: travel state " + std::to_string(tr[k]) + " is not one of the " +
                                  std::to_string(dim) + " state dimensions");
    for (std::size_t l = 0; l < k; ++l)
      if (tr[l] == tr[k]) throw std::invalid_argument("verdict: travel state " + std::to_string(tr[k]) + " twice");
    travel_name_ += (k ? "+" : "") + names_[static_cast<std::size_t>(tr[k])];
  }
  Eigen::VectorXd m(tr.size());
  for (std::size_t k = 0; k < tr.size(); ++k) m[static_cast<Eigen::Index>(k)] = mean_[tr[k]];
  const double speed = m.norm();
  if (!(speed > 0)) return;
  direction_ = m / speed;
  double sq = 0, n = 0;
  for (const StateTrajectory* t : demos)
    for (Eigen::Index r = 0; r < t->rows(); ++r) {
      double p = 0;
      for (std::size_t k = 0; k < tr.size(); ++k) p += direction_[static_cast<Eigen::Index>(k)] * (*t)(r, tr[k]);
      sq += (p - speed) * (p - speed);
      n += 1;
    }
  const double spread = std::sqrt(sq / n);
  demo_speed_ = speed;
  travels_ = speed >= opt_.min_travel_speed * spread;
}

Verdict DemoReference::judge(const std::vector<StateTrajectory>& learner, int max_episode_steps) const {
  std::vector<const StateTrajectory*> p;
  for (const auto& t : learner) p.push_back(&t);
  return judge(p, max_episode_steps);
}

Verdict DemoReference::judge(const std::vector<const StateTrajectory*>& learner, int max_episode_steps) const {
  Verdict v;
  std::vector<const StateTrajectory*> ts;
  for (const StateTrajectory* t : learner)
    if (t->rows() > 0) ts.push_back(t);
  if (!valid() || ts.empty()) return v;
  checkTrajectories(ts, dim_, "learner");
  v.measured = true;
  v.learner_episodes = static_cast<int>(ts.size());
  double total = 0;
  for (const StateTrajectory* t : ts) total += static_cast<double>(t->rows());
  v.learner_length = total / static_cast<double>(ts.size());
  v.demo_length = max_episode_steps > 0 ? std::min<double>(mean_length_, max_episode_steps) : mean_length_;
  v.length_ratio = v.learner_length / v.demo_length;
  v.min_length_ratio = opt_.min_length_ratio;

  std::vector<StateGap> gaps;
  double sum = 0;
  for (int j = 0; j < dim_; ++j) {
    if (!(spread_[j] > opt_.min_spread)) continue;
    const Eigen::VectorXd l = sortedColumn(ts, j);
    StateGap g;
    g.index = j;
    g.name = names_[j];
    g.gap = wasserstein1dSorted(l.data(), l.size(), sorted_[j].data(), sorted_[j].size()) / spread_[j];
    g.learner_mean = l.mean();
    g.demo_mean = mean_[j];
    g.demo_spread = spread_[j];
    sum += g.gap;
    gaps.push_back(g);
  }
  std::stable_sort(gaps.begin(), gaps.end(), [](const StateGap& a, const StateGap& b) { return a.gap > b.gap; });
  v.holdout_gap = holdout_gap_;
  v.gap_limit = std::max(opt_.max_gap, std::isfinite(holdout_gap_) ? opt_.holdout_factor * holdout_gap_ : 0.0);
  if (!gaps.empty()) {
    v.mean_gap = sum / static_cast<double>(gaps.size());
    v.largest_gap = gaps.front().gap;
    v.largest_gap_index = gaps.front().index;
    v.largest_gap_name = gaps.front().name;
    gaps.resize(std::min<std::size_t>(gaps.size(), static_cast<std::size_t>(opt_.reported)));
    v.largest = gaps;
  } else {
    v.largest_gap = 0;
    v.mean_gap = 0;
  }
  const bool long_enough = v.length_ratio >= opt_.min_length_ratio;
  v.travel_name = travel_name_;
  v.demo_speed = demo_speed_;
  if (travels_) {
    double speed = 0;
    for (std::size_t k = 0; k < opt_.travel_states.size(); ++k) {
      double sum = 0, n = 0;
      for (const StateTrajectory* t : ts) {
        sum += t->col(opt_.travel_states[k]).sum();
        n += static_cast<double>(t->rows());
      }
      speed += direction_[static_cast<Eigen::Index>(k)] * sum / n;
    }
    v.travels = true;
    v.learner_speed = speed;
    v.progress_ratio = (speed * v.learner_length) / (demo_speed_ * v.demo_length);
    v.min_progress_ratio = opt_.min_progress_ratio;
    v.matches = long_enough && v.progress_ratio >= opt_.min_progress_ratio;
  } else {
    v.matches = v.largest_gap <= v.gap_limit && long_enough;
  }
  return v;
}

std::string Verdict::word() const { return !measured ? "not_measured" : matches ? "does" : "does_not"; }

std::string Verdict::summary() const {
  if (!measured) return "no verdict (no demo or learner states)";
  const bool gap_fails = largest_gap > gap_limit;
  const std::string gap = largest_gap_name.empty()
                              ? std::string("no feature varies over the demos")
                              : "largest gap " + largest_gap_name + " " + fmt(largest_gap, 2) + " spreads";
  std::string more;
  for (std::size_t k = 1; gap_fails && k < std::min<std::size_t>(largest.size(), 3); ++k)
    more += (more.empty() ? "" : ", ") + largest[k].name + " " + fmt(largest[k].gap, 2);
  const std::string next = more.empty() ? std::string() : "; next " + more;
  const std::string holdout =
      std::isfinite(holdout_gap) ? "; demos against demos " + fmt(holdout_gap, 2) : std::string();
  const std::string episodes = "episodes " + fmt(learner_length, 0) + " steps, the demos' " + fmt(demo_length, 0);
  const std::string short_episodes = length_ratio < min_length_ratio
                                         ? "its episodes last " + fmt(learner_length, 0) + " steps, the demos' " +
                                               fmt(demo_length, 0) + " (below " + fmt(min_length_ratio, 2) +
                                               " of them)"
                                         : std::string();
  if (travels) {
    // Two digits, or three where two would round onto the limit ("0.799", not "0.80 ... below 0.80").
    const int digits = std::abs(progress_ratio - min_progress_ratio) < 0.005 ? 3 : 2;
    const std::string distance = "its base covers " + fmt(progress_ratio, digits) + " x the demos' distance per episode (" +
                                 travel_name + " " + fmt(learner_speed, 2) + ", the demos' " + fmt(demo_speed, 2) +
                                 ")";
    // The gaps are reported, not judged, where the base travels (another gait, the same ground).
    const std::string posture =
        gap + (gap_fails ? ", beyond " + fmt(gap_limit, 2) + ": it moves otherwise than the demos" : std::string());
    if (matches) return "does what the demos do (" + distance + "; " + episodes + "; " + posture + next + ")";
    std::string why;
    if (progress_ratio < min_progress_ratio) why = distance + ", below " + fmt(min_progress_ratio, 2);
    if (!short_episodes.empty()) why += (why.empty() ? "" : "; ") + short_episodes;
    return "does not do what the demos do: " + why + "; " + posture + next + holdout;
  }
  if (matches)
    return "does what the demos do (" + gap + ", limit " + fmt(gap_limit, 2) + holdout + "; " + episodes + ")";
  std::string why = short_episodes;
  why += (why.empty() ? "" : "; ") + gap + " (limit " + fmt(gap_limit, 2) + (gap_fails ? ")" : ", within it)");
  return "does not do what the demos do: " + why + next + holdout;
}

}  // namespace treward::core
