#include "treward/core/kde.h"

#include "treward/core/random.h"
#include "treward/core/strings.h"

#include <algorithm>
#include <map>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "treward/core/parallel.h"

namespace treward::core {

namespace {

constexpr double kLog2Pi = 1.8378770664093454836;
// A query's sum of exp(-|y - y_j|^2 / 2) below this is recomputed with an explicit running
// maximum. It is far above the subnormal range (so no precision is lost before the check) and
// far above n * 1.4e-308, the floor Eigen's vectorised exp clamps very negative arguments to.
constexpr double kSafeSum = 1e-250;
// Eigen-directions of the kernel covariance below this fraction of the largest are dropped.
constexpr double kRankTolerance = 1e-12;

// exp() of non-positive arguments, in place, kLanes at a time (GCC/Clang vector extensions:
// AVX2/FMA when compiled with them, SSE2 otherwise). Arguments are clamped to [-708, 0]: the kernel
// exponents are <= 0 up to rounding, and below -708 the result (~3e-308 instead of 0) is irrelevant
// (see kSafeSum). Range reduction x = k ln2 + r, |r| <= ln2/2, then the degree-13 Taylor
// polynomial of exp(r) (truncation error < 1e-17): maximum relative error ~4e-16.
#if defined(__AVX__)
constexpr std::size_t kLanes = 4;
#else
constexpr std::size_t kLanes = 2;
#endif
typedef double Vd __attribute__((vector_size(8 * kLanes)));
typedef long long Vi __attribute__((vector_size(8 * kLanes)));

inline Vd expLanes(Vd v) {
  const double log2e = 1.4426950408889634074;
  const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  const double shifter = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const Vd zero = Vd{}, lo = zero - 708.0;
  v = v < lo ? lo : v;
  v = v > zero ? zero : v;
  const Vd t = v * log2e + shifter;  // low mantissa bits of t hold k = round(v / ln2)
  const Vd kd = t - shifter;
  const Vd r = (v - kd * ln2_hi) - kd * ln2_lo;
  const Vd r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const Vd a0 = 1.0 + r, a1 = 0.5 + r * (1.0 / 6.0), a2 = 1.0 / 24.0 + r * (1.0 / 120.0),
           a3 = 1.0 / 720.0 + r * (1.0 / 5040.0), a4 = 1.0 / 40320.0 + r * (1.0 / 362880.0),
           a5 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0),
           a6 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const Vd b0 = a0 + r2 * a1, b1 = a2 + r2 * a3, b2 = a4 + r2 * a5;
  const Vd p = (b0 + r4 * b1) + r8 * (b2 + r4 * a6);
  Vi bits = reinterpret_cast<Vi>(t);
  bits = (bits + (1023LL - 0x0018000000000000LL)) << 52;  // 2^k
  return p * reinterpret_cast<Vd>(bits);
}

void expNonPositiveInPlace(double* x, std::size_t n) {
  std::size_t j = 0;
  for (; j + kLanes <= n; j += kLanes) {
    Vd v;
    std::memcpy(&v, x + j, sizeof v);
    v = expLanes(v);
    std::memcpy(x + j, &v, sizeof v);
  }
  if (j < n) {
    Vd v = Vd{};
    std::memcpy(&v, x + j, (n - j) * sizeof(double));
    v = expLanes(v);
    std::memcpy(x + j, &v, (n - j) * sizeof(double));
  }
}

void checkFinite(const Eigen::Ref<const RowMatrixXd>& x, const char* what) {
  if (x.allFinite()) return;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      if (!std::isfinite(x(i, j)))
        throw std::invalid_argument(std::string("KDE: ") + what + " row " + std::to_string(i) +
                                    ", column " + std::to_string(j) + " is not finite (" +
                                    std::to_string(x(i, j)) + ")");
}

// log of sum_j exp(e_j) and of sum_j exp(2 e_j), e_j = -|yq - r_j|^2 / 2, with the maximum
// factored out (exact for any distance).
std::pair<double, double> exactLogSums(const double* yq, const RowMatrixXd& ref, int rank) {
  const Eigen::Index n = ref.rows();
  thread_local std::vector<double> e;
  e.resize(static_cast<std::size_t>(n));
  double emax = -std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* r = ref.row(j).data();
    double d2 = 0.0;
    for (int k = 0; k < rank; ++k) {
      const double diff = yq[k] - r[k];
      d2 += diff * diff;
    }
    e[j] = -0.5 * d2;
    emax = std::max(emax, e[j]);
  }
  double s = 0.0, s2 = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double v = std::exp(e[j] - emax);
    s += v;
    s2 += v * v;
  }
  return {emax + std::log(s), 2.0 * emax + std::log(s2)};
}

