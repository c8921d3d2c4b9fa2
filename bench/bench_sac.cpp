// bench_sac: updates per second of treward::rl::Sac (obs 17, act 6, 2x256, batch 256) on 1 and
// 2 threads, the machine's measured single-precision GEMM peak, and the fraction of it reached.
//
//   bench_sac [--seconds S] [--repeats R] [--threads 1,2] [--isa auto|avx2|avx512|all]
//
// Every configuration is warmed up for one second, then timed R times for S seconds each; the
// median is reported. The GEMM peak is the best of several timings of a 256x256x256 product
// (the largest product of the update) through the same kernel the update uses. The last line
// printed is one JSON object (see bench/README.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.h"
#include "treward/rl/gemm.h"
#include "treward/rl/replay_buffer.h"
#include "treward/rl/sac.h"

using treward::rl::ReplayBuffer;
using treward::rl::Sac;
using treward::rl::SacConfig;
namespace gemm = treward::rl::gemm;
using namespace treward::bench;  // NOLINT: the benchmarks' clocks, median and GEMM peak

namespace {

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__)
#define TREWARD_HAVE_ROOF 1
// Register-only FMA throughput (12 independent accumulator chains): the roof for any GEMM.
#define TREWARD_FMA_ROOF(NAME, TARGET, VEC, WIDTH, SET1, FMA, ADD)                        \
  __attribute__((target(TARGET))) double NAME(double secs) {                              \
    VEC acc[12];                                                                          \
    for (int i = 0; i < 12; ++i) acc[i] = SET1(1.0f + 1e-7f * i);                         \
    const VEC b = SET1(0.9999999f), c = SET1(1e-7f);                                      \
    long iters = 0;                                                                       \
    const double t0 = threadCpu();                                                        \
    double dt = 0;                                                                        \
    do {                                                                                  \
      for (int r = 0; r < 100000; ++r) {                                                  \
        _Pragma("GCC unroll 12") for (int i = 0; i < 12; ++i) acc[i] = FMA(acc[i], b, c); \
      }                                                                                   \
      iters += 100000;                                                                    \
      dt = threadCpu() - t0;                                                              \
    } while (dt < secs);                                                                  \
    for (int i = 1; i < 12; ++i) acc[0] = ADD(acc[0], acc[i]); /* keep every chain */     \
    float out[WIDTH];                                                                     \
    std::memcpy(out, &acc[0], sizeof out);                                                \
    volatile float sink = out[1];                                                         \
    (void)sink;                                                                           \
    return 12.0 * WIDTH * 2 * iters / dt * 1e-9;                                          \
  }
}  // namespace
#include <immintrin.h>
namespace {
TREWARD_FMA_ROOF(roofAvx2, "avx2,fma", __m256, 8, _mm256_set1_ps, _mm256_fmadd_ps, _mm256_add_ps)
TREWARD_FMA_ROOF(roofAvx512, "avx512f", __m512, 16, _mm512_set1_ps, _mm512_fmadd_ps, _mm512_add_ps)
#endif

struct Result {
  double median = 0;      // updates per wall-clock second
  double median_cpu = 0;  // updates per CPU second of the process
  std::vector<double> rates;
};

Result benchSac(int threads, double secs, int repeats) {
  SacConfig cfg;
  cfg.obs_dim = 17;
  cfg.act_dim = 6;
  cfg.hidden = {256, 256};
  cfg.batch_size = 256;
  cfg.threads = threads;
  cfg.seed = 0;
  Sac sac(cfg);
  ReplayBuffer buf(100000, cfg.obs_dim, cfg.act_dim);
  std::mt19937_64 rng(7);
  std::normal_distribution<float> nd;
  std::uniform_real_distribution<float> ud(-1, 1);
  std::vector<float> o(17), a(6), o2(17);
  for (int i = 0; i < 100000; ++i) {
    for (auto& x : o) x = nd(rng);
    for (auto& x : o2) x = nd(rng);
    for (auto& x : a) x = ud(rng);
    buf.add(o.data(), a.data(), nd(rng), o2.data(), ud(rng) < -0.98f);
  }
  const auto w0 = Clock::now();
  while (seconds(w0, Clock::now()) < 1.0) sac.update(buf);
  Result res;
  std::vector<double> cpu_rates;
  for (int r = 0; r < repeats; ++r) {
    long k = 0;
    const auto t0 = Clock::now();
    const double c0 = processCpu();
    double dt = 0;
    do {
      sac.update(buf);
      ++k;
      dt = seconds(t0, Clock::now());
    } while (dt < secs);
    res.rates.push_back(k / dt);
    cpu_rates.push_back(k / (processCpu() - c0));
  }
  res.median = median(res.rates);
  res.median_cpu = median(cpu_rates);
  return res;
}

}  // namespace

