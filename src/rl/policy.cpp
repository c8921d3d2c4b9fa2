#include "treward/rl/policy.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "binary_io.h"
#include "treward/io/files.h"
#include "treward/rl/normal.h"
#include "treward/rl/sac_core.h"

namespace treward::rl {

namespace {
constexpr char kMagic[9] = "TRWPOL01";
constexpr std::uint32_t kVersion = 1;
}  // namespace

Policy::Policy(const std::vector<int>& sizes, std::vector<float> params, Eigen::VectorXf action_low,
               Eigen::VectorXf action_high, double log_std_min, double log_std_max)
    : shape_(sizes),
      params_(std::move(params)),
      low_(std::move(action_low)),
      high_(std::move(action_high)),
      log_std_min_(log_std_min),
      log_std_max_(log_std_max) {
  if (shape_.outputDim() % 2 != 0)
    throw std::invalid_argument("Policy: actor output size " + std::to_string(shape_.outputDim()) +
                                " must be 2 * act_dim");
  if (params_.size() != shape_.paramCount())
    throw std::invalid_argument("Policy: " + std::to_string(params_.size()) +
                                " parameters, the network needs " +
                                std::to_string(shape_.paramCount()));
  const int A = actDim();
  if (low_.size() != A || high_.size() != A)
    throw std::invalid_argument("Policy: action bounds need " + std::to_string(A) + " values");
  for (int j = 0; j < A; ++j)
    if (!(low_[j] < high_[j]))
      throw std::invalid_argument("Policy: action bound " + std::to_string(j) + " has low >= high");
  if (!(log_std_min < log_std_max))
    throw std::invalid_argument("Policy: log_std_min must be < log_std_max");
}

void Policy::save(const std::string& path) const {
  std::ostringstream os;
  bin::putHeader(os, kMagic, kVersion);
  bin::put<std::int32_t>(os, static_cast<std::int32_t>(shape_.sizes().size()));
  for (int s : shape_.sizes()) bin::put<std::int32_t>(os, s);
  bin::put<double>(os, log_std_min_);
  bin::put<double>(os, log_std_max_);
  bin::putArray(os, low_.data(), static_cast<std::size_t>(low_.size()));
  bin::putArray(os, high_.data(), static_cast<std::size_t>(high_.size()));
  bin::putVector(os, params_);
  bin::writeChecked(path, os.str());
}

Policy Policy::load(const std::string& path) {
  const std::string data = io::readFile(path);
  const std::string what = "policy file " + path;
  std::istringstream is(data);
  bin::checkFraming(data, is, what, kMagic, kVersion);
  bin::Reader rd(is, what);
  const auto ns = rd.get<std::int32_t>("number of layer sizes");
  if (ns < 2 || ns > 64) rd.fail("implausible number of layer sizes " + std::to_string(ns));
  std::vector<int> sizes(static_cast<std::size_t>(ns));
  for (auto& s : sizes) {
    s = rd.get<std::int32_t>("layer size");
    if (s < 1 || s > (1 << 20)) rd.fail("implausible layer size " + std::to_string(s));
  }
  if (sizes.back() % 2 != 0) rd.fail("actor output size must be even (mean | log_std)");
  const double lo = rd.get<double>("log_std_min");
  const double hi = rd.get<double>("log_std_max");
  const int A = sizes.back() / 2;
  Eigen::VectorXf low(A), high(A);
  rd.getArray(low.data(), A, "action_low");
  rd.getArray(high.data(), A, "action_high");
  std::vector<float> params;
  rd.getVector(params, MlpShape(sizes).paramCount(), "parameters");
  try {
    return Policy(sizes, std::move(params), low, high, lo, hi);
  } catch (const std::invalid_argument& e) {
    rd.fail(e.what());
  }
}

void Policy::actFloat(int n, const float* obs, const float* eps, float* actions) const {
  if (shape_.layers() == 0) throw std::runtime_error("Policy: empty policy (nothing loaded)");
  const int A = actDim();
  MlpActivations<float> acts;
  RowMatrixXf sigma(n, A), work(n, A), a(n, A);
  Eigen::VectorXf logp(n);
  actorPolicy<float>(shape_, params_.data(), n, obs, obsDim(), eps,
                     static_cast<float>(log_std_min_), static_cast<float>(log_std_max_), acts,
                     a.data(), logp.data(), sigma.data(), work.data());
  scaleActions(n, A, a.data(), low_, high_, actions);
}

void Policy::act(const double* obs, double* action) const {
  const int O = obsDim(), A = actDim();
  std::vector<float> o(O), a(A);
  for (int i = 0; i < O; ++i) o[i] = static_cast<float>(obs[i]);
  actFloat(1, o.data(), nullptr, a.data());
  for (int j = 0; j < A; ++j) action[j] = static_cast<double>(a[j]);
}

void Policy::actBatch(const Eigen::Ref<const RowMatrixXd>& obs, RowMatrixXd& actions) const {
  if (obs.cols() != obsDim())
    throw std::invalid_argument("Policy::actBatch: observations have " +
                                std::to_string(obs.cols()) + " columns, the policy expects " +
                                std::to_string(obsDim()));
  const int n = static_cast<int>(obs.rows());
  const RowMatrixXf of = obs.cast<float>();
  RowMatrixXf af(n, actDim());
  if (n > 0) actFloat(n, of.data(), nullptr, af.data());
  actions = af.cast<double>();
}

void Policy::sample(const double* obs, double* action, std::mt19937_64& rng) const {
  const int O = obsDim(), A = actDim();
  std::vector<float> o(O), eps(A), a(A);
  for (int i = 0; i < O; ++i) o[i] = static_cast<float>(obs[i]);
  fillNormal(rng, eps.data(), static_cast<std::size_t>(A));
  actFloat(1, o.data(), eps.data(), a.data());
  for (int j = 0; j < A; ++j) action[j] = static_cast<double>(a[j]);
}

namespace {

// Actor outputs (n x 2A: mean | log_std) of the float parameters, in double.
RowMatrixXd actorOutputs(const MlpShape& shape, const std::vector<float>& params, const Eigen::Ref<const RowMatrixXd>& obs) {
  const std::vector<double> p(params.begin(), params.end());
  const RowMatrixXd o = obs;
  MlpActivations<double> acts;
  mlpForward(shape, p.data(), static_cast<int>(o.rows()), o.data(), static_cast<int>(o.cols()), acts);
  return Eigen::Map<const RowMatrixXd>(acts.act.back().data(), o.rows(), shape.outputDim());
}

// log N(u; mean, sigma) - sum log(1 - tanh(u)^2), per element summed over a row (SacCore's form).
double squashedLogProb(const double* mean, const double* log_std, const double* u, int A) {
  constexpr double kHalfLog2Pi = 0.91893853320467274178;
  double lp = 0;
  for (int j = 0; j < A; ++j) {
    const double e = (u[j] - mean[j]) / std::exp(log_std[j]);
    const double x = -2.0 * u[j];
    const double softplus = std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x)));
    lp += -0.5 * e * e - log_std[j] - kHalfLog2Pi - 2.0 * (std::log(2.0) - u[j] - softplus);
  }
  return lp;
}

}  // namespace