// Relative standard error of a mean of m kernel values drawn without replacement from n,
// from the (common-factor scaled) sums s = sum k and s2 = sum k^2.
double relativeError(double log_s, double log_s2, std::size_t m, std::size_t n) {
  if (m >= n || m < 2) return 0.0;
  // var/mean^2 = (s2/m - (s/m)^2) / (s/m)^2 = m s2 / s^2 - 1
  const double ratio = std::exp(std::log(static_cast<double>(m)) + log_s2 - 2.0 * log_s) - 1.0;
  const double fpc = 1.0 - static_cast<double>(m) / static_cast<double>(n);
  return std::sqrt(std::max(ratio, 0.0) * fpc / static_cast<double>(m));
}

}  // namespace

namespace {
const EnumNames<BandwidthRule> kBandwidthRuleNames{
    "bandwidth rule", {{"scott", BandwidthRule::Scott}, {"silverman", BandwidthRule::Silverman}}};
const EnumNames<KdeConvention> kKdeConventionNames{
    "KDE convention", {{"scipy", KdeConvention::Scipy}, {"sklearn", KdeConvention::Sklearn}}};
}  // namespace

BandwidthRule parseBandwidthRule(const std::string& name) { return kBandwidthRuleNames.parse(name); }

std::string toString(BandwidthRule rule) { return kBandwidthRuleNames.name(rule); }

KdeConvention parseKdeConvention(const std::string& name) { return kKdeConventionNames.parse(name); }

std::string toString(KdeConvention convention) { return kKdeConventionNames.name(convention); }

const EnumNames<KdeConvention>& kdeConventionNames() { return kKdeConventionNames; }

const EnumNames<BandwidthRule>& bandwidthRuleNames() { return kBandwidthRuleNames; }

double bandwidthFactor(BandwidthRule rule, double n, int d) {
  if (!(n >= 1.0) || d < 1)
    throw std::invalid_argument("bandwidth rule needs n >= 1 and d >= 1 (got n = " +
                                std::to_string(n) + ", d = " + std::to_string(d) + ")");
  const double e = -1.0 / (d + 4.0);
  if (rule == BandwidthRule::Scott) return std::pow(n, e);
  return std::pow(n * (d + 2.0) / 4.0, e);
}

