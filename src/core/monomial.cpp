#include "treward/core/monomial.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace treward::core {

int Monomial::degree() const {
  int d = 0;
  for (auto p : power) d += p;
  return d;
}

Monomial Monomial::fromFactors(std::vector<int> factors) {
  if (factors.empty()) throw std::invalid_argument("monomial: no factors");
  std::sort(factors.begin(), factors.end());
  Monomial m;
  for (int f : factors) {
    if (f < 0 || f > 65535) throw std::invalid_argument("monomial: index " + std::to_string(f) +
                                                        " out of range");
    if (!m.index.empty() && m.index.back() == f) {
      ++m.power.back();
    } else {
      m.index.push_back(static_cast<uint16_t>(f));
      m.power.push_back(1);
    }
  }
  return m;
}

std::vector<int> Monomial::factors() const {
  std::vector<int> f;
  for (std::size_t j = 0; j < index.size(); ++j)
    for (int p = 0; p < power[j]; ++p) f.push_back(index[j]);
  return f;
}

std::string Monomial::expr(const std::vector<std::string>& names) const {
  std::string out;
  for (std::size_t j = 0; j < index.size(); ++j) {
    if (j) out += '*';
    const int i = index[j];
    out += i < static_cast<int>(names.size()) ? names[i] : "s" + std::to_string(i);
    if (power[j] > 1) out += "^" + std::to_string(power[j]);
  }
  return out;
}

double Monomial::evaluate(const double* z) const {
  double v = 1.0;
  for (std::size_t j = 0; j < index.size(); ++j) {
    const double x = z[index[j]];
    for (int p = 0; p < power[j]; ++p) v *= x;
  }
  return v;
}

void validateMonomial(const Monomial& m, int dim) {
  if (m.index.empty()) throw ModelPartError(-1, "index", "index[] is empty (no factors)");
  if (m.index.size() != m.power.size())
    throw ModelPartError(-1, "power", "index[] has " + std::to_string(m.index.size()) +
                                          " entries but power[] has " +
                                          std::to_string(m.power.size()));
  int degree = 0;
  for (std::size_t j = 0; j < m.index.size(); ++j) {
    const std::string ij = "index[" + std::to_string(j) + "]";
    const std::string pj = "power[" + std::to_string(j) + "]";
    if (m.index[j] >= dim)
      throw ModelPartError(-1, ij, ij + " = " + std::to_string(m.index[j]) +
                                       " is out of range for " + std::to_string(dim) +
                                       " state dimensions");
    if (j > 0 && m.index[j] == m.index[j - 1])
      throw ModelPartError(-1, ij, ij + " = " + std::to_string(m.index[j]) +
                                       " repeats index[" + std::to_string(j - 1) +
                                       "] (give each index once, with its total power)");
    if (j > 0 && m.index[j] < m.index[j - 1])
      throw ModelPartError(-1, ij, "index[] must be strictly increasing (" + ij + " = " +
                                       std::to_string(m.index[j]) + " after " +
                                       std::to_string(m.index[j - 1]) + ")");
    if (m.power[j] < 1 || m.power[j] > kMaxMonomialPower)
      throw ModelPartError(-1, pj, pj + " = " + std::to_string(m.power[j]) +
                                       " is out of range 1.." + std::to_string(kMaxMonomialPower));
    degree += m.power[j];
  }
  if (degree > kMaxMonomialDegree)
    throw ModelPartError(-1, "power", "total degree " + std::to_string(degree) +
                                          " is larger than " + std::to_string(kMaxMonomialDegree));
}

std::vector<std::string> defaultStateNames(int dim) {
  std::vector<std::string> n;
  for (int i = 0; i < dim; ++i) n.push_back("s" + std::to_string(i));
  return n;
}

namespace {
std::string trim(const std::string& s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) out.push_back(c);
  return out;
}

// The decimal number @p digits (digits only, non-empty), or @p max + 1 when it is larger than
// @p max (no overflow, whatever its length).
long boundedNumber(const std::string& digits, long max) {
  long v = 0;
  for (char c : digits) {
    v = 10 * v + (c - '0');
    if (v > max) return max + 1;
  }
  return v;
}

