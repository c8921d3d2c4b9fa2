#include "treward/core/reward_model.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace treward::core {

void validateRewardModelParts(const std::vector<std::string>& state_names,
                              const Normalizer& normalizer, const std::vector<Monomial>& monomials,
                              const Eigen::VectorXd& weights,
                              const std::vector<std::string>& term_exprs) {
  const int d = normalizer.dim();
  if (d < 1 || d > kMaxRewardStateDim)
    throw ModelPartError(-1, "normalizer", "state dimension " + std::to_string(d) +
                                               " is out of range 1.." +
                                               std::to_string(kMaxRewardStateDim));
  if (!state_names.empty() && static_cast<int>(state_names.size()) != d)
    throw ModelPartError(-1, "state_names", std::to_string(state_names.size()) +
                                                " state names for " + std::to_string(d) +
                                                " state dimensions");
  const std::vector<std::string> names = state_names.empty() ? defaultStateNames(d) : state_names;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string field = "state_names[" + std::to_string(i) + "]";
    const std::string& n = names[i];
    if (n.empty()) throw ModelPartError(-1, field, field + " is empty");
    if (n.find_first_of("*^+- \t") != std::string::npos)
      throw ModelPartError(-1, field, field + " = '" + n + "' contains one of '*^+- '");
    if (!seen.insert(n).second)
      throw ModelPartError(-1, field, "state name '" + n + "' is repeated");
  }
  if (weights.size() != static_cast<Eigen::Index>(monomials.size()))
    throw ModelPartError(-1, "weights", std::to_string(weights.size()) + " weights for " +
                                            std::to_string(monomials.size()) + " terms");
  if (!term_exprs.empty() && term_exprs.size() != monomials.size())
    throw ModelPartError(-1, "expr", std::to_string(term_exprs.size()) + " expressions for " +
                                         std::to_string(monomials.size()) + " terms");
  std::map<std::pair<std::vector<uint16_t>, std::vector<uint16_t>>, std::size_t> first;
  for (std::size_t k = 0; k < monomials.size(); ++k) {
    const Monomial& m = monomials[k];
    const int t = static_cast<int>(k);
    const std::string given = term_exprs.empty() ? std::string() : term_exprs[k];
    // The term as its sender wrote it, else as index/power read (only when they pair up).
    const std::string shown = !given.empty() ? given
                              : m.index.size() == m.power.size() ? m.expr(names)
                                                                 : std::string();
    const std::string brief = shown.size() > 80 ? shown.substr(0, 77) + "..." : shown;
    const std::string term = "term " + std::to_string(k) + (brief.empty() ? "" : " (" + brief + ")");
    try {
      validateMonomial(m, d);
    } catch (const ModelPartError& e) {
      throw ModelPartError(t, e.field(), term + ": " + e.what());
    }
    if (!std::isfinite(weights[static_cast<Eigen::Index>(k)]))
      throw ModelPartError(t, "weight", term + ": weight is not finite");
    if (!given.empty()) {
      Monomial parsed;
      try {
        parsed = parseMonomial(given, names);
      } catch (const std::invalid_argument& e) {
        throw ModelPartError(t, "expr", term + ": expr does not parse: " + e.what());
      }
      if (parsed != m)
        throw ModelPartError(t, "expr", term + ": expr '" + given +
                                            "' does not match index/power (" + m.expr(names) + ")");
    }
    const auto [it, inserted] = first.emplace(std::make_pair(m.index, m.power), k);
    if (!inserted)
      throw ModelPartError(t, "", term + " is repeated (same monomial as term " +
                                      std::to_string(it->second) + ")");
  }
}

RewardModel::RewardModel(std::string task, std::vector<std::string> state_names,
                         Normalizer normalizer, std::vector<Monomial> monomials,
                         Eigen::VectorXd weights, const std::vector<std::string>& term_exprs)
    : task_(std::move(task)),
      state_names_(std::move(state_names)),
      normalizer_(std::move(normalizer)),
      monomials_(std::move(monomials)) {
  validateRewardModelParts(state_names_, normalizer_, monomials_, weights, term_exprs);
  if (state_names_.empty()) state_names_ = defaultStateNames(normalizer_.dim());
  evaluator_ = FeatureEvaluator(monomials_, normalizer_.dim());
  weights_ = std::move(weights);
}

void RewardModel::setWeights(const Eigen::VectorXd& weights) {
  if (weights.size() != numTerms())
    throw std::invalid_argument("reward model: " + std::to_string(weights.size()) +
                                " weights for " + std::to_string(numTerms()) + " terms");
  for (int k = 0; k < weights.size(); ++k)
    if (!std::isfinite(weights[k]))
      throw std::invalid_argument("reward model: weight of term " + std::to_string(k) +
                                  " is not finite");
  weights_ = weights;
}

namespace {
thread_local std::vector<double> tl_z;
thread_local std::vector<double> tl_phi;
}  // namespace

void RewardModel::featuresOf(const double* s, double* phi) const {
  auto& z = tl_z;
  if (z.size() < static_cast<std::size_t>(dim())) z.resize(dim());
  normalizer_.apply(s, z.data());
  evaluator_.evaluate(z.data(), phi);
}

