#include "treward/core/normalizer.h"

#include "treward/core/strings.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace treward::core {

namespace {
const EnumNames<NormalizerKind> kNormalizerNames{"normalizer",
                                                 {{"zscore", NormalizerKind::ZScore},
                                                  {"minmax", NormalizerKind::MinMax},
                                                  {"box", NormalizerKind::Box},
                                                  {"z-score", NormalizerKind::ZScore},
                                                  {"standard", NormalizerKind::ZScore},
                                                  {"min-max", NormalizerKind::MinMax},
                                                  {"bounded", NormalizerKind::Box}}};
}  // namespace

NormalizerKind parseNormalizerKind(const std::string& name) { return kNormalizerNames.parse(name); }

std::string toString(NormalizerKind kind) { return kNormalizerNames.name(kind); }

const EnumNames<NormalizerKind>& normalizerNames() { return kNormalizerNames; }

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
    // z multiplies by 1 / scale: a subnormal scale (e.g. 4.9e-324) has no finite inverse and
    // would turn every reward into Inf or NaN.
    if (!std::isfinite(1.0 / scale_[i])) {
      std::ostringstream v;
      v << scale_[i];
      throw std::invalid_argument("normalizer: scale[" + std::to_string(i) + "] = " + v.str() +
                                  " is too small (1 / scale is not finite)");
    }
  }
  inv_scale_ = scale_.cwiseInverse();
}

Normalizer::Normalizer(Eigen::VectorXd offset, Eigen::VectorXd scale, Eigen::VectorXd low,
                       Eigen::VectorXd high)
    : Normalizer(std::move(offset), std::move(scale)) {
  if (low.size() == 0 && high.size() == 0) return;
  if (low.size() != offset_.size() || high.size() != offset_.size())
    throw std::invalid_argument("normalizer: clip bounds low/high have " + std::to_string(low.size()) + "/" +
                                std::to_string(high.size()) + " values, expected " +
                                std::to_string(offset_.size()) + " (or none)");
  for (int i = 0; i < low.size(); ++i) {
    if (!std::isfinite(low[i]) || !std::isfinite(high[i]))
      throw std::invalid_argument("normalizer: clip bound low/high[" + std::to_string(i) + "] is not finite");
    if (!(low[i] < high[i]))
      throw std::invalid_argument("normalizer: clip bound low[" + std::to_string(i) + "] = " +
                                  std::to_string(low[i]) + " must be < high[" + std::to_string(i) +
                                  "] = " + std::to_string(high[i]));
  }
  low_ = std::move(low);
  high_ = std::move(high);
}

Normalizer Normalizer::box(const Eigen::VectorXd& low, const Eigen::VectorXd& high) {
  if (low.size() != high.size())
    throw std::invalid_argument("normalizer: box low has " + std::to_string(low.size()) +
                                " values but high has " + std::to_string(high.size()));
  for (int i = 0; i < low.size(); ++i)
    if (!(low[i] < high[i]) || !std::isfinite(low[i]) || !std::isfinite(high[i]))
      throw std::invalid_argument("normalizer: box dimension " + std::to_string(i) + ": low " +
                                  std::to_string(low[i]) + " must be finite and < high " +
                                  std::to_string(high[i]));
  return Normalizer(0.5 * (low + high), 0.5 * (high - low), low, high);
}

Normalizer Normalizer::fitBox(const Eigen::Ref<const RowMatrixXd>& states, double margin, bool symmetric) {
  if (states.rows() == 0) throw std::invalid_argument("normalizer: no states to fit on");
  if (!states.allFinite()) throw std::invalid_argument("normalizer: states contain NaN or Inf");
  if (!(margin >= 1.0) || !std::isfinite(margin))
    throw std::invalid_argument("normalizer: box margin must be >= 1, got " + std::to_string(margin));
  const int d = static_cast<int>(states.cols());
  Eigen::VectorXd lo(d), hi(d);
  for (int j = 0; j < d; ++j) {
    const double mn = states.col(j).minCoeff(), mx = states.col(j).maxCoeff();
    const double c = symmetric ? 0.0 : 0.5 * (mn + mx);
    const double reach = symmetric ? std::max(std::abs(mn), std::abs(mx)) : 0.5 * (mx - mn);
    const double h = reach > 1e-12 ? reach * margin : 1.0;
    lo[j] = c - h;
    hi[j] = c + h;
  }
  return box(lo, hi);
}

Normalizer Normalizer::identity(int dim) {
  return Normalizer(Eigen::VectorXd::Zero(dim), Eigen::VectorXd::Ones(dim));
}

Normalizer Normalizer::fit(const Eigen::Ref<const RowMatrixXd>& states, NormalizerKind kind) {
  if (kind == NormalizerKind::Box) return fitBox(states, 1.0);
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
  Eigen::VectorXd z(dim());
  apply(s.data(), z.data());
  return z;
}

void Normalizer::applyRows(const Eigen::Ref<const RowMatrixXd>& states, RowMatrixXd& z) const {
  if (states.cols() != dim())
    throw std::invalid_argument("normalizer: states have " + std::to_string(states.cols()) +
                                " columns, expected " + std::to_string(dim()));
  z.resize(states.rows(), states.cols());
  if (clipped()) {
    for (Eigen::Index r = 0; r < states.rows(); ++r) apply(states.row(r).data(), z.row(r).data());
    return;
  }
  z.noalias() = (states.rowwise() - offset_.transpose()) * inv_scale_.asDiagonal();
}

}  // namespace treward::core