bool allDigits(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// Largest s<i> index: Monomial stores indices as uint16.
constexpr long kMaxParsedIndex = 65535;

bool parseIndexName(const std::string& tok, int& idx) {
  // "s12" or "z12"
  if (tok.size() < 2 || (tok[0] != 's' && tok[0] != 'z')) return false;
  const std::string digits = tok.substr(1);
  if (!allDigits(digits)) return false;
  const long v = boundedNumber(digits, kMaxParsedIndex);
  if (v > kMaxParsedIndex)
    throw std::invalid_argument("index " + digits + " in '" + tok + "' is too large (at most " +
                                std::to_string(kMaxParsedIndex) + ")");
  idx = static_cast<int>(v);
  return true;
}
}  // namespace

Monomial parseMonomial(const std::string& text, const std::vector<std::string>& names) {
  const std::string t = trim(text);
  if (t.empty()) throw std::invalid_argument("empty monomial expression");
  std::vector<int> factors;
  std::size_t start = 0;
  while (start <= t.size()) {
    const std::size_t end = std::min(t.find('*', start), t.size());
    const std::string part = t.substr(start, end - start);
    if (part.empty())
      throw std::invalid_argument("malformed monomial '" + text + "': empty factor");
    std::string base = part;
    int pw = 1;
    const std::size_t caret = part.find('^');
    if (caret != std::string::npos) {
      base = part.substr(0, caret);
      const std::string e = part.substr(caret + 1);
      if (!allDigits(e))
        throw std::invalid_argument("malformed exponent in '" + part + "' of '" + text + "'");
      const long v = boundedNumber(e, kMaxMonomialPower);
      if (v > kMaxMonomialPower)
        throw std::invalid_argument("exponent " + e + " in '" + part + "' is too large (at most " +
                                    std::to_string(kMaxMonomialPower) + ")");
      pw = static_cast<int>(v);
      if (pw < 1)
        throw std::invalid_argument("exponent in '" + part + "' must be between 1 and " +
                                    std::to_string(kMaxMonomialPower));
    }
    int idx = -1;
    const auto it = std::find(names.begin(), names.end(), base);
    if (it != names.end()) {
      idx = static_cast<int>(it - names.begin());
    } else if (parseIndexName(base, idx)) {
      if (!names.empty() && idx >= static_cast<int>(names.size()))
        throw std::invalid_argument("'" + base + "' is out of range for " +
                                    std::to_string(names.size()) + " state dimensions");
    } else {
      std::string known;
      for (std::size_t i = 0; i < names.size() && i < 40; ++i) known += (i ? ", " : "") + names[i];
      throw std::invalid_argument("unknown state name '" + base + "' in '" + text +
                                  "' (known: " + known + ", or s<i>)");
    }
    if (static_cast<int>(factors.size()) + pw > kMaxMonomialDegree)
      throw std::invalid_argument("degree of '" + text + "' is larger than " +
                                  std::to_string(kMaxMonomialDegree));
    for (int p = 0; p < pw; ++p) factors.push_back(idx);
    if (end == t.size()) break;
    start = end + 1;
  }
  return Monomial::fromFactors(factors);
}

std::size_t candidateCount(int dim, int max_degree) {
  // sum_{k=1..D} C(dim + k - 1, k), saturated: callers compare it with a limit
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  std::size_t total = 0;
  for (int k = 1; k <= max_degree; ++k) {
    double c = 1.0;
    for (int i = 1; i <= k; ++i) c = c * (dim + i - 1) / i;
    if (!(c < 9.0e18) || total > kMax - static_cast<std::size_t>(std::llround(c))) return kMax;
    total += static_cast<std::size_t>(std::llround(c));
  }
  return total;
}