GaussianKde::GaussianKde(const Eigen::Ref<const RowMatrixXd>& data, const KdeOptions& options)
    : options_(options) {
  const Eigen::Index n = data.rows();
  const int d = static_cast<int>(data.cols());
  if (n == 0) throw std::invalid_argument("KDE: no data points");
  if (d == 0) throw std::invalid_argument("KDE: data points have no dimensions");
  checkFinite(data, "data");
  if (options.bandwidth < 0.0 || !std::isfinite(options.bandwidth))
    throw std::invalid_argument(
        "KDE: bandwidth must be a finite number > 0 (or 0 for the rule), got " +
        std::to_string(options.bandwidth));
  dim_ = d;
  n_data_ = static_cast<std::size_t>(n);
  mean_ = data.colwise().mean().transpose();
  factor_ = options.bandwidth > 0.0 ? options.bandwidth
                                    : bandwidthFactor(options.rule, static_cast<double>(n), d);

  double log_det = 0.0;
  if (options.convention == KdeConvention::Scipy) {
    if (n < 2)
      throw std::invalid_argument("KDE (scipy convention): the data covariance needs >= 2 points");
    const RowMatrixXd centered = data.rowwise() - mean_.transpose();
    const Eigen::MatrixXd cov = (centered.transpose() * centered) / static_cast<double>(n - 1);
    kernel_cov_ = factor_ * factor_ * cov;
    const double max_diag = kernel_cov_.diagonal().maxCoeff();
    if (!(max_diag > 0.0))
      throw std::invalid_argument(
          "KDE (scipy convention): the data have zero variance in every "
          "dimension");
    Eigen::LLT<Eigen::MatrixXd> llt(kernel_cov_);
    bool ok = llt.info() == Eigen::Success;
    Eigen::MatrixXd L;
    if (ok) {
      L = llt.matrixL();
      const double min_pivot = L.diagonal().cwiseAbs2().minCoeff();
      ok = min_pivot > kRankTolerance * max_diag;
    }
    if (ok) {
      rank_ = d;
      whiten_ = L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(d, d));
      log_det = 2.0 * L.diagonal().array().log().sum();
    } else {
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(kernel_cov_);
      const Eigen::VectorXd& lambda = eig.eigenvalues();  // ascending
      const double lmax = lambda.maxCoeff();
      std::vector<int> keep;
      for (int k = 0; k < d; ++k)
        if (lambda[k] > kRankTolerance * lmax) keep.push_back(k);
      rank_ = static_cast<int>(keep.size());
      whiten_.resize(rank_, d);
      for (int r = 0; r < rank_; ++r) {
        whiten_.row(r) = eig.eigenvectors().col(keep[r]).transpose() / std::sqrt(lambda[keep[r]]);
        log_det += std::log(lambda[keep[r]]);
      }
    }
  } else {
    rank_ = d;
    kernel_cov_ = Eigen::MatrixXd::Identity(d, d) * (factor_ * factor_);
    whiten_ = Eigen::MatrixXd::Identity(d, d) / factor_;
    log_det = 2.0 * d * std::log(factor_);
  }

  // Whitened data in reference form [y, 1, -|y|^2/2].
  data_aug_.resize(n, rank_ + 2);
  data_aug_.leftCols(rank_).noalias() = (data.rowwise() - mean_.transpose()) * whiten_.transpose();
  data_aug_.col(rank_).setOnes();
  data_aug_.col(rank_ + 1) = -0.5 * data_aug_.leftCols(rank_).rowwise().squaredNorm();

  n_ref_ = n_data_;
  if (options.max_reference_points > 0 && options.max_reference_points < n_data_) {
    n_ref_ = options.max_reference_points;
    std::vector<Eigen::Index> idx(n_data_);
    std::iota(idx.begin(), idx.end(), Eigen::Index{0});
    std::mt19937_64 rng(options.seed);
    for (std::size_t i = 0; i < n_ref_; ++i) {  // partial Fisher-Yates
      std::swap(idx[i], idx[uniformInt<std::size_t>(rng, i, n_data_ - 1)]);
    }
    idx.resize(n_ref_);
    std::sort(idx.begin(), idx.end());
    ref_index_ = idx;
    ref_aug_.resize(static_cast<Eigen::Index>(n_ref_), rank_ + 2);
    for (std::size_t i = 0; i < n_ref_; ++i)
      ref_aug_.row(static_cast<Eigen::Index>(i)) = data_aug_.row(idx[i]);
  }
  log_norm_ = -std::log(static_cast<double>(n_ref_)) - 0.5 * rank_ * kLog2Pi - 0.5 * log_det;
}

void GaussianKde::whitenRows(const Eigen::Ref<const RowMatrixXd>& x, RowMatrixXd& aug) const {
  aug.resize(x.rows(), rank_ + 2);
  aug.leftCols(rank_).noalias() = (x.rowwise() - mean_.transpose()) * whiten_.transpose();
  aug.col(rank_) = -0.5 * aug.leftCols(rank_).rowwise().squaredNorm();
  aug.col(rank_ + 1).setOnes();
}

