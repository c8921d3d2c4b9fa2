#pragma once
/// @file bench_util.h
/// @brief What the benchmarks share: clocks, the median, and the measured GEMM peak.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "treward/rl/gemm.h"

namespace treward::bench {

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of the calling thread / the whole process (robust to being descheduled on a busy
// machine; used for the peaks and as a second figure next to the wall-clock rates).
inline double threadCpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
inline double processCpu() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// GFLOP/s of C = A B (256^3) with the active kernel; best of `rounds` timings of ~0.25 s.
inline double gemmPeak(int rounds) {
  const int n = 256;
  std::vector<float> a(n * n), b(n * n), c(n * n);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1);
  for (auto& x : a) x = u(rng);
  for (auto& x : b) x = u(rng);
  for (int i = 0; i < 200; ++i)
    rl::gemm::matmul(n, n, n, a.data(), n, false, b.data(), n, false, c.data(), n, false);
  double best = 0;
  for (int r = 0; r < rounds; ++r) {
    int reps = 0;
    const double t0 = threadCpu();
    double dt = 0;
    do {
      for (int i = 0; i < 50; ++i)
        rl::gemm::matmul(n, n, n, a.data(), n, false, b.data(), n, false, c.data(), n, false);
      reps += 50;
      dt = threadCpu() - t0;
    } while (dt < 0.25);
    best = std::max(best, 2.0 * n * n * n * reps / dt * 1e-9);
  }
  return best;
}

/// @p v with @p prec decimals (the JSON lines).
inline std::string fmt(double v, int prec = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}

/// The 1-minute load average (/proc/loadavg), -1 when it cannot be read.
inline double loadAverage() {
  double load = -1;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  return load;
}

}  // namespace treward::bench
