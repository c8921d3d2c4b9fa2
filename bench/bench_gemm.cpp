// bench_gemm: the matrix products of a SAC update (batch 256, widths 17-35 / 256 / 1-16) through
// treward's fp32 kernel (rl::gemm, Eigen compiled for the CPU's ISA) and through oneDNN's matmul
// (Debian's libdnnl) in fp32 and in bf16 (bf16 operands, fp32 accumulation and output), with the
// register-only FMA and bf16 dot-product roofs of one core.
//
//   bench_gemm [--seconds S]
//
// Single thread (OMP_NUM_THREADS is set to 1 for oneDNN). The bf16 figures are given twice: with
// the operands already in bf16, and with both operands rounded from fp32 before every product
// (sac.precision: bf16's rounding, gemm::detail::roundToBf16). Built where oneDNN is installed
// (scripts/setup installs libdnnl-dev). The last line printed is one JSON object
// (bench/README.md).
#include <dnnl.hpp>
#include <immintrin.h>
#include <omp.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "bench_util.h"
#include "treward/rl/gemm.h"

using namespace treward::bench;  // NOLINT: a benchmark's main
namespace gemm = treward::rl::gemm;

namespace {

// Register-only roofs of one core: a burst is 100000 rounds of 12 independent chains of one
// instruction; the value returned depends on every chain (so none is optimised away).
constexpr int kRounds = 100000;

__attribute__((target("avx512f"))) float fmaBurst() {
  __m512 acc[12];
  for (int i = 0; i < 12; ++i) acc[i] = _mm512_set1_ps(1.0f + 1e-7f * i);
  const __m512 b = _mm512_set1_ps(0.9999999f), c = _mm512_set1_ps(1e-7f);
  for (int r = 0; r < kRounds; ++r)
    for (int i = 0; i < 12; ++i) acc[i] = _mm512_fmadd_ps(acc[i], b, c);
  for (int i = 1; i < 12; ++i) acc[0] = _mm512_add_ps(acc[0], acc[i]);
  float lanes[16];  // (not _mm512_reduce_add_ps: GCC 12 warns inside it)
  _mm512_storeu_ps(lanes, acc[0]);
  return lanes[0] + lanes[15];
}

__attribute__((target("avx512f,avx512bf16"))) float bf16Burst() {
  __m512 acc[12];
  for (int i = 0; i < 12; ++i) acc[i] = _mm512_set1_ps(1e-7f * i);
  const __m512bh a = _mm512_cvtne2ps_pbh(_mm512_set1_ps(1e-3f), _mm512_set1_ps(1e-3f));
  for (int r = 0; r < kRounds; ++r)
    for (int i = 0; i < 12; ++i) acc[i] = _mm512_dpbf16_ps(acc[i], a, a);
  for (int i = 1; i < 12; ++i) acc[0] = _mm512_add_ps(acc[0], acc[i]);
  float lanes[16];
  _mm512_storeu_ps(lanes, acc[0]);
  return lanes[0] + lanes[15];
}

// GFLOP/s of bursts of @p flop_per_burst, run for @p secs of thread CPU time
double roof(float (*burst)(), double flop_per_burst, double secs) {
  long bursts = 0;
  volatile float sink = 0;
  const double t0 = threadCpu();
  double dt = 0;
  do {
    sink = sink + burst();
    ++bursts;
    dt = threadCpu() - t0;
  } while (dt < secs);
  return flop_per_burst * bursts / dt * 1e-9;
}
// 16 lanes x (multiply + add); vdpbf16ps: 32 bf16 pairs, a multiply and an add each
double fmaRoof(double secs) { return roof(fmaBurst, 12.0 * kRounds * 16 * 2, secs); }
double bf16Roof(double secs) { return roof(bf16Burst, 12.0 * kRounds * 32 * 2, secs); }

struct Shape {
  const char* what;
  int m, n, k;
  bool trans_a, trans_b;
};

// GFLOP/s of fn() doing 2mnk FLOP; best of 3 timings of `secs` (thread CPU time)
template <class F>
double rate(double flop, double secs, F&& fn) {
  for (int i = 0; i < 20; ++i) fn();
  double best = 0;
  for (int r = 0; r < 3; ++r) {
    long reps = 0;
    const double t0 = threadCpu();
    double dt = 0;
    do {
      for (int i = 0; i < 20; ++i) fn();
      reps += 20;
      dt = threadCpu() - t0;
    } while (dt < secs);
    best = std::max(best, flop * reps / dt * 1e-9);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  double secs = 0.3;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--seconds") secs = std::stod(argv[++i]);
  omp_set_num_threads(1);
  const bool bf16 = gemm::bf16Available();
  using dnnl::memory;
  dnnl::engine eng(dnnl::engine::kind::cpu, 0);
  dnnl::stream strm(eng);
  // the products of a HalfCheetah SAC update (obs 17, act 6, 2x256, batch 256): forward Y = X W,
  // weight gradient dW = X^T dY, input gradient dX = dY W^T (Ant: obs 27, act 8 -> 35 wide)
  const std::vector<Shape> shapes = {
      {"256^3 (reference)", 256, 256, 256, false, false},
      {"critic in: 256x23 . 23x256", 256, 256, 23, false, false},
      {"Ant critic in: 256x35 . 35x256", 256, 256, 35, false, false},
      {"hidden: 256x256 . 256x256", 256, 256, 256, false, false},
      {"actor head: 256x256 . 256x12", 256, 12, 256, false, false},
      {"critic head: 256x256 . 256x1", 256, 1, 256, false, false},
      {"dW hidden: (256x256)^T . 256x256", 256, 256, 256, true, false},
      {"dW in: (256x23)^T . 256x256", 23, 256, 256, true, false},
      {"dX hidden: 256x256 . (256x256)^T", 256, 256, 256, false, true},
  };
  const double peak_fma = fmaRoof(0.3), peak_bf16 = bf16 ? bf16Roof(0.3) : 0;
  // vdpbf16ps does twice the multiply-adds of an fp32 FMA per instruction: the bf16 peak is twice
  // the FMA roof (the dot-product loop, latency-bound with 12 chains, is shown beside it)
  std::printf("bench_gemm: 1 thread; treward kernel %s; FMA roof %.1f GFLOP/s; bf16 peak %s\n",
              gemm::name(gemm::active()).c_str(), peak_fma,
              bf16 ? (std::to_string(static_cast<int>(2 * peak_fma)) + " GFLOP/s (2 x FMA roof; dot-product loop " +
                      std::to_string(static_cast<int>(peak_bf16)) + ")").c_str()
                   : "(no AVX512-BF16)");
  std::string json = "{\"bench\":\"gemm\",\"isa\":\"" + gemm::name(gemm::active()) + "\",\"fma_roof_gflops\":" +
                     std::to_string(peak_fma) + ",\"bf16_peak_gflops\":" + std::to_string(bf16 ? 2 * peak_fma : 0) +
                     ",\"bf16_dot_loop_gflops\":" + std::to_string(peak_bf16);
  std::printf("%-36s %10s %10s %10s %12s\n", "product (m x k . k x n)", "treward", "dnnl f32", "dnnl bf16",
              "bf16+round");
  int idx = 0;
  for (const Shape& s : shapes) {
    const int m = s.m, n = s.n, k = s.k;
    const int ra = s.trans_a ? k : m, ca = s.trans_a ? m : k;  // A as stored
    const int rb = s.trans_b ? n : k, cb = s.trans_b ? k : n;
    std::vector<float> a(static_cast<std::size_t>(ra) * ca), b(static_cast<std::size_t>(rb) * cb), c(m * n);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    for (auto& x : a) x = u(rng);
    for (auto& x : b) x = u(rng);
    const double flop = 2.0 * m * n * k;
    const double ours = rate(flop, secs, [&] {
      gemm::matmul(m, n, k, a.data(), ca, s.trans_a, b.data(), cb, s.trans_b, c.data(), n, false);
    });
    // oneDNN: the same layouts through strides
    const memory::dims as = s.trans_a ? memory::dims{1, ca} : memory::dims{ca, 1};
    const memory::dims bs = s.trans_b ? memory::dims{1, cb} : memory::dims{cb, 1};
    double df32 = 0, dbf16 = 0, dbf16r = 0;
    {
      memory::desc amd({m, k}, memory::data_type::f32, as), bmd({k, n}, memory::data_type::f32, bs),
          cmd({m, n}, memory::data_type::f32, memory::dims{n, 1});
      dnnl::matmul mm(dnnl::matmul::primitive_desc(dnnl::matmul::desc(amd, bmd, cmd), eng));
      memory A(amd, eng, a.data()), B(bmd, eng, b.data()), C(cmd, eng, c.data());
      std::unordered_map<int, memory> args{{DNNL_ARG_SRC, A}, {DNNL_ARG_WEIGHTS, B}, {DNNL_ARG_DST, C}};
      df32 = rate(flop, secs, [&] { mm.execute(strm, args); });
    }
    if (bf16) {
      std::vector<uint16_t> a16(a.size()), b16(b.size());
      gemm::detail::roundToBf16(a.data(), ra, ca, ca, a16.data());  // the rounding of sac.precision: bf16
      gemm::detail::roundToBf16(b.data(), rb, cb, cb, b16.data());
      memory::desc amd({m, k}, memory::data_type::bf16, as), bmd({k, n}, memory::data_type::bf16, bs),
          cmd({m, n}, memory::data_type::f32, memory::dims{n, 1});
      dnnl::matmul mm(dnnl::matmul::primitive_desc(dnnl::matmul::desc(amd, bmd, cmd), eng));
      memory A(amd, eng, a16.data()), B(bmd, eng, b16.data()), C(cmd, eng, c.data());
      std::unordered_map<int, memory> args{{DNNL_ARG_SRC, A}, {DNNL_ARG_WEIGHTS, B}, {DNNL_ARG_DST, C}};
      dbf16 = rate(flop, secs, [&] { mm.execute(strm, args); });
      dbf16r = rate(flop, secs, [&] {
        gemm::detail::roundToBf16(a.data(), ra, ca, ca, a16.data());
        gemm::detail::roundToBf16(b.data(), rb, cb, cb, b16.data());
        mm.execute(strm, args);
      });
    }
    std::printf("%-36s %10.1f %10.1f %10.1f %12.1f\n", s.what, ours, df32, dbf16, dbf16r);
    const std::string key = "p" + std::to_string(idx++);
    json += ",\"" + key + "\":\"" + s.what + "\",\"" + key + "_treward\":" + std::to_string(ours) + ",\"" + key +
            "_dnnl_f32\":" + std::to_string(df32) + ",\"" + key + "_dnnl_bf16\":" + std::to_string(dbf16) + ",\"" +
            key + "_dnnl_bf16_round\":" + std::to_string(dbf16r);
  }
  std::printf("(GFLOP/s, best of 3 x %.1f s of thread CPU time)\n", secs);
  std::printf("%s}\n", json.c_str());
  return 0;
}
