#pragma once
/// @file types.h
/// @brief Common Eigen aliases used across the ROS-free layers.
#include <vector>

#include <Eigen/Core>

namespace treward {

/// Row-major dynamic double matrix: one state (or sample) per row.
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// Row-major dynamic float matrix.
using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// A state trajectory: T rows, one state of dimension d per row.
using StateTrajectory = RowMatrixXd;

/// @brief The states of all @p trajectories, one per row, in order. The dimension is the
///        first trajectory's (0 x 0 for none); all must have the same number of columns.
inline RowMatrixXd stackTrajectories(const std::vector<StateTrajectory>& trajectories) {
  Eigen::Index rows = 0;
  for (const auto& t : trajectories) rows += t.rows();
  RowMatrixXd out(rows, trajectories.empty() ? 0 : trajectories.front().cols());
  rows = 0;
  for (const auto& t : trajectories) {
    out.middleRows(rows, t.rows()) = t;
    rows += t.rows();
  }
  return out;
}

/// The number of states of each of @p trajectories, in order.
inline std::vector<Eigen::Index> trajectoryLengths(const std::vector<StateTrajectory>& trajectories) {
  std::vector<Eigen::Index> out;
  for (const auto& t : trajectories) out.push_back(t.rows());
  return out;
}

}  // namespace treward
