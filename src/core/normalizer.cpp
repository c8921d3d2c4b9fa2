#include "treward/core/normalizer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace treward::core {

NormalizerKind parseNormalizerKind(const std::string& name) {
  std::string n;
  for (char c : name) n.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (n == "zscore" || n == "z-score" || n == "standard") return NormalizerKind::ZScore;
  if (n == "minmax" || n == "min-max") return NormalizerKind::MinMax;
  throw std::invalid_argument("unknown normalizer '" + name + "' (use zscore or minmax)");
}

std::string toString(NormalizerKind kind) {
  return kind == NormalizerKind::ZScore ? "zscore" : "minmax";
}

Normalizer::Normalizer(Eigen::VectorXd offset, Eigen::VectorXd scale)
    : offset_(std::move(offset)), scale_(std::move(scale)) {
  if (offset_.size() != scale_.size())
    throw std::invalid_argument("normalizer: offset has " + std::to_string(offset_.size()) +
                                " values but scale has " + std::to_string(scale_.size()));
  for (int i = 0; i < offset_.size(); ++i) {
    if (!std::isfinite(offset_[i]))
      throw std::invalid_argument("normalizer: offset[" + std::to_string(i) + "] is not finite");
    if (!std::isfinite(scale_[i]) || scale_[i] <= 0.0)
      throw std::invalid_argument("normalizer: scale[" + std::to_string(i) +
                                  "] must be finite and > 0");
  }
  inv_scale_ = scale_.cwiseInverse();
}

Normalizer Normalizer::identity(int dim) {
  return Normalizer(Eigen::VectorXd::Zero(dim), Eigen::VectorXd::Ones(dim));
}

Normalizer Normalizer::fit(const Eigen::Ref<const RowMatrixXd>& states, NormalizerKind kind) {
  if (states.rows() == 0) throw std::invalid_argument("normalizer: no states to fit on");
  if (!states.allFinite()) throw std::invalid_argument("normalizer: states contain NaN or Inf");
  const int d = static_cast<int>(states.cols());
  Eigen::VectorXd offset(d), scale(d);
  constexpr double kTiny = 1e-12;
  for (int j = 0; j < d; ++j) {
    const auto col = states.col(j);
    if (kind == NormalizerKind::ZScore) {
      const double mean = col.mean();
      const double var = (col.array() - mean).square().mean();
      offset[j] = mean;
      scale[j] = std::sqrt(var) > kTiny ? std::sqrt(var) : 1.0;
    } else {
      const double lo = col.minCoeff(), hi = col.maxCoeff();
      offset[j] = 0.5 * (lo + hi);
      scale[j] = (hi - lo) > kTiny ? 0.5 * (hi - lo) : 1.0;
    }
  }
  return Normalizer(offset, scale);
}

Eigen::VectorXd Normalizer::apply(const Eigen::Ref<const Eigen::VectorXd>& s) const {
  if (s.size() != dim())
    throw std::invalid_argument("normalizer: state has " + std::to_string(s.size()) +
                                " values, expected " + std::to_string(dim()));
  return (s - offset_).cwiseProduct(inv_scale_);
}

void Normalizer::applyRows(const Eigen::Ref<const RowMatrixXd>& states, RowMatrixXd& z) const {
  if (states.cols() != dim())
    throw std::invalid_argument("normalizer: states have " + std::to_string(states.cols()) +
                                " columns, expected " + std::to_string(dim()));
  z.resize(states.rows(), states.cols());
  z.noalias() = (states.rowwise() - offset_.transpose()) * inv_scale_.asDiagonal();
}

}  // namespace treward::core
