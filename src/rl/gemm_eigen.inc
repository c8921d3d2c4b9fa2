// Shared body of the Eigen matrix-product kernel. Included by gemm.cpp (build flags) and by
// gemm_avx512.cpp (AVX-512 target, Eigen renamed) inside an anonymous namespace, so that each
// copy has internal linkage. Not a public header.

template <class S>
void matmulEigen(int m, int n, int k, const S* a, int lda, bool trans_a, const S* b, int ldb,
                 bool trans_b, S* c, int ldc, bool accumulate) {
  using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using CMap = Eigen::Map<const Mat, Eigen::Unaligned, Eigen::OuterStride<>>;
  using MMap = Eigen::Map<Mat, Eigen::Unaligned, Eigen::OuterStride<>>;
  MMap C(c, m, n, Eigen::OuterStride<>(ldc));
  if (m == 0 || n == 0) return;
  if (k == 0) {
    if (!accumulate) C.setZero();
    return;
  }
  if (k == 1) {  // outer product: Eigen would run its full GEMM machinery for one rank
    for (int i = 0; i < m; ++i) {
      const S ai = a[static_cast<std::ptrdiff_t>(i) * (trans_a ? 1 : lda)];
      S* ci = c + static_cast<std::ptrdiff_t>(i) * ldc;
      if (accumulate) {
        for (int j = 0; j < n; ++j)
          ci[j] += ai * b[static_cast<std::ptrdiff_t>(j) * (trans_b ? ldb : 1)];
      } else {
        for (int j = 0; j < n; ++j)
          ci[j] = ai * b[static_cast<std::ptrdiff_t>(j) * (trans_b ? ldb : 1)];
      }
    }
    return;
  }
  const CMap A(a, trans_a ? k : m, trans_a ? m : k, Eigen::OuterStride<>(lda));
  const CMap B(b, trans_b ? n : k, trans_b ? k : n, Eigen::OuterStride<>(ldb));
  if (!accumulate) C.setZero();
  if (!trans_a && !trans_b) {
    C.noalias() += A * B;
  } else if (trans_a && !trans_b) {
    C.noalias() += A.transpose() * B;
  } else if (!trans_a && trans_b) {
    C.noalias() += A * B.transpose();
  } else {
    C.noalias() += A.transpose() * B.transpose();
  }
}
