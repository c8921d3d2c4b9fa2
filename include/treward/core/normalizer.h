#pragma once
/// @file normalizer.h
/// @brief Per-dimension affine state normalization z = (s - offset) / scale.
#include <string>

#include <Eigen/Core>

#include "treward/core/types.h"

namespace treward::core {

/// How a normalizer is fitted to expert states.
enum class NormalizerKind {
  ZScore,  ///< offset = mean, scale = standard deviation (population, ddof = 0); paper default
  MinMax   ///< maps [min, max] to [-1, 1] (authors' code option)
};

/// @brief Parse "zscore" / "minmax" (case-insensitive).
/// @throw std::invalid_argument listing the accepted names.
NormalizerKind parseNormalizerKind(const std::string& name);
/// @brief Name of a kind as accepted by parseNormalizerKind().
std::string toString(NormalizerKind kind);

/// @brief Affine normalization of states: z = (s - offset) / scale, element-wise.
///
/// The same object is used in feature selection and in reward evaluation, so a reward learned
/// on normalized features is evaluated on exactly the normalization it was selected with.
class Normalizer {
 public:
  /// Empty normalizer of dimension 0.
  Normalizer() = default;
  /// @brief Normalizer with explicit offset and scale.
  /// @throw std::invalid_argument if sizes differ, a value is not finite, or a scale is <= 0
  ///        (the message names the index).
  Normalizer(Eigen::VectorXd offset, Eigen::VectorXd scale);

  /// Identity normalizer (offset 0, scale 1) of dimension @p dim.
  static Normalizer identity(int dim);
  /// @brief Fit on states (one per row). A dimension whose spread is below 1e-12 gets scale 1
  ///        so that it normalizes to a constant instead of dividing by zero.
  /// @throw std::invalid_argument if there are no rows or a value is not finite.
  static Normalizer fit(const Eigen::Ref<const RowMatrixXd>& states, NormalizerKind kind);

  int dim() const { return static_cast<int>(offset_.size()); }
  const Eigen::VectorXd& offset() const { return offset_; }
  const Eigen::VectorXd& scale() const { return scale_; }

  /// z = (s - offset) / scale for one state given as dim() contiguous values. No allocation.
  void apply(const double* s, double* z) const {
    for (int i = 0; i < dim(); ++i) z[i] = (s[i] - offset_[i]) * inv_scale_[i];
  }
  /// Normalize one state.
  Eigen::VectorXd apply(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  /// Normalize every row of @p states into @p z (resized if needed).
  void applyRows(const Eigen::Ref<const RowMatrixXd>& states, RowMatrixXd& z) const;

 private:
  Eigen::VectorXd offset_;
  Eigen::VectorXd scale_;
  Eigen::VectorXd inv_scale_;
};

}  // namespace treward::core
