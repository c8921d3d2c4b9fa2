#pragma once
/// @file selection_test_util.h
/// @brief Helpers of the feature-selection tests: fixture CSV reading, brute-force KDE,
///        seeded smooth trajectories.
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "treward/core/types.h"

namespace treward::test {

/// Absolute path of a file in test/fixtures.
inline std::string fixturePath(const std::string& name) {
  return std::string(TREWARD_TEST_DIR) + "/fixtures/" + name;
}

/// A CSV fixture: header names and numbers.
struct Csv {
  std::vector<std::string> header;
  RowMatrixXd data;
  Eigen::Index col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<Eigen::Index>(i);
    throw std::runtime_error("no column " + name);
  }
};

/// Read test/fixtures/<name> (one header line, comma-separated numbers).
inline Csv readCsv(const std::string& name) {
  std::ifstream in(fixturePath(name));
  if (!in) throw std::runtime_error("cannot open fixture " + fixturePath(name));
  Csv csv;
  std::string line;
  std::getline(in, line);
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) csv.header.push_back(cell);
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    if (row.size() != csv.header.size()) throw std::runtime_error("ragged fixture " + name);
    rows.push_back(row);
  }
  csv.data.resize(static_cast<Eigen::Index>(rows.size()),
                  static_cast<Eigen::Index>(csv.header.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j)
      csv.data(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return csv;
}

/// @brief Brute-force Gaussian KDE log-density: log(1/n sum_j N(q; x_j, cov)) with explicit
///        differences, the inverse via a Cholesky solve per pair and a max-shifted log-sum-exp.
inline Eigen::VectorXd bruteForceLogDensity(const RowMatrixXd& data, const Eigen::MatrixXd& cov,
                                            const RowMatrixXd& queries) {
  const Eigen::Index n = data.rows(), d = data.cols();
  const Eigen::LLT<Eigen::MatrixXd> llt(cov);
  const Eigen::MatrixXd L = llt.matrixL();
  const double log_det = 2.0 * L.diagonal().array().log().sum();
  const double log_norm = -0.5 * d * std::log(2.0 * M_PI) - 0.5 * log_det - std::log(double(n));
  Eigen::VectorXd out(queries.rows());
  std::vector<double> e(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < queries.rows(); ++i) {
    double mx = -INFINITY;
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::VectorXd diff = (queries.row(i) - data.row(j)).transpose();
      const Eigen::VectorXd sol = llt.solve(diff);
      e[static_cast<std::size_t>(j)] = -0.5 * diff.dot(sol);
      mx = std::max(mx, e[static_cast<std::size_t>(j)]);
    }
    double s = 0.0;
    for (double v : e) s += std::exp(v - mx);
    out[i] = mx + std::log(s) + log_norm;
  }
  return out;
}

/// Sample covariance with ddof = 1.
inline Eigen::MatrixXd covarianceDdof1(const RowMatrixXd& x) {
  const RowMatrixXd c = x.rowwise() - x.colwise().mean();
  return (c.transpose() * c) / double(x.rows() - 1);
}

/// @brief A seeded smooth random trajectory (T x d): AR(1) per dimension with a small
///        cross-coupling, plus a per-dimension offset.
inline StateTrajectory smoothTrajectory(std::mt19937_64& rng, int T, int d, double phi = 0.9) {
  std::normal_distribution<double> nd(0.0, 1.0);
  StateTrajectory tr(T, d);
  Eigen::VectorXd x(d);
  for (int j = 0; j < d; ++j) x[j] = nd(rng);
  for (int t = 0; t < T; ++t) {
    Eigen::VectorXd nx(d);
    for (int j = 0; j < d; ++j)
      nx[j] = phi * x[j] + 0.1 * x[(j + 1) % d] + std::sqrt(1 - phi * phi) * nd(rng);
    x = nx;
    for (int j = 0; j < d; ++j) tr(t, j) = x[j] + 0.5 * j;
  }
  return tr;
}

}  // namespace treward::test