int main(int argc, char** argv) {
  double secs = 1.5;
  int repeats = 5;
  std::vector<int> thread_list{1, 2};
  std::string isa_arg = "all";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_sac: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seconds") {
      secs = std::stod(next());
    } else if (a == "--repeats") {
      repeats = std::stoi(next());
    } else if (a == "--threads") {
      thread_list.clear();
      std::stringstream ss(next());
      std::string t;
      while (std::getline(ss, t, ',')) thread_list.push_back(std::stoi(t));
    } else if (a == "--isa") {
      isa_arg = next();
    } else if (a == "-h" || a == "--help") {
      std::printf(
          "usage: bench_sac [--seconds S] [--repeats R] [--threads 1,2] [--isa "
          "auto|avx2|avx512|all]\n");
      return 0;
    } else {
      std::fprintf(stderr, "bench_sac: unknown argument %s\n", a.c_str());
      return 2;
    }
  }

  // ISAs to measure: the default one first (reported as cpp_*), then the others for reference.
  std::vector<gemm::Isa> isas;
  const gemm::Isa def = gemm::active();
  if (isa_arg == "auto") {
    isas = {def};
  } else if (isa_arg == "avx2") {
    isas = {gemm::Isa::Avx2};
  } else if (isa_arg == "avx512") {
    isas = {gemm::Isa::Avx512};
  } else if (isa_arg == "all") {
    isas = {def};
    if (def != gemm::Isa::Avx2) isas.push_back(gemm::Isa::Avx2);
  } else {
    std::fprintf(stderr, "bench_sac: --isa must be auto, avx2, avx512 or all\n");
    return 2;
  }

  SacConfig probe;
  probe.obs_dim = 17;
  probe.act_dim = 6;
  const double flops = Sac(probe).flopsPerUpdate();
  std::printf("SAC update benchmark: obs 17, act 6, hidden 2x256, batch 256, %u hardware threads\n",
              std::thread::hardware_concurrency());
  std::printf("matrix-product work per update: %.3f GFLOP (2mnk summed over every product)\n",
              flops * 1e-9);
  const double load1 = loadAverage();
  std::printf("load average (1 min) at start: %.2f on %u hardware threads%s\n", load1,
              std::thread::hardware_concurrency(),
              load1 > 0.5 ? " -- the machine is busy, wall-clock rates are lowered" : "");
  std::printf("AVX-512 kernels available: %s; default ISA: %s\n",
              gemm::avx512Available() ? "yes" : "no", gemm::name(def).c_str());

  std::string json = "{\"bench\":\"sac\",\"gflop_per_update\":" + fmt(flops * 1e-9, 4) +
                     ",\"load_avg_1min\":" + fmt(load1);
  bool first_isa = true;
  for (gemm::Isa isa : isas) {
    gemm::setActive(isa);
    const std::string nm = gemm::name(isa);
    const double peak = gemmPeak(6);
    double roof = 0;
#ifdef TREWARD_HAVE_ROOF
    roof = isa == gemm::Isa::Avx512 ? roofAvx512(0.5) : roofAvx2(0.5);
#endif
    std::printf("[%s] GEMM peak (256x256x256, 1 thread): %.1f GFLOP/s; FMA roof %.1f GFLOP/s\n",
                nm.c_str(), peak, roof);
    const std::string pre = first_isa ? "cpp" : nm;
    if (first_isa) json += ",\"isa\":\"" + nm + "\"";
    json += ",\"" + pre + "_gemm_peak_gflops\":" + fmt(peak, 1);
    if (roof > 0) json += ",\"" + pre + "_fma_roof_gflops\":" + fmt(roof, 1);
    for (int t : thread_list) {
      const Result r = benchSac(t, secs, repeats);
      const double gflops = r.median * flops * 1e-9;
      const double pct = 100.0 * gflops / (peak * std::min(t, 2));
      std::string all;
      for (double x : r.rates) all += (all.empty() ? "" : ", ") + fmt(x, 1);
      std::printf(
          "[%s] %d thread(s): %.1f updates/s (median of %d: %s) = %.1f GFLOP/s = %.0f%% of %s%.0f "
          "GFLOP/s GEMM peak; %.1f updates per CPU second\n",
          nm.c_str(), t, r.median, repeats, all.c_str(), gflops, pct, t > 1 ? "2 x " : "", peak,
          r.median_cpu);
      json += ",\"" + pre + "_updates_per_s_" + std::to_string(t) + "t\":" + fmt(r.median);
      json += ",\"" + pre + "_pct_gemm_peak_" + std::to_string(t) + "t\":" + fmt(pct, 1);
      json += ",\"" + pre + "_updates_per_cpu_s_" + std::to_string(t) + "t\":" + fmt(r.median_cpu);
    }
    first_isa = false;
  }
  gemm::setActive(def);
  json += "}";
  std::printf("%s\n", json.c_str());
  return 0;
}
