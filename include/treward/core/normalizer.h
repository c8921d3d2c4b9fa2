#pragma once
/// @file normalizer.h
/// @brief Per-dimension affine state normalization z = (clip(s) - offset) / scale, where clip
///        limits each dimension to an optional box [low, high] (bounded features).
#include <algorithm>
#include <string>

#include <Eigen/Core>

#include "treward/core/strings.h"
#include "treward/core/types.h"

namespace treward::core {

/// How a normalizer is fitted to expert states.
enum class NormalizerKind {
  ZScore,  ///< offset = mean, scale = standard deviation (population, ddof = 0); paper default
  MinMax,  ///< maps [min, max] to [-1, 1] (authors' code option for selection)
  /// Bounded: every dimension is clipped to a box [low, high] and mapped to [-1, 1], so every
  /// monomial of z stays in [-1, 1] (the authors' code evaluates rewards this way). The box is
  /// given (task config, `treward box`) or fitted on data with a margin (Normalizer::box()).
  Box
};

/// @brief Parse "zscore" / "minmax" / "box" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
NormalizerKind parseNormalizerKind(const std::string& name);
/// @brief Name of a kind as accepted by parseNormalizerKind().
std::string toString(NormalizerKind kind);
/// The names of the kinds, for config readers.
const EnumNames<NormalizerKind>& normalizerNames();

/// @brief Affine normalization of states: z = (s - offset) / scale, element-wise, after an
///        optional clip of s to [low, high] (empty bounds = no clip).
///
/// The same object is used in feature selection and in reward evaluation, so a reward learned
/// on normalized features is evaluated on exactly the normalization it was selected with.
class Normalizer {
 public:
  /// Empty normalizer of dimension 0.
  Normalizer() = default;
  /// @brief Normalizer with explicit offset and scale.
  /// @throw std::invalid_argument if sizes differ, a value is not finite, or a scale is <= 0
  ///        or so small (subnormal) that 1 / scale is not finite
  ///        (the message names the index).
  Normalizer(Eigen::VectorXd offset, Eigen::VectorXd scale);
  /// @brief Normalizer with clip bounds in state units (both empty = no clip).
  /// @throw std::invalid_argument as above, or if low/high have another size than offset, are
  ///        not finite or low[i] >= high[i] (the message names the index).
  Normalizer(Eigen::VectorXd offset, Eigen::VectorXd scale, Eigen::VectorXd low, Eigen::VectorXd high);
  /// @brief Box normalizer: clip to [low, high], map to [-1, 1] (offset = mid, scale = half width).
  /// @throw std::invalid_argument as the constructor.
  static Normalizer box(const Eigen::VectorXd& low, const Eigen::VectorXd& high);
  /// @brief Box fitted on states: per dimension the range [min, max] widened by @p margin about
  ///        its centre (margin 1.5: half width x 1.5); a constant dimension gets half width 1.
  ///        With @p symmetric the box is centred on 0 instead, [-h, h] with h = margin x max |s|
  ///        (sklearn's MaxAbsScaler, clipped): z keeps the sign of the state, so z = 0 is a
  ///        robot at rest and an odd power of a velocity tells forward from backward.
  /// @throw std::invalid_argument if there are no rows, a value is not finite or margin < 1.
  static Normalizer fitBox(const Eigen::Ref<const RowMatrixXd>& states, double margin, bool symmetric = false);

  /// Identity normalizer (offset 0, scale 1) of dimension @p dim.
  static Normalizer identity(int dim);
  /// @brief Fit on states (one per row). A dimension whose spread is below 1e-12 gets scale 1
  ///        so that it normalizes to a constant instead of dividing by zero.
  /// @throw std::invalid_argument if there are no rows or a value is not finite.
  /// @throw std::invalid_argument if there are no rows or a value is not finite. Box fits
  ///        with margin 1 (use fitBox() for a margin).
  static Normalizer fit(const Eigen::Ref<const RowMatrixXd>& states, NormalizerKind kind);

  int dim() const { return static_cast<int>(offset_.size()); }
  const Eigen::VectorXd& offset() const { return offset_; }
  const Eigen::VectorXd& scale() const { return scale_; }
  /// True if states are clipped to [low(), high()] before the affine map.
  bool clipped() const { return low_.size() > 0; }
  const Eigen::VectorXd& low() const { return low_; }    ///< clip bounds (empty = none)
  const Eigen::VectorXd& high() const { return high_; }  ///< clip bounds (empty = none)

  /// z = (clip(s) - offset) / scale for one state given as dim() contiguous values. No allocation.
  void apply(const double* s, double* z) const {
    if (clipped()) {
      for (int i = 0; i < dim(); ++i)
        z[i] = (std::min(std::max(s[i], low_[i]), high_[i]) - offset_[i]) * inv_scale_[i];
    } else {
      for (int i = 0; i < dim(); ++i) z[i] = (s[i] - offset_[i]) * inv_scale_[i];
    }
  }
  /// Normalize one state.
  Eigen::VectorXd apply(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// Normalize every row of @p states into @p z (resized if needed).
  void applyRows(const Eigen::Ref<const RowMatrixXd>& states, RowMatrixXd& z) const;

 private:
  Eigen::VectorXd offset_;
  Eigen::VectorXd scale_;
  Eigen::VectorXd inv_scale_;
  Eigen::VectorXd low_, high_;
};

}  // namespace treward::core
