#pragma once
/// @file random.h
/// @brief The project's random numbers: named seed streams and distributions of our own on
///        std::mt19937_64 (whose output the C++ standard fixes bit for bit), so a run gives the
///        same numbers with any standard library. std::uniform_*_distribution are not used: the
///        standard leaves their algorithms open.
///
/// uniformReal() and uniformInt() implement the algorithms libstdc++ uses for
/// std::uniform_real_distribution<double> and std::uniform_int_distribution on a 64-bit engine
/// (generate_canonical with one draw; Lemire's multiply-and-reject), so runs recorded before
/// these functions existed reproduce on libstdc++, and now everywhere.
#include <algorithm>
#include <cstdint>
#include <random>

namespace treward::core {

/// SplitMix64 finaliser: a well-mixed 64-bit function of @p x.
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// @brief How one stream's seed follows from a user seed and an index (an episode or an
///        iteration): ((seed * mul + add) ^ mix) + index * step.
struct SeedStream {
  const char* name;
  uint64_t mul, add, mix, step;
  uint64_t derive(uint64_t seed, uint64_t index = 0) const { return ((seed * mul + add) ^ mix) + index * step; }
};

/// The named streams. Changing one changes every run's numbers: add a new one instead.
namespace streams {
/// SAC training episode @p index of a trainer seeded with @p seed (the task's reset).
inline constexpr SeedStream kTrainingEpisode{"training episode", 1000003ULL, 0, 0, 1};
/// The expert-state reset draw of a training episode (derived from the episode's seed).
inline constexpr SeedStream kExpertReset{"expert-state reset", 1, 0, 0xD1B54A32D192ED03ULL, 0};
/// A fresh SAC agent at IRL iteration @p index (irl.sac_reset_every).
inline constexpr SeedStream kAgentReset{"agent reset", 1, 0, 0, 7919};
/// The learner rollouts of IRL iteration @p index that estimate mu_a (the same initial states
/// for every IRL seed, so seeds differ in their learners, not in their test states).
inline constexpr SeedStream kIrlRollouts{"IRL rollouts", 0, 500000ULL, 0, 1000};
/// The deterministic-action check of IRL iteration @p index (irl.check_episodes): reset seeds
/// of their own, apart from the rollouts' and from every evaluation's (3000000 on).
inline constexpr SeedStream kIrlCheck{"IRL policy check", 0, 50000000ULL, 0, 1000};
/// Random-action rollouts (treward box, baselines).
inline constexpr SeedStream kRandomActions{"random actions", 1, 0, 0x5851F42D4C957F2DULL, 0};
/// Sampled actions of an evaluation (one LCG step of the evaluation's seed base).
inline constexpr SeedStream kEvaluationActions{"evaluation actions", 6364136223846793005ULL,
                                               1442695040888963407ULL, 0, 0};
/// Sampled actions while recording demonstrations.
inline constexpr SeedStream kDemoActions{"demo actions", 7919ULL, 1, 0, 0};
/// A SAC trainer's own generator (its actions' noise), of the trainer's seed.
inline constexpr SeedStream kTrainerActions{"trainer actions", 0x9E3779B97F4A7C15ULL, 17, 0, 0};
/// The fresh SAC agent of IRL iteration @p index (irl.fresh_sac_each_iteration).
inline constexpr SeedStream kFreshAgent{"fresh agent", 1, 0, 0, 1000};
/// The Wasserstein subsample of IRL iteration @p index (metrics.csv's wasserstein).
inline constexpr SeedStream kIrlWasserstein{"IRL Wasserstein subsample", 1, 0, 0, 1};
/// The reset of recorded expert episode @p index (record-demo --seed S: S + index).
inline constexpr SeedStream kDemoExpertReset{"demo expert reset", 1, 0, 0, 1};
/// The reset of recorded non-expert episode @p index (S + 100000 + index).
inline constexpr SeedStream kDemoNonExpertReset{"demo non-expert reset", 1, 100000ULL, 0, 1};
/// The pair KDE of the pseudo-labels (kde.seed + 1), beside the state KDE's own seed.
inline constexpr SeedStream kPairKde{"pair KDE", 1, 1, 0, 0};
/// The deterministic evaluation episodes that close `treward train-expert` and `train-policy`:
/// the reset seed base 900000 + seed * 1000 of a trainer seeded with @p seed.
inline constexpr SeedStream kPolicyEvaluation{"policy evaluation", 1000ULL, 900000ULL, 0, 0};

/// The mixedStream() indices, one per consumer of a seed (every one in this list).
namespace mixed {
/// The feature selection's streams of its config seed (selection.seed, bootstrap.seed).
inline constexpr uint64_t kSelectionNoise = 1, kSelectionWeights = 2, kSelectionKde = 3, kSelectionFolds = 4,
                          kSelectionRandomTerms = 5, kSelectionBootstrap = 6;
/// A discriminator's parameter initialisation, of the seed its AdversarialReward derives.
inline constexpr uint64_t kGailParameters = 1, kAirlParameters = 2;
/// The adversarial learner's own draws of irl.seed: the discriminator's seed and its batches.
inline constexpr uint64_t kDiscriminatorInit = 11, kDiscriminatorBatches = 12;
}  // namespace mixed
}  // namespace streams

/// @brief Independent stream @p n (1, 2, ...) of a seed, mixed with splitmix64 (the selection's
///        noise labels, initial weights, KDE subsampling, folds, random terms).
inline uint64_t mixedStream(uint64_t seed, uint64_t n) { return splitmix64(seed ^ splitmix64(n)); }

/// Uniform double in [0, 1) from the top 53 bits of one draw.
inline double unitDouble(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// @brief Uniform double in [a, b): one draw d, u = d / 2^64 rounded to double (kept below 1),
///        a + u (b - a) in that order of operations (libstdc++'s algorithm).
inline double uniformReal(std::mt19937_64& rng, double a, double b) {
  double u = static_cast<double>(rng()) * 0x1.0p-64;
  if (u >= 1.0) u = 0x1.fffffffffffffp-1;  // nextafter(1, 0)
  return u * (b - a) + a;
}

/// @brief Uniform integer in [0, n) by Lemire's multiply-and-reject (unbiased; n >= 1).
inline uint64_t uniformBelow(std::mt19937_64& rng, uint64_t n) {
  unsigned __int128 product = static_cast<unsigned __int128>(rng()) * n;
  auto low = static_cast<uint64_t>(product);
  if (low < n) {
    const uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      product = static_cast<unsigned __int128>(rng()) * n;
      low = static_cast<uint64_t>(product);
    }
  }
  return static_cast<uint64_t>(product >> 64);
}

/// @brief Uniform integer in [lo, hi] (inclusive; lo <= hi).
template <class Int>
Int uniformInt(std::mt19937_64& rng, Int lo, Int hi) {
  const uint64_t range = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo);
  if (range == UINT64_MAX) return static_cast<Int>(rng());
  return static_cast<Int>(static_cast<uint64_t>(lo) + uniformBelow(rng, range + 1));
}

/// @brief Index in [0, n) by multiply-shift without rejection (bias below n / 2^64; n > 0):
///        one draw per index, for replay-buffer minibatches.
inline std::size_t fastIndex(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>((static_cast<unsigned __int128>(rng()) * n) >> 64);
}

}  // namespace treward::core
