#pragma once
/// @file types.h
/// @brief Common Eigen aliases used across the ROS-free layers.
#include <Eigen/Core>

namespace treward {

/// Row-major dynamic double matrix: one state (or sample) per row.
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// Row-major dynamic float matrix.
using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// A state trajectory: T rows, one state of dimension d per row.
using StateTrajectory = RowMatrixXd;

}  // namespace treward
