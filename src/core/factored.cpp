#include "treward/core/factored.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "treward/core/reward_model.h"

namespace treward::core {

namespace {

// @p m with one factor z[i] removed (its power lowered by one, the index dropped at 0).
Monomial withoutFactor(const Monomial& m, int i) {
  Monomial r;
  for (std::size_t j = 0; j < m.index.size(); ++j) {
    if (m.index[j] == i) {
      if (m.power[j] > 1) {
        r.index.push_back(m.index[j]);
        r.power.push_back(static_cast<uint16_t>(m.power[j] - 1));
      }
    } else {
      r.index.push_back(m.index[j]);
      r.power.push_back(m.power[j]);
    }
  }
  return r;
}

bool contains(const Monomial& m, int i) {
  return std::find(m.index.begin(), m.index.end(), static_cast<uint16_t>(i)) != m.index.end();
}

// The signed term "w*rest" (or "w" for rest = 1) as it follows another term (" + " / " - ")
// or starts a sum ("-" or nothing).
void appendTerm(std::ostringstream& os, const FactoredTerm& t, const std::vector<std::string>& names,
                bool first) {
  const bool neg = t.weight < 0;  // as RewardModel::expression()
  if (first)
    os << (neg ? "-" : "");
  else
    os << (neg ? " - " : " + ");
  os << std::abs(t.weight);
  if (!t.rest.index.empty()) os << "*" << t.rest.expr(names);
}

}  // namespace

FactoredReward factorTerms(const std::vector<Monomial>& monomials, const Eigen::VectorXd& weights) {
  if (weights.size() != static_cast<Eigen::Index>(monomials.size()))
    throw std::invalid_argument("factorTerms: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(monomials.size()) + " monomials");
  FactoredReward f;
  std::vector<int> remaining(monomials.size());
  for (std::size_t k = 0; k < monomials.size(); ++k) remaining[k] = static_cast<int>(k);
  for (;;) {
    std::map<int, int> count;  // state index -> remaining terms containing it (ordered: ties -> lowest)
    for (int k : remaining)
      for (uint16_t i : monomials[static_cast<std::size_t>(k)].index) ++count[i];
    int best = -1, best_count = 0;
    for (const auto& [i, c] : count)
      if (c > best_count) {
        best = i;
        best_count = c;
      }
    if (best_count < 2) break;
    FactorGroup g;
    g.factor = best;
    std::vector<int> rest_terms;
    for (int k : remaining) {
      const Monomial& m = monomials[static_cast<std::size_t>(k)];
      if (contains(m, best))
        g.terms.push_back({weights[k], withoutFactor(m, best), k});
      else
        rest_terms.push_back(k);
    }
    f.groups.push_back(std::move(g));
    remaining = std::move(rest_terms);
  }
  for (int k : remaining) f.standalone.push_back({weights[k], monomials[static_cast<std::size_t>(k)], k});
  return f;
}

FactoredReward factorReward(const RewardModel& model) {
  return factorTerms(model.monomials(), model.weights());
}

std::vector<std::pair<double, Monomial>> expandFactored(const FactoredReward& f) {
  std::vector<std::pair<int, std::pair<double, Monomial>>> all;
  for (const FactorGroup& g : f.groups)
    for (const FactoredTerm& t : g.terms) {
      std::vector<int> factors = t.rest.factors();
      factors.push_back(g.factor);
      all.push_back({t.term, {t.weight, Monomial::fromFactors(std::move(factors))}});
    }
  for (const FactoredTerm& t : f.standalone) all.push_back({t.term, {t.weight, t.rest}});
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<double, Monomial>> out;
  out.reserve(all.size());
  for (auto& a : all) out.push_back(std::move(a.second));
  return out;
}

double evaluateFactored(const FactoredReward& f, const double* z) {
  double r = 0.0;
  for (const FactorGroup& g : f.groups) {
    double inner = 0.0;
    for (const FactoredTerm& t : g.terms) inner += t.weight * t.rest.evaluate(z);
    r += inner * z[g.factor];
  }
  for (const FactoredTerm& t : f.standalone) r += t.weight * t.rest.evaluate(z);
  return r;
}

std::string factoredExpression(const FactoredReward& f, const std::vector<std::string>& names,
                               int precision) {
  if (f.groups.empty() && f.standalone.empty()) return "0";
  std::ostringstream os;
  os << std::setprecision(precision);
  bool first = true;
  for (const FactorGroup& g : f.groups) {
    if (!first) os << " + ";
    os << "(";
    for (std::size_t j = 0; j < g.terms.size(); ++j) appendTerm(os, g.terms[j], names, j == 0);
    os << ") * "
       << (g.factor < static_cast<int>(names.size()) ? names[static_cast<std::size_t>(g.factor)]
                                                     : "s" + std::to_string(g.factor));
    first = false;
  }
  for (const FactoredTerm& t : f.standalone) {
    appendTerm(os, t, names, first);
    first = false;
  }
  return os.str();
}

}  // namespace treward::core
