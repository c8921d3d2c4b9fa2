// AVX-512 copy of Eigen's single-precision GEMM, selected at run time by gemm.cpp.
//
// The build compiles everything for AVX2 (portable binaries), yet Eigen's AVX-512 kernels are
// about 1.8x faster on CPUs that have them (OpenBLAS, the PyTorch baseline, dispatches the same
// way). This file therefore compiles Eigen for AVX-512 with a target pragma. To keep that code
// from ever mixing with the AVX2 code of the rest of the program:
//  * every standard header Eigen needs is included BEFORE the pragma, so inline standard-library
//    functions keep the default target;
//  * Eigen's namespace is renamed (treward_eigen512), so none of its template instantiations can
//    be merged by the linker with the AVX2 ones (different mangled names);
//  * the only external symbols are detail::matmulAvx512 / avx512Compiled, called through the
//    CPU check in gemm.cpp.
// GCC does not define __AVX512F__ & co. for a target pragma, so they are defined by hand for
// Eigen's feature detection and undefined again at the end.
#include "treward/rl/gemm.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iosfwd>
#include <istream>
#include <limits>
#include <new>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__AVX512F__)
#define TREWARD_GEMM_AVX512 1
#endif

#ifdef TREWARD_GEMM_AVX512
#include <immintrin.h>
// GCC 12 warns inside its own AVX-512 headers (_mm512_undefined_*), a known false positive.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512bw,avx512vl,avx2,fma,f16c")
#define __AVX512F__ 1
#define __AVX512DQ__ 1
#define __AVX512BW__ 1
#define __AVX512VL__ 1
#define Eigen treward_eigen512
// Eigen's GEMM takes its packing buffers from the heap when they exceed
// EIGEN_STACK_ALLOCATION_LIMIT (128 KiB by default). At 256x256x256 they do, and glibc then
// grows and trims the heap around every product (three brk calls and ~130 page faults per
// call): the product ran at 34 instead of 180 GFLOP/s. The network sizes of this layer need at
// most ~1 MiB of packing space, so these products use the stack instead.
#define EIGEN_STACK_ALLOCATION_LIMIT (4 * 1024 * 1024)
#include <Eigen/Core>
#if !defined(EIGEN_VECTORIZE_AVX512)
#error "Eigen did not enable its AVX-512 path"
#endif

namespace treward::rl::gemm {
namespace {
#include "gemm_eigen.inc"
}  // namespace

void detail::matmulAvx512(int m, int n, int k, const float* a, int lda, bool trans_a,
                          const float* b, int ldb, bool trans_b, float* c, int ldc,
                          bool accumulate) {
  matmulEigen<float>(m, n, k, a, lda, trans_a, b, ldb, trans_b, c, ldc, accumulate);
}
bool detail::avx512Compiled() { return true; }
}  // namespace treward::rl::gemm

#undef Eigen
#undef __AVX512F__
#undef __AVX512DQ__
#undef __AVX512BW__
#undef __AVX512VL__
#pragma GCC pop_options

#else  // no separate AVX-512 kernel (other compiler/arch, or the build already targets AVX-512)

namespace treward::rl::gemm {
void detail::matmulAvx512(int m, int n, int k, const float* a, int lda, bool trans_a,
                          const float* b, int ldb, bool trans_b, float* c, int ldc,
                          bool accumulate) {
  throw std::runtime_error("AVX-512 GEMM kernel not compiled in this build");
}
bool detail::avx512Compiled() { return false; }
}  // namespace treward::rl::gemm
#endif
