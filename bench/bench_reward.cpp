// bench_reward: single-thread reward evaluation throughput (20 terms, 17-dim state).
// Prints one JSON line last: {"bench":"reward","evals_per_s":...}.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "treward/core/monomial.h"
#include "treward/core/reward_model.h"

using namespace treward;

int main() {
  constexpr int kDim = 17, kTerms = 20, kStates = 4096, kRepeats = 7;
  std::mt19937_64 rng(1);
  auto cands = core::candidateMonomials(kDim, 3);
  std::shuffle(cands.begin(), cands.end(), rng);
  cands.resize(kTerms);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd w(kTerms), off(kDim), sc(kDim);
  for (int k = 0; k < kTerms; ++k) w[k] = u(rng);
  for (int i = 0; i < kDim; ++i) {
    off[i] = u(rng);
    sc[i] = 0.5 + std::abs(u(rng));
  }
  const core::RewardModel model("bench", {}, core::Normalizer(off, sc), cands, w);
  RowMatrixXd states(kStates, kDim);
  for (int i = 0; i < states.size(); ++i) states.data()[i] = 3.0 * u(rng);

  // R(s) one state at a time (what reward_server and the simulator loop do per step).
  std::vector<double> rates;
  double sink = 0.0;
  const int per_rep = 500;  // passes over the state block
  for (int rep = 0; rep < kRepeats; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int p = 0; p < per_rep; ++p)
      for (int i = 0; i < kStates; ++i) sink += model.evaluate(states.row(i).data());
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(per_rep * double(kStates) / dt);
  }
  std::sort(rates.begin(), rates.end());
  const double single = rates[rates.size() / 2];

  // Batch phi(s) (the replay-relabelling path): states per second.
  std::vector<double> brates;
  Eigen::MatrixXd phi;
  for (int rep = 0; rep < kRepeats; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int p = 0; p < 100; ++p) {
      model.featuresBatch(states, phi);
      sink += phi(0, 0);
    }
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    brates.push_back(100.0 * kStates / dt);
  }
  std::sort(brates.begin(), brates.end());
  const double batch = brates[brates.size() / 2];
  std::printf("reward evaluation, %d terms, %d-dim state, 1 thread, median of %d repeats\n", kTerms,
              kDim, kRepeats);
  std::printf("  single-state R(s):        %.3g evals/s (%.0f ns/eval)\n", single, 1e9 / single);
  std::printf("  batch phi(s), 4096 rows:  %.3g states/s\n", batch);
  std::printf("  (checksum %g)\n", sink);
  std::printf("{\"bench\":\"reward\",\"terms\":%d,\"dim\":%d,\"evals_per_s\":%.0f,"
              "\"batch_states_per_s\":%.0f,\"target_evals_per_s\":2000000,\"meets_target\":%s}\n",
              kTerms, kDim, single, batch, single >= 2e6 ? "true" : "false");
  return 0;
}
