#pragma once
// Shared by the reward_server rostests (fuzz, load): State stamps that carry a sequence number,
// an independent computation of R(s) of a RewardModel message, and a comparison of models.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <ros/time.h>
#include <treward/RewardModel.h>

namespace treward::test {

/// Seconds of the stamp of sequence number 0 (far from any stamp the other tests use).
inline constexpr uint32_t kSeqBaseSec = 200000;

/// Stamp carrying @p seq: kSeqBaseSec + seq milliseconds, exactly representable.
inline ros::Time seqStamp(uint32_t seq) {
  return ros::Time(kSeqBaseSec + seq / 1000, (seq % 1000) * 1000000u);
}

/// The sequence number of a seqStamp(); false for any other stamp.
inline bool seqOfStamp(const ros::Time& t, uint32_t& seq) {
  if (t.sec < kSeqBaseSec || t.nsec % 1000000u != 0) return false;
  seq = (t.sec - kSeqBaseSec) * 1000u + t.nsec / 1000000u;
  return true;
}

/// @brief R(s) of a RewardModel message, computed independently of core::RewardModel:
///        z = (clip(s, low, high) - offset) / scale (no clip when low/high are empty), each
///        term weight * prod z^power with std::pow. Writes the term values to @p terms if given.
inline double msgReward(const treward::RewardModel& m, const std::vector<double>& s,
                        std::vector<double>* terms = nullptr) {
  const bool clip = !m.state_low.empty();
  std::vector<double> z(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double v = clip ? std::min(std::max(s[i], m.state_low[i]), m.state_high[i]) : s[i];
    z[i] = (v - m.state_offset[i]) / m.state_scale[i];
  }
  if (terms) terms->clear();
  double r = 0.0;
  for (const auto& t : m.terms) {
    double v = t.weight;
    for (std::size_t j = 0; j < t.index.size(); ++j) v *= std::pow(z[t.index[j]], t.power[j]);
    if (terms) terms->push_back(v);
    r += v;
  }
  return r;
}

/// @brief Tolerance for comparing a served reward with msgReward(): the two sum the same
///        products in a different order and form them differently (prefix products vs pow).
inline double rewardTolerance(const std::vector<double>& term_values) {
  double sum_abs = 0.0;
  for (double v : term_values) sum_abs += std::abs(v);
  return 1e-9 * (1.0 + sum_abs);
}

/// @brief Empty when @p served is the model @p sent (names, normalizer, task, terms in order
///        with index, power and weight); otherwise what differs. @p sent without state names
///        means the default names s0, s1, ...
inline std::string modelDifference(const treward::RewardModel& sent, const treward::RewardModel& served) {
  std::ostringstream d;
  std::vector<std::string> names = sent.state_names;
  if (names.empty())
    for (std::size_t i = 0; i < sent.state_offset.size(); ++i) names.push_back("s" + std::to_string(i));
  if (served.task != sent.task) d << "task differs; ";
  if (served.state_names != names) d << "state_names differ; ";
  if (served.state_offset != sent.state_offset) d << "state_offset differs; ";
  if (served.state_scale != sent.state_scale) d << "state_scale differs; ";
  if (served.state_low != sent.state_low) d << "state_low differs; ";
  if (served.state_high != sent.state_high) d << "state_high differs; ";
  if (served.terms.size() != sent.terms.size()) {
    d << served.terms.size() << " terms served, " << sent.terms.size() << " sent; ";
  } else {
    for (std::size_t k = 0; k < sent.terms.size(); ++k) {
      const auto &a = sent.terms[k], &b = served.terms[k];
      if (a.index != b.index || a.power != b.power || !(a.weight == b.weight)) {
        d << "term " << k << " differs; ";
        break;
      }
    }
  }
  return d.str();
}

}  // namespace treward::test
