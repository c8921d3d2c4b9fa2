#include "treward/learn/rollout.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "treward/core/random.h"

namespace treward::learn {

std::vector<Rollout> collectRollouts(sim::VecEnv& env, const BatchPolicy& policy, int episodes,
                                     uint64_t seed_base) {
  if (episodes < 0) throw std::invalid_argument("collectRollouts: episodes must be >= 0");
  std::vector<Rollout> out;
  out.reserve(episodes);
  const int od = env.obsDim();
  const int max_steps = env.env(0).options().max_episode_steps > 0
                            ? env.env(0).options().max_episode_steps
                            : 1000;
  RowMatrixXd obs, next, act;
  std::vector<sim::StepInfo> info;
  for (int first = 0; first < episodes; first += env.size()) {
    const int m = std::min(env.size(), episodes - first);
    std::vector<std::vector<double>> rows(m);
    std::vector<Rollout> group(m);
    std::vector<bool> done(m, false);
    obs.resize(env.size(), od);
    for (int i = 0; i < env.size(); ++i)
      env.reset(i, seed_base + static_cast<uint64_t>(first + std::min(i, m - 1)), obs.row(i).data());
    int running = m;
    while (running > 0) {
      policy(obs, act);
      for (int i = 0; i < m; ++i)
        if (!done[i]) rows[i].insert(rows[i].end(), obs.row(i).data(), obs.row(i).data() + od);
      env.step(act, next, info);
      for (int i = 0; i < m; ++i) {
        if (done[i]) continue;
        Rollout& r = group[i];
        r.return_gt += info[i].reward;
        r.mean_x_velocity += info[i].x_velocity;
        ++r.length;
        if (info[i].terminated || info[i].truncated || r.length >= max_steps) {
          done[i] = true;
          r.terminated = info[i].terminated;
          --running;
        }
      }
      obs = next;
    }
    for (int i = 0; i < m; ++i) {
      Rollout& r = group[i];
      r.states = Eigen::Map<const StateTrajectory>(rows[i].data(), r.length, od);
      r.mean_x_velocity /= std::max(1, r.length);
      out.push_back(std::move(r));
    }
  }
  return out;
}

RowMatrixXd randomActionStates(const std::string& task, int episodes, uint64_t seed,
                               bool terminate_when_unhealthy) {
  if (episodes < 1) throw std::invalid_argument("random-action rollouts: episodes must be >= 1");
  sim::EnvOptions opts;
  opts.terminate_when_unhealthy = terminate_when_unhealthy;
  sim::VecEnv env(task, std::min(episodes, 4), opts, 1);
  const Eigen::VectorXd lo = env.env(0).actionLow(), hi = env.env(0).actionHigh();
  std::mt19937_64 rng(core::streams::kRandomActions.derive(seed));
  const BatchPolicy random = [&](const Eigen::Ref<const RowMatrixXd>& o, RowMatrixXd& a) {
    a.resize(o.rows(), lo.size());
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      for (Eigen::Index j = 0; j < a.cols(); ++j)
        a(i, j) = lo[j] + (hi[j] - lo[j]) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  };
  std::vector<StateTrajectory> states;
  for (auto& r : collectRollouts(env, random, episodes, seed)) states.push_back(std::move(r.states));
  return stackTrajectories(states);
}

}  // namespace treward::learn
