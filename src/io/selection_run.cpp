#include "treward/io/selection_run.h"

#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

namespace treward::io {

// The math this layer reads and writes.
using namespace core;
namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::vector<std::string> resolveStateNames(const std::vector<std::string>& given,
                                           const std::vector<std::string>& from_messages,
                                           const std::vector<std::string>& from_config,
                                           std::size_t dim, const std::string& config_source) {
  const std::vector<std::string>* chosen = nullptr;
  std::string where;
  if (!given.empty()) {
    chosen = &given;
    where = "the given state_names";
  } else if (!from_messages.empty()) {
    chosen = &from_messages;
    where = "the names from the messages";
  } else if (!from_config.empty()) {
    chosen = &from_config;
    where = "state_names of " +
            (config_source.empty() ? std::string("the task config") : config_source);
  } else {
    return {};
  }
  if (chosen->size() != dim)
    throw std::invalid_argument(where + " has " + std::to_string(chosen->size()) +
                                " names but the states have " + std::to_string(dim) +
                                " dimensions (give matching state_names)");
  return *chosen;
}

SelectionRecord makeRecord(const SelectionResult& result,
                           const std::vector<StateTrajectory>& expert,
                           const SelectionConfig& config) {
  SelectionRecord r;
  r.model = result.model;
  r.scores = result.scores;
  r.mu_e = result.expert_feature_expectations;
  r.expectation = config.expectation;
  r.candidates_evaluated = result.candidates_evaluated;
  r.mode = config.mode;
  r.feature_scale = result.feature_scale;
  r.selection_frequency = result.term_frequency;
  const std::set<std::size_t> dropped(result.dropped_experts.begin(), result.dropped_experts.end());
  double total = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < expert.size(); ++i) {
    if (dropped.count(i)) continue;
    total += static_cast<double>(expert[i].rows());
    ++n;
  }
  r.expert_mean_length = n ? total / static_cast<double>(n) : 0.0;
  return r;
}

SelectionOutput runSelection(const std::vector<StateTrajectory>& expert,
                             const std::vector<StateTrajectory>& non_expert,
                             const std::vector<std::string>& state_names, const std::string& task,
                             const SelectionConfig& config,
                             const std::function<void(const std::string&)>& progress) {
  SelectionOutput out;
  out.result = selectFeatures(expert, non_expert, state_names, task, config, progress);
  out.record = makeRecord(out.result, expert, config);
  validateSelection(out.record);
  return out;
}

std::string scoresCsv(const SelectionResult& r) {
  std::vector<char> sel(r.candidates.size(), 0);
  for (int i : r.selected)
    if (i >= 0) sel.at(static_cast<std::size_t>(i)) = 1;  // -1: a manual non-candidate term
  const auto& names = r.model.stateNames();
  std::string out = "expr,F,p_value,selected\n";
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out += csvField(r.candidates[i].expr(names)) + "," + num(r.all_scores[k]) + "," +
           num(r.all_pvalues[k]) + "," + (sel[i] ? "1" : "0") + "\n";
  }
  return out;
}

std::string labelsCsv(const SelectionResult& r) {
  std::string out = "trajectory,expert,log_p\n";
  for (Eigen::Index i = 0; i < r.Y.size(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    out += std::to_string(r.row_source.at(u)) + "," + (r.row_is_expert.at(u) ? "1" : "0") + "," +
           num(r.Y[i]) + "\n";
  }
  return out;
}

std::string featuresCsv(const SelectionResult& r) {
  const auto& names = r.model.stateNames();
  std::string out;
  for (std::size_t j = 0; j < r.candidates.size(); ++j)
    out += (j ? "," : "") + csvField(r.candidates[j].expr(names));
  out += "\n";
  for (Eigen::Index i = 0; i < r.X.rows(); ++i) {
    for (Eigen::Index j = 0; j < r.X.cols(); ++j) {
      if (j) out += ",";
      out += num(r.X(i, j));
    }
    out += "\n";
  }
  return out;
}

std::string describeSelection(const SelectionRecord& rec) {
  std::ostringstream os;
  os << rec.model.numTerms() << " of " << rec.candidates_evaluated << " candidates selected (task "
     << (rec.model.task().empty() ? "-" : rec.model.task()) << ", expert mean length "
     << rec.expert_mean_length << " states, expectation " << toString(rec.expectation.kind) << "):";
  char buf[64];
  for (int k = 0; k < rec.model.numTerms(); ++k) {
    std::snprintf(buf, sizeof buf, "\n  %2d. F = %-12.6g mu_e = %-12.6g ", k + 1,
                  rec.scores[static_cast<std::size_t>(k)], rec.mu_e[k]);
    os << buf;
    if (!rec.selection_frequency.empty()) {
      const double f = rec.selection_frequency[static_cast<std::size_t>(k)];
      if (f >= 0)
        std::snprintf(buf, sizeof buf, "freq %4.2f  ", f);
      else
        std::snprintf(buf, sizeof buf, "freq  -    ");
      os << buf;
    }
    os << rec.model.termExpr(k);
  }
  return os.str();
}

}  // namespace treward::io