Eigen::VectorXd GaussianKde::evaluate(const Eigen::Ref<const RowMatrixXd>& query_aug,
                                      Eigen::VectorXd* rel_error,
                                      const Eigen::Index* self_pos) const {
  const RowMatrixXd& ref = subsampled() ? ref_aug_ : data_aug_;
  const Eigen::Index m = query_aug.rows();
  const Eigen::Index nref = ref.rows();
  const bool want_err = rel_error != nullptr && subsampled();
  Eigen::VectorXd out(m);
  if (rel_error) rel_error->setZero(m);
  const Eigen::Index nqb = (m + kQueryBlock - 1) / kQueryBlock;
  const int threads = resolveThreads(options_.threads);
  // log normalisation over all data points (the exact-self-term estimator below)
  const double log_norm_all =
      log_norm_ + std::log(static_cast<double>(n_ref_)) - std::log(static_cast<double>(n_data_));
  struct Scratch {
    RowMatrixXd e;
    Eigen::VectorXd s, s2;
  };
  std::vector<Scratch> scratch(static_cast<std::size_t>(threads));
  // The calling thread's cancel flag, checked per reference block too: one query block runs
  // over every reference point, which for 1e5 points is seconds.
  const std::atomic<bool>* cancel = currentCancelFlag();
  parallelFor(static_cast<std::size_t>(nqb), threads, [&](std::size_t b, int w) {
    Scratch& sc = scratch[static_cast<std::size_t>(w)];
    const Eigen::Index i0 = static_cast<Eigen::Index>(b) * kQueryBlock;
    const Eigen::Index mq = std::min<Eigen::Index>(kQueryBlock, m - i0);
    const auto q = query_aug.middleRows(i0, mq);
    sc.s.setZero(mq);
    if (want_err) sc.s2.setZero(mq);
    for (Eigen::Index j0 = 0; j0 < nref; j0 += kReferenceBlock) {
      throwIfCancelled(cancel);
      const Eigen::Index nr = std::min<Eigen::Index>(kReferenceBlock, nref - j0);
      sc.e.resize(mq, nr);
      sc.e.noalias() = q * ref.middleRows(j0, nr).transpose();
      expNonPositiveInPlace(sc.e.data(), static_cast<std::size_t>(sc.e.size()));
      if (self_pos) {  // leave each query's own kernel out of the sampled sum
        for (Eigen::Index i = 0; i < mq; ++i) {
          const Eigen::Index p = self_pos[i0 + i];
          if (p >= j0 && p < j0 + nr) sc.e(i, p - j0) = 0.0;
        }
      }
      sc.s += sc.e.rowwise().sum();
      if (want_err) sc.s2 += sc.e.array().square().matrix().rowwise().sum();
    }
    for (Eigen::Index i = 0; i < mq; ++i) {
      if (self_pos) {
        // p(x_i) = (K(0) + (n - 1) * mean_{j in S, j != i} K(x_i, x_j)) / n: the self kernel
        // (which dominates at data points in high dimensions) is exact, only the rest sampled.
        const double mi = static_cast<double>(n_ref_) - (self_pos[i0 + i] >= 0 ? 1.0 : 0.0);
        const double nm1 = static_cast<double>(n_data_) - 1.0;
        const double rest = sc.s[i] >= kSafeSum ? sc.s[i] : 0.0;  // rest << 1 = K(0) otherwise
        const double total = mi > 0 ? 1.0 + nm1 / mi * rest : 1.0;
        out[i0 + i] = std::log(total) + log_norm_all;
        if (want_err && mi >= 2.0 && rest > 0.0) {
          const double mean = rest / mi;
          const double var = std::max(0.0, sc.s2[i] / mi - mean * mean);
          const double fpc = std::max(0.0, 1.0 - mi / nm1);
          (*rel_error)[i0 + i] = nm1 * std::sqrt(var * fpc / mi) / total;
        }
        continue;
      }
      double log_s, log_s2;
      if (sc.s[i] >= kSafeSum) {
        log_s = std::log(sc.s[i]);
        log_s2 = want_err ? std::log(sc.s2[i]) : 0.0;
      } else {
        std::tie(log_s, log_s2) = exactLogSums(q.row(i).data(), ref, rank_);
      }
      out[i0 + i] = log_s + log_norm_;
      if (want_err) (*rel_error)[i0 + i] = relativeError(log_s, log_s2, n_ref_, n_data_);
    }
  });
  return out;
}

