#include "treward/rl/gemm.h"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>

// Eigen's GEMM takes its packing buffers from the heap when they exceed
// EIGEN_STACK_ALLOCATION_LIMIT (128 KiB by default). At 256x256x256 they do, and glibc then
// grows and trims the heap around every product (three brk calls and ~130 page faults per
// call): the product ran at 34 instead of 180 GFLOP/s. The network sizes of this layer need at
// most ~1 MiB of packing space, so these products use the stack instead.
#define EIGEN_STACK_ALLOCATION_LIMIT (4 * 1024 * 1024)
#include <Eigen/Core>

namespace treward::rl::gemm {

namespace {
#include "gemm_eigen.inc"

bool cpuHasAvx512() {
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

// -1 = not chosen yet, otherwise static_cast<int>(Isa).
std::atomic<int> g_isa{-1};

Isa choose() {
  const char* env = std::getenv("TREWARD_RL_ISA");
  const bool want_avx2 = env != nullptr && std::string(env) == "avx2";
  return (!want_avx2 && avx512Available()) ? Isa::Avx512 : Isa::Avx2;
}
}  // namespace

bool avx512Available() {
  static const bool ok = detail::avx512Compiled() && cpuHasAvx512();
  return ok;
}

Isa active() {
  int v = g_isa.load(std::memory_order_relaxed);
  if (v < 0) {
    int expected = -1;
    g_isa.compare_exchange_strong(expected, static_cast<int>(choose()));
    v = g_isa.load();
  }
  return static_cast<Isa>(v);
}

std::string name(Isa isa) { return isa == Isa::Avx512 ? "avx512" : "avx2"; }

void setActive(Isa isa) {
  if (isa == Isa::Avx512 && !avx512Available())
    throw std::runtime_error(
        "gemm::setActive: AVX-512 kernels are not available on this CPU/build");
  g_isa.store(static_cast<int>(isa));
}

namespace {
thread_local Precision t_precision = Precision::Fp32;
}  // namespace

bool bf16Available() {
  static const bool ok = detail::bf16Compiled() && detail::cpuHasBf16();
  return ok;
}

Precision threadPrecision() { return t_precision; }

void setThreadPrecision(Precision p) {
  if (p == Precision::Auto)
    throw std::invalid_argument("gemm::setThreadPrecision: Auto is a configuration value; resolve it first "
                                "(SacConfig::resolvedPrecision())");
  if (p == Precision::Bf16 && !bf16Available())
    throw std::runtime_error(std::string("bf16 products need ") +
                             (detail::bf16Compiled() ? "a CPU with AVX512-BF16 (this one has none)"
                                                     : "a build with oneDNN (Debian's libdnnl-dev; ./scripts/setup "
                                                       "installs it)") +
                             "; use fp32");
  t_precision = p;
}

void matmul(int m, int n, int k, const float* a, int lda, bool trans_a, const float* b, int ldb,
            bool trans_b, float* c, int ldc, bool accumulate) {
  if (t_precision == Precision::Bf16 && n > 1) {
    detail::matmulBf16(m, n, k, a, lda, trans_a, b, ldb, trans_b, c, ldc, accumulate);
  } else if (active() == Isa::Avx512) {
    detail::matmulAvx512(m, n, k, a, lda, trans_a, b, ldb, trans_b, c, ldc, accumulate);
  } else {
    matmulEigen<float>(m, n, k, a, lda, trans_a, b, ldb, trans_b, c, ldc, accumulate);
  }
}

void matmul(int m, int n, int k, const double* a, int lda, bool trans_a, const double* b, int ldb,
            bool trans_b, double* c, int ldc, bool accumulate) {
  matmulEigen<double>(m, n, k, a, lda, trans_a, b, ldb, trans_b, c, ldc, accumulate);
}

}  // namespace treward::rl::gemm
