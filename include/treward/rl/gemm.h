#pragma once
/// @file gemm.h
/// @brief Single-precision matrix products used by the rl layer, with run-time CPU dispatch.
///
/// All matrices are row-major with an explicit leading dimension (distance between the starts
/// of two rows). The default kernel is Eigen's GEMM compiled with the build's flags (AVX2/FMA).
/// When the CPU supports AVX-512 (F, DQ, BW, VL) a second copy of Eigen's GEMM compiled for
/// AVX-512 is used instead; it lives in its own namespace so it never mixes with the default
/// code. Both give results that differ only by rounding; within one process the choice is
/// fixed, so runs stay reproducible.
#include <cstdint>
#include <string>

namespace treward::rl::gemm {

/// Instruction set used by the float kernels.
enum class Isa { Avx2, Avx512 };

/// @brief The ISA currently used (chosen at the first call: AVX-512 when the CPU has it and
///        the environment variable TREWARD_RL_ISA is not "avx2").
Isa active();
/// @brief Name of the ISA ("avx2" or "avx512"). "avx2" also covers builds without AVX2.
std::string name(Isa isa);
/// @brief Whether the CPU and this build can run the AVX-512 kernels.
bool avx512Available();
/// @brief Force an ISA (benchmarks and tests).
/// @throw std::runtime_error when AVX-512 is requested but not available.
void setActive(Isa isa);

/// Arithmetic of the float products: fp32 throughout, or bf16 operands (rounded to nearest even
/// from the fp32 inputs at every product) with fp32 accumulation and output. Auto is a
/// configuration's value only (SacConfig::resolvedPrecision(): Bf16 where bf16Available(), else
/// Fp32); no product runs at it.
enum class Precision { Fp32, Bf16, Auto };

/// @brief Whether bf16 products can run: this build has oneDNN (Debian's libdnnl) and the CPU
///        has AVX512-BF16.
bool bf16Available();
/// @brief The precision of the calling thread's float products (each thread starts at Fp32).
Precision threadPrecision();
/// @brief Set the calling thread's precision (LanePair tasks take the poster's).
/// @throw std::runtime_error for Bf16 when bf16Available() is false; std::invalid_argument for
///        Auto (resolve it first).
void setThreadPrecision(Precision p);
/// @brief Sets the calling thread's precision for its lifetime, then restores the previous one.
class PrecisionScope {
 public:
  explicit PrecisionScope(Precision p) : previous_(threadPrecision()) { setThreadPrecision(p); }
  ~PrecisionScope() { setThreadPrecision(previous_); }
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;

 private:
  Precision previous_;
};

/// @brief C (m x n) = op(A) * op(B) (+ C when @p accumulate).
///
/// In the thread's Bf16 precision the product runs in bf16 through oneDNN, except a product
/// with n = 1 (the critic's head, where the fp32 kernel is faster; bench/README.md).
///
/// op(A) is m x k: A is stored m x k (lda >= k) or, when @p trans_a, k x m (lda >= m) and
/// used transposed. Likewise op(B) is k x n: stored k x n (ldb >= n) or, when @p trans_b,
/// n x k (ldb >= k). C must not overlap A or B.
void matmul(int m, int n, int k, const float* a, int lda, bool trans_a, const float* b, int ldb,
            bool trans_b, float* c, int ldc, bool accumulate);

/// @brief Same contract, double precision (always Eigen with the build's flags; used by the
///        double-precision reference path in tests).
void matmul(int m, int n, int k, const double* a, int lda, bool trans_a, const double* b, int ldb,
            bool trans_b, double* c, int ldc, bool accumulate);

namespace detail {
/// Eigen kernel compiled for AVX-512 (defined in gemm_avx512.cpp; only call when available).
void matmulAvx512(int m, int n, int k, const float* a, int lda, bool trans_a, const float* b,
                  int ldb, bool trans_b, float* c, int ldc, bool accumulate);
/// True when gemm_avx512.cpp was compiled with the AVX-512 kernel (x86-64 GCC/Clang).
bool avx512Compiled();
/// bf16 product through oneDNN (gemm_bf16.cpp; only call when bf16Available()).
void matmulBf16(int m, int n, int k, const float* a, int lda, bool trans_a, const float* b, int ldb,
                bool trans_b, float* c, int ldc, bool accumulate);
/// True when gemm_bf16.cpp was compiled with oneDNN.
bool bf16Compiled();
/// rows x cols of @p x (row stride @p ld) rounded to bf16 (nearest even) into @p y, compact
/// (row stride cols): the rounding of matmulBf16's operands (only call when bf16Available()).
void roundToBf16(const float* x, int rows, int cols, int ld, std::uint16_t* y);
/// True when the CPU has AVX512-BF16 (and AVX-512 F/BW for the rounding).
bool cpuHasBf16();
}  // namespace detail

}  // namespace treward::rl::gemm