Eigen::VectorXd GaussianKde::logDensity(const Eigen::Ref<const RowMatrixXd>& queries,
                                        Eigen::VectorXd* subsample_rel_error) const {
  if (dim_ == 0) throw std::invalid_argument("KDE: not fitted");
  if (queries.cols() != dim_)
    throw std::invalid_argument("KDE: queries have " + std::to_string(queries.cols()) +
                                " columns, the KDE has " + std::to_string(dim_) + " dimensions");
  checkFinite(queries, "query");
  RowMatrixXd aug;
  whitenRows(queries, aug);
  return evaluate(aug, subsample_rel_error, nullptr);
}

Eigen::VectorXd GaussianKde::symmetricKernelSums(const std::vector<int>* group) const {
  const Eigen::Index n = data_aug_.rows();
  const Eigen::Index B = kSymmetricBlock;
  const Eigen::Index nb = (n + B - 1) / B;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> pairs;
  pairs.reserve(static_cast<std::size_t>(nb * (nb + 1) / 2));
  for (Eigen::Index I = 0; I < nb; ++I)
    for (Eigen::Index J = I; J < nb; ++J) pairs.emplace_back(I, J);
  // The pairs are cut into a fixed number of contiguous chunks, each with its own accumulator,
  // summed in chunk order at the end: the result is bitwise the same for any thread count and
  // any scheduling (memory: kChunks x n doubles).
  constexpr std::size_t kChunks = 16;
  const std::size_t chunks = std::min(kChunks, pairs.size());
  const int threads = resolveThreads(options_.threads);
  struct Scratch {
    RowMatrixXd q, e;
  };
  std::vector<Scratch> scratch(static_cast<std::size_t>(threads));
  std::vector<Eigen::VectorXd> acc(chunks, Eigen::VectorXd::Zero(n));
  const int r = rank_;
  // checked per block pair: a chunk is 1/16 of the whole sum (seconds for 1e5 points)
  const std::atomic<bool>* cancel = currentCancelFlag();
  parallelFor(chunks, threads, [&](std::size_t c, int w) {
    Scratch& sc = scratch[static_cast<std::size_t>(w)];
    Eigen::VectorXd& a = acc[c];
    const std::size_t p_begin = c * pairs.size() / chunks, p_end = (c + 1) * pairs.size() / chunks;
    for (std::size_t p = p_begin; p < p_end; ++p) {
      throwIfCancelled(cancel);
      const Eigen::Index i0 = pairs[p].first * B, j0 = pairs[p].second * B;
      const Eigen::Index ni = std::min(B, n - i0), nj = std::min(B, n - j0);
      // query form of block I: swap the last two columns of the reference form
      sc.q.resize(ni, r + 2);
      sc.q.leftCols(r) = data_aug_.block(i0, 0, ni, r);
      sc.q.col(r) = data_aug_.block(i0, r + 1, ni, 1);
      sc.q.col(r + 1).setOnes();
      sc.e.resize(ni, nj);
      sc.e.noalias() = sc.q * data_aug_.middleRows(j0, nj).transpose();
      expNonPositiveInPlace(sc.e.data(), static_cast<std::size_t>(sc.e.size()));
      if (group) {  // leave each point's own group out
        const std::vector<int>& g = *group;
        for (Eigen::Index i = 0; i < ni; ++i)
          for (Eigen::Index j = 0; j < nj; ++j)
            if (g[static_cast<std::size_t>(i0 + i)] == g[static_cast<std::size_t>(j0 + j)]) sc.e(i, j) = 0.0;
      }
      a.segment(i0, ni) += sc.e.rowwise().sum();
      if (i0 != j0) a.segment(j0, nj) += sc.e.colwise().sum().transpose();
    }
  });
  Eigen::VectorXd s = acc[0];
  for (std::size_t c = 1; c < chunks; ++c) s += acc[c];
  return s;
}

