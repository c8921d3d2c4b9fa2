#include "treward/learn/run_dir.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <system_error>

#include <yaml-cpp/yaml.h>

#include "treward/io/config.h"
#include "treward/io/files.h"

namespace treward::learn {
namespace fs = std::filesystem;

std::string run_files::rewardIter(int i) {
  char b[32];
  std::snprintf(b, sizeof b, "reward_iter_%03d.yaml", i);
  return b;
}

bool run_files::isEvaluation(const std::string& name) {
  static const std::regex evaluation(R"(evaluation.*\.yaml)");
  return std::regex_match(name, evaluation);
}

bool run_files::isRunOutput(const std::string& name) {
  static const std::vector<std::string> fixed = {
      kReward,   kMetrics,    kFeatureExpectations, kPolicy,        kInputs,        kSettings,
      kSelection, kInduction, kStatus,              kProgress,      kCheckpoint,    kDiscriminator,
      kDiscriminatorYaml, kDiscriminatorCsv, kRobotDescription, kDemos, kKept, kPolicyLast, kLastEvaluation};
  static const std::regex iter(R"(reward_iter_[0-9]+\.yaml)");
  return std::find(fixed.begin(), fixed.end(), name) != fixed.end() || std::regex_match(name, iter) ||
         isEvaluation(name);
}

void writeRunDemos(const std::string& dir, const std::string& bag, const std::string& non_expert_bag) {
  if (bag.empty()) return;
  YAML::Emitter y;
  y << YAML::Comment("treward learn: the demonstrations of this run (treward evaluate --run reads them)");
  y << YAML::BeginMap << YAML::Key << "bag" << YAML::Value << io::absolutePath(bag);
  if (!non_expert_bag.empty()) y << YAML::Key << "non_expert_bag" << YAML::Value << io::absolutePath(non_expert_bag);
  y << YAML::EndMap;
  io::writeFileAtomic(dir + "/" + run_files::kDemos, std::string(y.c_str()) + "\n");
}

std::vector<std::string> previousRunOutputs(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (run_files::isRunOutput(name)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void prepareRunDir(const std::string& dir, RunDirPolicy policy, const std::string& how_to_resume,
                   const std::string& how_to_overwrite) {
  const std::vector<std::string> old = previousRunOutputs(dir);
  if (policy == RunDirPolicy::Fresh && !old.empty()) {
    std::size_t iters = 0;
    std::string listed;
    for (const auto& n : old) {
      if (n.rfind("reward_iter_", 0) == 0) {
        ++iters;
        continue;
      }
      listed += (listed.empty() ? "" : ", ") + n + (n == "checkpoint" ? "/" : "");
    }
    if (iters) listed += (listed.empty() ? "" : ", ") + std::to_string(iters) + " reward_iter_*.yaml";
    throw std::runtime_error("run directory " + dir + " holds a previous run (" + listed + "): " +
                             how_to_resume + " continues it, " + how_to_overwrite +
                             " replaces it, or choose another run directory");
  }
  if (policy == RunDirPolicy::Overwrite) {
    for (const auto& n : old) {
      std::error_code ec;
      fs::remove_all(fs::path(dir) / n, ec);
      if (ec)
        throw std::runtime_error("cannot remove " + (fs::path(dir) / n).string() +
                                 " of the previous run: " + ec.message());
    }
  }
  io::makeDirectories(dir);
}

std::string staleEvaluationWarning(const std::string& dir, int completed, int iterations) {
  if (completed >= iterations) return "";
  std::string names;
  int n = 0;
  for (const auto& f : previousRunOutputs(dir)) {
    if (!run_files::isEvaluation(f)) continue;
    names += (names.empty() ? "" : ", ") + (fs::path(dir) / f).string();
    ++n;
  }
  if (n == 0) return "";
  return names + (n == 1 ? " evaluates" : " evaluate") + " the policy of iteration " + std::to_string(completed) +
         ", which this resume trains on to iteration " + std::to_string(iterations) + "; " +
         (n == 1 ? "it is" : "they are") + " kept as " + (n == 1 ? "it is" : "they are") +
         ": once the run ends, evaluate again (treward evaluate --run " + dir + " --bag B.bag --out " +
         (fs::path(dir) / run_files::kEvaluation).string() + ")";
}

void writeRunStatus(const std::string& dir, const RunStatus& s) {
  char when[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
  YAML::Emitter y;
  y << YAML::Comment("treward run status (irl_learner, treward learn)");
  y << YAML::BeginMap;
  y << YAML::Key << "state" << YAML::Value << s.state;
  y << YAML::Key << "message" << YAML::Value << YAML::DoubleQuoted << s.message;
  y << YAML::Key << "completed_iterations" << YAML::Value << s.completed_iterations;
  y << YAML::Key << "iterations" << YAML::Value << s.iterations;
  if (!s.run_id.empty()) y << YAML::Key << "run_id" << YAML::Value << YAML::DoubleQuoted << s.run_id;
  if (!s.verdict.empty()) {
    y << YAML::Key << "verdict" << YAML::Value << s.verdict;
    y << YAML::Key << "verdict_summary" << YAML::Value << YAML::DoubleQuoted << s.verdict_summary;
  }
  y << YAML::Key << "updated" << YAML::Value << when;
  y << YAML::EndMap;
  const std::string text = std::string(y.c_str()) + "\n";
  io::writeFileAtomic(dir + "/" + run_files::kStatus, text);
}

RunStatus readRunStatus(const std::string& dir) {
  const std::string path = dir + "/" + run_files::kStatus;
  try {
    const YAML::Node n = io::config::parseText(io::readFile(path), path);
    RunStatus s;
    s.state = io::config::readString(io::config::require(n, "state", ""), "state");
    if (n["message"]) s.message = io::config::readString(n["message"], "message");
    if (n["completed_iterations"])
      s.completed_iterations = io::config::readInt(n["completed_iterations"], "completed_iterations", 0);
    if (n["iterations"]) s.iterations = io::config::readInt(n["iterations"], "iterations", 0);
    if (n["run_id"]) s.run_id = io::config::readString(n["run_id"], "run_id");
    if (n["verdict"]) s.verdict = io::config::readString(n["verdict"], "verdict");
    if (n["verdict_summary"]) s.verdict_summary = io::config::readString(n["verdict_summary"], "verdict_summary");
    return s;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": malformed run status: " + e.what());
  }
}

}  // namespace treward::learn
