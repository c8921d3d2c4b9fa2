#include "treward/rl/mlp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "treward/core/random.h"
#include "treward/rl/gemm.h"

namespace treward::rl {

MlpShape::MlpShape(std::vector<int> sizes) : sizes_(std::move(sizes)) {
  if (sizes_.size() < 2)
    throw std::invalid_argument("MlpShape: need at least input and output sizes, got " +
                                std::to_string(sizes_.size()));
  for (std::size_t i = 0; i < sizes_.size(); ++i)
    if (sizes_[i] < 1)
      throw std::invalid_argument("MlpShape: size[" + std::to_string(i) +
                                  "] = " + std::to_string(sizes_[i]) + " must be >= 1");
  std::size_t off = 0;
  for (int l = 0; l < layers(); ++l) {
    w_off_.push_back(off);
    off += static_cast<std::size_t>(in(l)) * static_cast<std::size_t>(out(l));
    b_off_.push_back(off);
    off += static_cast<std::size_t>(out(l));
  }
  total_ = off;
}

template <class S>
void MlpShape::initParams(S* params, std::mt19937_64& rng) const {
  for (int l = 0; l < layers(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(in(l)));
    for (std::size_t i = weightOffset(l); i < layerEnd(l); ++i)
      params[i] = static_cast<S>(core::uniformReal(rng, -bound, bound));
  }
}

template <class S>
void MlpActivations<S>::resize(const MlpShape& shape, int rows) {
  act.resize(static_cast<std::size_t>(shape.layers()));
  for (int l = 0; l < shape.layers(); ++l)
    if (act[l].rows() != rows || act[l].cols() != shape.out(l)) act[l].resize(rows, shape.out(l));
}

template <class S>
void MlpBackwardScratch<S>::resize(const MlpShape& shape, int rows) {
  grad.resize(static_cast<std::size_t>(shape.layers()));
  for (int l = 0; l < shape.layers(); ++l)
    if (grad[l].rows() != rows || grad[l].cols() != shape.out(l))
      grad[l].resize(rows, shape.out(l));
}

template <class S>
void denseForward(int rows, int in, int out, const S* x, int ldx, const S* w, const S* b, S* y,
                  int ldy, bool relu) {
  // Y starts as the broadcast bias and the GEMM accumulates into it (Eigen's "Y = X W" would
  // zero Y first anyway), then one pass applies the ReLU.
  RowBlock<S> Y(y, rows, out, Eigen::OuterStride<>(ldy));
  const Eigen::Map<const Eigen::Matrix<S, 1, Eigen::Dynamic>> bias(b, out);
  Y.rowwise() = bias;
  gemm::matmul(rows, out, in, x, ldx, false, w, out, false, y, ldy, true);
  if (relu) Y = Y.cwiseMax(S(0));
}

template <class S>
void denseBackwardParams(int rows, int in, int out, const S* x, int ldx, const S* dy, int lddy,
                         S* dw, S* db) {
  gemm::matmul(in, out, rows, x, ldx, true, dy, lddy, false, dw, out, false);
  // Column sums in plain row order: Eigen's reductions pick scalar or packet paths from the
  // run-time address of the destination, which would make the result depend on where the
  // gradient vector happens to be allocated (and break bit-exact checkpoint reloads).
  std::fill(db, db + out, S(0));
  for (int r = 0; r < rows; ++r) {
    const S* row = dy + static_cast<std::ptrdiff_t>(r) * lddy;
    for (int j = 0; j < out; ++j) db[j] += row[j];
  }
}

template <class S>
void denseBackwardInput(int rows, int in, int out, const S* dy, int lddy, const S* w, int col0,
                        int ncols, S* dx, int lddx) {
  // dX[:, col0:col0+n] = dY (rows x out) * W[col0:col0+n, :]^T, W row-major (in x out).
  gemm::matmul(rows, ncols, out, dy, lddy, false, w + static_cast<std::ptrdiff_t>(col0) * out, out,
               true, dx, lddx, false);
}

template <class S>
void reluBackward(int rows, int cols, const S* a, int lda, S* g, int ldg) {
  const ConstRowBlock<S> A(a, rows, cols, Eigen::OuterStride<>(lda));
  RowBlock<S> G(g, rows, cols, Eigen::OuterStride<>(ldg));
  G = (A.array() > S(0)).select(G, S(0));
}

template <class S>
void mlpForward(const MlpShape& shape, const S* params, int rows, const S* x, int ldx,
                MlpActivations<S>& acts) {
  acts.resize(shape, rows);
  const S* in = x;
  int ld = ldx;
  for (int l = 0; l < shape.layers(); ++l) {
    const bool hidden = l + 1 < shape.layers();
    denseForward(rows, shape.in(l), shape.out(l), in, ld, params + shape.weightOffset(l),
                 params + shape.biasOffset(l), acts.act[l].data(), shape.out(l), hidden);
    in = acts.act[l].data();
    ld = shape.out(l);
  }
}

template <class S>
void mlpBackward(const MlpShape& shape, const S* params, int rows, const S* x, int ldx,
                 const MlpActivations<S>& acts, const S* dout, int lddout,
                 MlpBackwardScratch<S>& scratch, S* grad, S* dx, int lddx, int dx_col0,
                 int dx_ncols) {
  if (acts.rows() != rows)
    throw std::invalid_argument("mlpBackward: activations hold " + std::to_string(acts.rows()) +
                                " rows, expected " + std::to_string(rows));
  scratch.resize(shape, rows);
  const S* dz = dout;  // dLoss/d(pre-activation) of the current layer
  int lddz = lddout;
  for (int l = shape.layers() - 1; l >= 0; --l) {
    const S* layer_in = l > 0 ? acts.act[l - 1].data() : x;
    const int ld_in = l > 0 ? shape.in(l) : ldx;
    if (grad != nullptr)
      denseBackwardParams(rows, shape.in(l), shape.out(l), layer_in, ld_in, dz, lddz,
                          grad + shape.weightOffset(l), grad + shape.biasOffset(l));
    const S* w = params + shape.weightOffset(l);
    if (l > 0) {
      S* g = scratch.grad[l - 1].data();
      denseBackwardInput(rows, shape.in(l), shape.out(l), dz, lddz, w, 0, shape.in(l), g,
                         shape.in(l));
      reluBackward(rows, shape.in(l), acts.act[l - 1].data(), shape.in(l), g, shape.in(l));
      dz = g;
      lddz = shape.in(l);
    } else if (dx != nullptr && dx_ncols > 0) {
      denseBackwardInput(rows, shape.in(0), shape.out(0), dz, lddz, w, dx_col0, dx_ncols, dx, lddx);
    }
  }
}

#define TREWARD_MLP_INSTANTIATE(S)                                                                \
  template void MlpShape::initParams<S>(S*, std::mt19937_64&) const;                              \
  template struct MlpActivations<S>;                                                              \
  template struct MlpBackwardScratch<S>;                                                          \
  template void denseForward<S>(int, int, int, const S*, int, const S*, const S*, S*, int, bool); \
  template void denseBackwardParams<S>(int, int, int, const S*, int, const S*, int, S*, S*);      \
  template void denseBackwardInput<S>(int, int, int, const S*, int, const S*, int, int, S*, int); \
  template void reluBackward<S>(int, int, const S*, int, S*, int);                                \
  template void mlpForward<S>(const MlpShape&, const S*, int, const S*, int, MlpActivations<S>&); \
  template void mlpBackward<S>(const MlpShape&, const S*, int, const S*, int,                     \
                               const MlpActivations<S>&, const S*, int, MlpBackwardScratch<S>&,   \
                               S*, S*, int, int, int);
TREWARD_MLP_INSTANTIATE(float)
TREWARD_MLP_INSTANTIATE(double)
#undef TREWARD_MLP_INSTANTIATE

}  // namespace treward::rl