Eigen::VectorXd GaussianKde::evaluateSymmetric() const {
  const Eigen::VectorXd s = symmetricKernelSums(nullptr);
  Eigen::VectorXd out(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double log_s = s[i] >= kSafeSum
                             ? std::log(s[i])
                             : exactLogSums(data_aug_.row(i).data(), data_aug_, rank_).first;
    out[i] = log_s + log_norm_;
  }
  return out;
}

Eigen::VectorXd GaussianKde::logDensityAtData(Eigen::VectorXd* subsample_rel_error) const {
  if (dim_ == 0) throw std::invalid_argument("KDE: not fitted");
  if (!subsampled()) {
    if (subsample_rel_error) subsample_rel_error->setZero(static_cast<Eigen::Index>(n_data_));
    return evaluateSymmetric();
  }
  const Eigen::Index n = data_aug_.rows();
  RowMatrixXd aug(n, rank_ + 2);
  aug.leftCols(rank_) = data_aug_.leftCols(rank_);
  aug.col(rank_) = data_aug_.col(rank_ + 1);
  aug.col(rank_ + 1).setOnes();
  std::vector<Eigen::Index> self_pos(static_cast<std::size_t>(n), -1);
  for (std::size_t k = 0; k < ref_index_.size(); ++k)
    self_pos[static_cast<std::size_t>(ref_index_[k])] = static_cast<Eigen::Index>(k);
  return evaluate(aug, subsample_rel_error, self_pos.data());
}

Eigen::VectorXd GaussianKde::logDensityAtDataLeaveGroupOut(const std::vector<int>& group) const {
  if (dim_ == 0) throw std::invalid_argument("KDE: not fitted");
  const Eigen::Index n = data_aug_.rows();
  if (static_cast<Eigen::Index>(group.size()) != n)
    throw std::invalid_argument("KDE: " + std::to_string(group.size()) + " group ids for " + std::to_string(n) +
                                " data points");
  std::map<int, Eigen::Index> group_size;
  for (int g : group) ++group_size[g];
  for (const auto& [g, c] : group_size)
    if (c == n)
      throw std::invalid_argument("KDE: group " + std::to_string(g) + " holds every data point; nothing is left out");
  const Eigen::VectorXd sum = symmetricKernelSums(&group);
  const int r = rank_;
  // log_norm_ holds -log n; the left-out mean divides by n - n_g instead.
  const double log_n = std::log(static_cast<double>(n_ref_));
  Eigen::VectorXd out(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int g = group[static_cast<std::size_t>(i)];
    double log_s;
    if (sum[i] >= kSafeSum) {
      log_s = std::log(sum[i]);
    } else {  // far from every other group: explicit log-sum-exp over the other points
      double emax = -std::numeric_limits<double>::infinity();
      std::vector<double> e;
      e.reserve(static_cast<std::size_t>(n));
      const double* yq = data_aug_.row(i).data();
      for (Eigen::Index j = 0; j < n; ++j) {
        if (group[static_cast<std::size_t>(j)] == g) continue;
        const double* y = data_aug_.row(j).data();
        double d2 = 0.0;
        for (int k = 0; k < r; ++k) d2 += (yq[k] - y[k]) * (yq[k] - y[k]);
        e.push_back(-0.5 * d2);
        emax = std::max(emax, e.back());
      }
      double acc_s = 0.0;
      for (double v : e) acc_s += std::exp(v - emax);
      log_s = emax + std::log(acc_s);
    }
    out[i] = log_s + log_norm_ + log_n - std::log(static_cast<double>(n - group_size[g]));
  }
  return out;
}

}  // namespace treward::core
