#pragma once
/// @file mlp.h
/// @brief Multi-layer perceptron (ReLU hidden layers, linear output) with a hand-written
///        backward pass, on flat parameter vectors.
///
/// Layout: activations are row-major (one sample per row), so a layer is one GEMM
/// Y = X W + b with W stored row-major as (in x out). All parameters of a network live in one
/// contiguous vector [W1, b1, W2, b2, ...], so that Adam and Polyak averaging are single loops.
/// Every function is templated on the scalar (float for training, double for the gradient
/// checks in the tests) and explicitly instantiated for both.
#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace treward::rl {

/// Row-major dynamic matrix of scalar S.
template <class S>
using RowMat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// Column vector of scalar S.
template <class S>
using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;
/// Read-only row-major block with an outer stride (e.g. some columns of a wider matrix).
template <class S>
using ConstRowBlock = Eigen::Map<const RowMat<S>, Eigen::Unaligned, Eigen::OuterStride<>>;
/// Writable row-major block with an outer stride.
template <class S>
using RowBlock = Eigen::Map<RowMat<S>, Eigen::Unaligned, Eigen::OuterStride<>>;

/// @brief Shape of an MLP: sizes = {in, hidden..., out}; ReLU after every layer but the last.
class MlpShape {
 public:
  MlpShape() = default;
  /// @throw std::invalid_argument if fewer than two sizes or a size is < 1.
  explicit MlpShape(std::vector<int> sizes);

  int layers() const { return static_cast<int>(sizes_.size()) - 1; }
  int inputDim() const { return sizes_.front(); }
  int outputDim() const { return sizes_.back(); }
  /// Input width of layer l (0-based).
  int in(int l) const { return sizes_[l]; }
  /// Output width of layer l (0-based).
  int out(int l) const { return sizes_[l + 1]; }
  const std::vector<int>& sizes() const { return sizes_; }
  /// Total number of parameters.
  std::size_t paramCount() const { return total_; }
  /// Offset of W_l (in x out, row-major) in the flat vector.
  std::size_t weightOffset(int l) const { return w_off_[l]; }
  /// Offset of b_l (out values) in the flat vector.
  std::size_t biasOffset(int l) const { return b_off_[l]; }
  /// Offset one past the last parameter of layer l.
  std::size_t layerEnd(int l) const { return b_off_[l] + static_cast<std::size_t>(out(l)); }

  /// @brief PyTorch nn.Linear default initialisation: W and b uniform in +-1/sqrt(in).
  template <class S>
  void initParams(S* params, std::mt19937_64& rng) const;

 private:
  std::vector<int> sizes_;
  std::vector<std::size_t> w_off_, b_off_;
  std::size_t total_ = 0;
};

/// @brief Activations kept by the forward pass: act[l] = output of layer l (after ReLU for
///        hidden layers); act.back() is the network output.
template <class S>
struct MlpActivations {
  std::vector<RowMat<S>> act;
  /// Resize for @p rows samples (allocates only when the shape changes).
  void resize(const MlpShape& shape, int rows);
  int rows() const { return act.empty() ? 0 : static_cast<int>(act.front().rows()); }
};

/// @brief Scratch for the backward pass (gradients w.r.t. each layer's output).
template <class S>
struct MlpBackwardScratch {
  std::vector<RowMat<S>> grad;  ///< grad[l]: dLoss/d(pre-activation of layer l)
  void resize(const MlpShape& shape, int rows);
};

/// @name Layer primitives (S = float goes through gemm::matmul, S = double through Eigen)
///@{
/// Y = X W + b, then ReLU in place when @p relu. X: rows x in (stride ldx). Y: rows x out.
template <class S>
void denseForward(int rows, int in, int out, const S* x, int ldx, const S* w, const S* b, S* y,
                  int ldy, bool relu);
/// dW = X^T dY (in x out), db = column sums of dY.
template <class S>
void denseBackwardParams(int rows, int in, int out, const S* x, int ldx, const S* dy, int lddy,
                         S* dw, S* db);
/// dX = dY W^T (rows x in), where only input columns [col0, col0 + ncols) are computed.
template <class S>
void denseBackwardInput(int rows, int in, int out, const S* dy, int lddy, const S* w, int col0,
                        int ncols, S* dx, int lddx);
/// g *= (a > 0) element-wise (ReLU derivative from the post-activation value).
template <class S>
void reluBackward(int rows, int cols, const S* a, int lda, S* g, int ldg);
///@}

/// @brief Full forward pass. X: rows x inputDim (stride ldx).
template <class S>
void mlpForward(const MlpShape& shape, const S* params, int rows, const S* x, int ldx,
                MlpActivations<S>& acts);

/// @brief Full backward pass from dOut = dLoss/dOutput (rows x outputDim).
/// @param grad      dLoss/dparams, written (not accumulated); may be null (no weight grads).
/// @param dx        dLoss/dX for input columns [dx_col0, dx_col0 + dx_ncols), written; may be
///                  null. Row stride lddx.
template <class S>
void mlpBackward(const MlpShape& shape, const S* params, int rows, const S* x, int ldx,
                 const MlpActivations<S>& acts, const S* dout, int lddout,
                 MlpBackwardScratch<S>& scratch, S* grad, S* dx = nullptr, int lddx = 0,
                 int dx_col0 = 0, int dx_ncols = 0);

}  // namespace treward::rl