std::vector<Monomial> candidateMonomials(int dim, int max_degree) {
  if (dim < 1) throw std::invalid_argument("candidate monomials need dim >= 1");
  // Bound the dimension, not only the count: see kMaxSelectionDim (d x d KDE covariances).
  if (dim > kMaxSelectionDim)
    throw std::invalid_argument("feature selection supports at most " +
                                std::to_string(kMaxSelectionDim) + " state dimensions, got " +
                                std::to_string(dim) +
                                " (its KDEs hold a dense d x d covariance; select on a subset "
                                "of the state)");
  if (max_degree < 1) throw std::invalid_argument("candidate monomials need max_degree >= 1");
  std::vector<Monomial> out;
  out.reserve(candidateCount(dim, max_degree));
  for (int deg = 1; deg <= max_degree; ++deg) {
    std::vector<int> f(deg, 0);  // non-decreasing index tuple, lexicographic enumeration
    while (true) {
      out.push_back(Monomial::fromFactors(f));
      int pos = deg - 1;
      while (pos >= 0 && f[pos] == dim - 1) --pos;
      if (pos < 0) break;
      ++f[pos];
      for (int q = pos + 1; q < deg; ++q) f[q] = f[pos];
    }
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// FeatureEvaluator
// ------------------------------------------------------------------------------------------

FeatureEvaluator::FeatureEvaluator(const std::vector<Monomial>& monomials, int dim) : dim_(dim) {
  num_features_ = static_cast<int>(monomials.size());
  std::map<std::pair<int, int>, int> child;  // (parent node, var) -> node
  feature_node_.resize(monomials.size());
  for (std::size_t k = 0; k < monomials.size(); ++k) {
    try {
      validateMonomial(monomials[k], dim);
    } catch (const ModelPartError& e) {
      throw ModelPartError(static_cast<int>(k), e.field(), "term " + std::to_string(k) + ": " + e.what());
    }
    int node = -1;
    for (int var : monomials[k].factors()) {
      const auto key = std::make_pair(node, var);
      auto it = child.find(key);
      if (it == child.end()) {
        nodes_.push_back({node, var, -1});
        it = child.emplace(key, static_cast<int>(nodes_.size()) - 1).first;
      }
      node = it->second;
    }
    feature_node_[k] = node;
    if (nodes_[node].slot < 0) nodes_[node].slot = static_cast<int>(k);
  }
}

namespace {
thread_local std::vector<double> tl_scalar_scratch;
thread_local Eigen::MatrixXd tl_batch_scratch;
}  // namespace

void FeatureEvaluator::evaluate(const double* z, double* phi) const {
  auto& v = tl_scalar_scratch;
  if (v.size() < nodes_.size()) v.resize(nodes_.size());
  const std::size_t n = nodes_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Node& nd = nodes_[i];
    v[i] = nd.parent < 0 ? z[nd.var] : v[nd.parent] * z[nd.var];
  }
  for (int k = 0; k < num_features_; ++k) phi[k] = v[feature_node_[k]];
}

const Eigen::MatrixXd& FeatureEvaluator::nodeValues(const Eigen::Ref<const RowMatrixXd>& z) const {
  if (z.cols() != dim_)
    throw std::invalid_argument("feature evaluator: states have " + std::to_string(z.cols()) +
                                " columns, expected " + std::to_string(dim_));
  const Eigen::Index n = z.rows();
  // Columns 0..dim-1: a column-major copy of z; then one column per prefix-tree node.
  Eigen::MatrixXd& scratch = tl_batch_scratch;
  const Eigen::Index need_cols = dim_ + static_cast<Eigen::Index>(nodes_.size());
  if (scratch.rows() != n || scratch.cols() < need_cols) scratch.resize(n, need_cols);
  scratch.leftCols(dim_) = z;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& nd = nodes_[i];
    auto out = scratch.col(dim_ + static_cast<Eigen::Index>(i));
    if (nd.parent < 0)
      out = scratch.col(nd.var);
    else
      out.array() = scratch.col(dim_ + nd.parent).array() * scratch.col(nd.var).array();
  }
  return scratch;
}

void FeatureEvaluator::evaluateBatch(const Eigen::Ref<const RowMatrixXd>& z,
                                     Eigen::MatrixXd& phi) const {
  const Eigen::MatrixXd& v = nodeValues(z);
  phi.resize(z.rows(), num_features_);
  for (int k = 0; k < num_features_; ++k) phi.col(k) = v.col(dim_ + feature_node_[k]);
}

void FeatureEvaluator::accumulateBatch(const Eigen::Ref<const RowMatrixXd>& z, const double* w,
                                       double* sums) const {
  const Eigen::MatrixXd& v = nodeValues(z);
  if (w) {
    const Eigen::Map<const Eigen::VectorXd> wv(w, z.rows());
    for (int k = 0; k < num_features_; ++k) sums[k] += v.col(dim_ + feature_node_[k]).dot(wv);
  } else {
    for (int k = 0; k < num_features_; ++k) sums[k] += v.col(dim_ + feature_node_[k]).sum();
  }
}

}  // namespace treward::core
