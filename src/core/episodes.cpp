#include "treward/core/episodes.h"

#include <cmath>
#include <stdexcept>

namespace treward::core {

void StateSamples::add(const std::vector<double>& v, double time, bool marker_before, int64_t episode,
                       int64_t step) {
  StateSample s;
  s.offset = values.size();
  s.size = v.size();
  s.time = time;
  s.marker_before = marker_before;
  s.episode = episode;
  s.step = step;
  values.insert(values.end(), v.begin(), v.end());
  samples.push_back(s);
}

std::vector<std::size_t> episodeStarts(const std::vector<StateSample>& samples, const SplitRule& rule) {
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    bool split = i == 0 || samples[i].marker_before;
    if (i > 0) {
      if (rule.episode_field) {
        split = split || samples[i].episode != samples[i - 1].episode || samples[i].step == 0;
      } else {
        const double dt = samples[i].time - samples[i - 1].time;
        if (rule.time_gap > 0) split = split || std::abs(dt) > rule.time_gap;
        if (rule.split_when_time_goes_back) split = split || dt < 0;
      }
    }
    if (split) starts.push_back(i);
  }
  return starts;
}

SplitTrajectories splitTrajectories(const StateSamples& in, const SplitOptions& options) {
  const std::vector<StateSample>& samples = in.samples;
  const std::string& where = options.where;
  if (samples.empty()) throw std::runtime_error(where + " has no messages");
  const std::size_t d = samples.front().size;
  if (d == 0) throw std::runtime_error(where + ": trajectory 0, step 0 (message 0): the state has no values");
  std::vector<std::size_t> starts = episodeStarts(samples, options.rule);
  std::size_t end_sample = samples.size();
  if (options.max_trajectories > 0 && starts.size() > options.max_trajectories) {
    end_sample = starts[options.max_trajectories];
    starts.resize(options.max_trajectories);
  }
  if (options.min_trajectories > 0 && starts.size() < options.min_trajectories) {
    const SplitRule& r = options.rule;
    std::string how = r.episode_field ? "episode field changes or step returns to 0"
                      : r.time_gap > 0 ? "gaps over " + std::to_string(r.time_gap) + " s"
                                       : std::string("(time-gap splitting disabled)");
    if (!options.marker_source.empty()) how += " or " + options.marker_source;
    if (options.max_trajectories > 0) how += "; max_trajectories " + std::to_string(options.max_trajectories);
    throw std::runtime_error(where + ": found " + std::to_string(starts.size()) + " trajectories (split on " + how +
                             "), at least " + std::to_string(options.min_trajectories) + " are needed");
  }
  SplitTrajectories out;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::size_t b = starts[k];
    const std::size_t e = k + 1 < starts.size() ? starts[k + 1] : end_sample;
    StateTrajectory traj(static_cast<Eigen::Index>(e - b), static_cast<Eigen::Index>(d));
    for (std::size_t i = b; i < e; ++i) {
      const StateSample& s = samples[i];
      const std::string at = where + ": trajectory " + std::to_string(k) + ", step " + std::to_string(i - b) +
                             " (message " + std::to_string(i) +
                             (s.episode >= 0 ? ", episode " + std::to_string(s.episode) : "") + ")";
      if (s.size != d)
        throw std::runtime_error(at + ": the state has " + std::to_string(s.size) +
                                 " values, but the first state of the topic has " + std::to_string(d) +
                                 " (ragged dimensions)");
      for (std::size_t j = 0; j < d; ++j) {
        const double v = in.values[s.offset + j];
        if (!std::isfinite(v))
          throw std::runtime_error(at + ": dimension " + std::to_string(j) +
                                   (j < options.state_names.size() ? " (" + options.state_names[j] + ")" : "") +
                                   " is " + std::to_string(v));
        traj(static_cast<Eigen::Index>(i - b), static_cast<Eigen::Index>(j)) = v;
      }
    }
    out.trajectories.push_back(std::move(traj));
    out.episode_ids.push_back(samples[b].episode);
    out.start_times.push_back(samples[b].time);
    out.samples_used += e - b;
  }
  return out;
}

}  // namespace treward::core