double RewardModel::evaluate(const double* s) const {
  auto& phi = tl_phi;
  if (phi.size() < static_cast<std::size_t>(numTerms())) phi.resize(numTerms());
  featuresOf(s, phi.data());
  double r = 0.0;
  for (int k = 0; k < numTerms(); ++k) r += weights_[k] * phi[k];
  return r;
}

double RewardModel::evaluate(const Eigen::Ref<const Eigen::VectorXd>& s) const {
  if (s.size() != dim())
    throw std::invalid_argument("reward model: state has " + std::to_string(s.size()) +
                                " values, expected " + std::to_string(dim()));
  const Eigen::VectorXd copy = s;  // Ref may be strided
  return evaluate(copy.data());
}

double RewardModel::evaluateTerms(const double* s, double* term_values) const {
  featuresOf(s, term_values);
  double r = 0.0;
  for (int k = 0; k < numTerms(); ++k) {
    term_values[k] *= weights_[k];
    r += term_values[k];
  }
  return r;
}

void RewardModel::featuresBatch(const Eigen::Ref<const RowMatrixXd>& states,
                                Eigen::MatrixXd& phi) const {
  RowMatrixXd z;
  normalizer_.applyRows(states, z);
  evaluator_.evaluateBatch(z, phi);
}

Eigen::VectorXd RewardModel::evaluateBatch(const Eigen::Ref<const RowMatrixXd>& states) const {
  Eigen::MatrixXd phi;
  featuresBatch(states, phi);
  return phi * weights_;
}

std::string RewardModel::termExpr(int k) const { return monomials_.at(k).expr(state_names_); }

std::string RewardModel::expression(int precision) const {
  if (monomials_.empty()) return "0";
  std::ostringstream os;
  os << std::setprecision(precision);
  for (int k = 0; k < numTerms(); ++k) {
    const double w = weights_[k];
    if (k == 0)
      os << (w < 0 ? "-" : "");
    else
      os << (w < 0 ? " - " : " + ");
    os << std::abs(w) << "*" << termExpr(k);
  }
  return os.str();
}

int RewardModel::findTerm(const std::string& expr) const {
  const Monomial m = parseMonomial(expr, state_names_);
  for (int k = 0; k < numTerms(); ++k)
    if (monomials_[k] == m) return k;
  return -1;
}

std::string RewardModel::amend(const Amendment& a) {
  const bool by_index = !a.index.empty(), by_expr = !a.expr.empty();
  const bool set_w = !a.weight.empty(), scale_w = !a.scale.empty();
  if (!by_index && !by_expr && !set_w && !scale_w)
    throw std::invalid_argument("empty request: give index[] or expr[], and weight[] or scale[]");
  if (by_index == by_expr)
    throw std::invalid_argument(by_index ? "give index[] or expr[], not both"
                                         : "no term addressed: give index[] or expr[]");
  if (set_w == scale_w)
    throw std::invalid_argument(set_w ? "give weight[] or scale[], not both"
                                      : "no new value: give weight[] or scale[]");
  const std::size_t n = by_index ? a.index.size() : a.expr.size();
  const std::vector<double>& vals = set_w ? a.weight : a.scale;
  if (vals.size() != n)
    throw std::invalid_argument(std::string(by_index ? "index[]" : "expr[]") + " has " +
                                std::to_string(n) + " entries but " +
                                (set_w ? "weight[]" : "scale[]") + " has " +
                                std::to_string(vals.size()));
  std::vector<int> terms(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (by_index) {
      if (a.index[i] >= static_cast<uint32_t>(numTerms()))
        throw std::invalid_argument("index[" + std::to_string(i) + "] = " +
                                    std::to_string(a.index[i]) + " is out of range (model has " +
                                    std::to_string(numTerms()) + " terms, 0.." +
                                    std::to_string(numTerms() - 1) + ")");
      terms[i] = static_cast<int>(a.index[i]);
    } else {
      int k;
      try {
        k = findTerm(a.expr[i]);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("expr[" + std::to_string(i) + "]: " + e.what());
      }
      if (k < 0)
        throw std::invalid_argument("expr[" + std::to_string(i) + "] = '" + a.expr[i] +
                                    "' is not a term of the model (terms: " +
                                    [this] {
                                      std::string t;
                                      for (int j = 0; j < numTerms(); ++j)
                                        t += (j ? ", " : "") + termExpr(j);
                                      return t;
                                    }() + ")");
      terms[i] = k;
    }
    if (!std::isfinite(vals[i]))
      throw std::invalid_argument(std::string(set_w ? "weight[" : "scale[") + std::to_string(i) +
                                  "] is not finite");
    for (std::size_t j = 0; j < i; ++j)
      if (terms[j] == terms[i])
        throw std::invalid_argument("term " + std::to_string(terms[i]) + " (" +
                                    termExpr(terms[i]) + ") is addressed twice");
  }
  Eigen::VectorXd w = weights_;
  std::ostringstream msg;
  msg << std::setprecision(6);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = terms[i];
    const double before = w[k];
    w[k] = set_w ? vals[i] : w[k] * vals[i];
    if (!std::isfinite(w[k]))
      throw std::invalid_argument("new weight of term " + std::to_string(k) + " is not finite");
    msg << (i ? "; " : "") << termExpr(k) << ": " << before << " -> " << w[k];
  }
  weights_ = w;
  return msg.str();
}

}  // namespace treward::core