Eigen::VectorXd Policy::logProb(const Eigen::Ref<const RowMatrixXd>& obs, const Eigen::Ref<const RowMatrixXd>& actions) const {
  if (shape_.layers() == 0) throw std::runtime_error("Policy: empty policy (nothing loaded)");
  const int A = actDim();
  if (obs.cols() != obsDim() || actions.cols() != A || actions.rows() != obs.rows())
    throw std::invalid_argument("Policy::logProb: " + std::to_string(obs.rows()) + " x " + std::to_string(obs.cols()) +
                                " observations and " + std::to_string(actions.rows()) + " x " +
                                std::to_string(actions.cols()) + " actions, the policy expects n x " +
                                std::to_string(obsDim()) + " and n x " + std::to_string(A));
  Eigen::VectorXd lp(obs.rows());
  if (obs.rows() == 0) return lp;
  const RowMatrixXd out = actorOutputs(shape_, params_, obs);
  std::vector<double> log_std(A), u(A);
  for (Eigen::Index i = 0; i < obs.rows(); ++i) {
    for (int j = 0; j < A; ++j) {
      const double lo = low_[j], hi = high_[j];
      double a = (2.0 * actions(i, j) - (hi + lo)) / (hi - lo);
      a = std::min(std::max(a, -1.0 + 1e-6), 1.0 - 1e-6);
      u[j] = std::atanh(a);
      log_std[j] = std::min(std::max(out(i, A + j), log_std_min_), log_std_max_);
    }
    lp[i] = squashedLogProb(out.row(i).data(), log_std.data(), u.data(), A);
  }
  return lp;
}

Eigen::VectorXd Policy::sampledLogProb(const Eigen::Ref<const RowMatrixXd>& obs, std::mt19937_64& rng) const {
  if (shape_.layers() == 0) throw std::runtime_error("Policy: empty policy (nothing loaded)");
  const int A = actDim();
  if (obs.cols() != obsDim())
    throw std::invalid_argument("Policy::sampledLogProb: observations have " + std::to_string(obs.cols()) +
                                " columns, the policy expects " + std::to_string(obsDim()));
  Eigen::VectorXd lp(obs.rows());
  if (obs.rows() == 0) return lp;
  const RowMatrixXd out = actorOutputs(shape_, params_, obs);
  std::vector<double> log_std(A), u(A);
  std::vector<float> eps(A);
  for (Eigen::Index i = 0; i < obs.rows(); ++i) {
    fillNormal(rng, eps.data(), static_cast<std::size_t>(A));
    for (int j = 0; j < A; ++j) {
      log_std[j] = std::min(std::max(out(i, A + j), log_std_min_), log_std_max_);
      u[j] = out(i, j) + std::exp(log_std[j]) * eps[j];
    }
    lp[i] = squashedLogProb(out.row(i).data(), log_std.data(), u.data(), A);
  }
  return lp;
}

}  // namespace treward::rl
