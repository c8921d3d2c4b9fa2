#include "treward/ros/selection_pipeline.h"
#include "treward/ros/robot_bag.h"
#include "treward/sim/robot.h"

#include "treward/core/io.h"
#include "treward/core/package_paths.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace treward::pipeline {
namespace {

using core::fileExists;

bool plainName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(),
                                   [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

bool hasTopic(const std::vector<bagio::BagTopic>& topics, const std::string& t) {
  return std::any_of(topics.begin(), topics.end(),
                     [&](const bagio::BagTopic& b) { return b.topic == t; });
}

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

std::string defaultTaskConfigPath(const std::string& task) {
  // A task given as a task file's path is its own task file.
  if (!plainName(task)) return fileExists(task) ? task : "";
  return core::findPackageFile("config/tasks/" + task + ".yaml");
}

TaskFile loadTaskSettings(const std::string& task, const std::string& config_path) {
  TaskFile s;
  s.task = task;
  s.config_path = config_path.empty() ? defaultTaskConfigPath(task) : config_path;
  if (s.config_path.empty()) return s;  // defaults
  if (!fileExists(s.config_path))
    throw std::invalid_argument(s.config_path + ": cannot read the task config file");
  s.selection = core::SelectionConfig::fromTaskFile(s.config_path);
  s.state_names = core::loadTaskStateNames(s.config_path);
  return s;
}

Demos loadDemos(const DemoSource& source) {
  if (source.bag.empty()) throw std::invalid_argument("no bag given");
  Demos d;
  d.topics = bagio::listTopics(source.bag);
  if (d.topics.empty()) throw std::runtime_error(source.bag + ": the bag is empty (no messages)");
  std::string topic = source.topic;
  if (topic.empty() && !source.task.empty() && !hasTopic(d.topics, "/" + source.task + "/state")) {
    // A bag of the robot's own topics (JointState + tf / odometry), mapped onto its model.
    std::shared_ptr<const sim::RobotSpec> robot;
    bool has_task_file = true;
    try {
      sim::findTaskFile(source.task);
    } catch (const std::invalid_argument&) {
      has_task_file = false;  // a task without a task file: its bag can only hold treward/State (below)
    }
    if (has_task_file) robot = sim::loadRobot(source.task);  // a bad robot: section is reported
    const bool has_states = std::any_of(d.topics.begin(), d.topics.end(), [](const bagio::BagTopic& t) {
      return t.datatype == "treward/State" && t.topic.find("non_expert") == std::string::npos;
    });
    if (robot && !has_states && hasTopic(d.topics, robot->bag.joint_states)) {
      bagio::RobotBagOptions ro;
      ro.max_trajectories = source.read.max_trajectories;
      ro.min_trajectories = 3;
      d.expert = bagio::readRobotTrajectories(source.bag, source.task, ro, &d.warning);
      if (!source.non_expert_bag.empty()) {
        bagio::RobotBagOptions no;
        no.min_trajectories = 1;
        std::string w;
        d.non_expert = bagio::readRobotTrajectories(source.non_expert_bag, source.task, no, &w);
        if (!w.empty()) d.warning += (d.warning.empty() ? "" : "; ") + w;
      }
      return d;  // a robot's own bag has one /joint_states: non-expert states come from a second bag
    }
  }
  if (topic.empty()) {
    const std::string task_topic = "/" + source.task + "/state";
    if (!source.task.empty() && hasTopic(d.topics, task_topic)) {
      topic = task_topic;
    } else {
      std::vector<std::string> state_topics;
      for (const auto& t : d.topics)
        if (t.datatype == "treward/State" && t.topic.find("non_expert") == std::string::npos)
          state_topics.push_back(t.topic);
      if (state_topics.size() != 1)
        throw std::runtime_error(
            source.bag + ": cannot choose the expert topic (" +
            (source.task.empty() ? std::string("no task given") : "no " + task_topic) + ", " +
            std::to_string(state_topics.size()) +
            " treward/State topics); give the topic. The bag's topics:\n" +
            bagio::describeTopics(d.topics));
      topic = state_topics.front();
    }
  }
  if (!source.non_expert_bag.empty())
    throw std::invalid_argument("a non-expert bag (" + source.non_expert_bag + ") is for robot bags of /joint_states; "
                                "the expert topic " + topic + " is not one: give the non-expert topic instead");
  bagio::BagReadOptions opt = source.read;
  opt.topic = topic;
  opt.min_trajectories = 3;
  d.expert = bagio::readTrajectories(source.bag, opt);

  std::string non = source.non_expert_topic;
  if (non.empty()) {
    std::vector<std::string> cands;
    if (!source.task.empty()) cands.push_back("/" + source.task + "/non_expert_state");
    const std::string suffix = "/state";
    if (topic.size() > suffix.size() &&
        topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) == 0)
      cands.push_back(topic.substr(0, topic.size() - suffix.size()) + "/non_expert_state");
    for (const auto& c : cands)
      if (c != topic && hasTopic(d.topics, c)) {
        non = c;
        break;
      }
  }
  // The conventional name is optional: absent from the bag = no non-expert trajectories.
  if (!source.task.empty() && non == "/" + source.task + "/non_expert_state" &&
      !hasTopic(d.topics, non))
    non.clear();
  if (!non.empty() && non != "none") {
    if (non == topic)
      throw std::invalid_argument("the non-expert topic is the expert topic " + topic);
    bagio::BagReadOptions nopt = source.read;
    nopt.topic = non;
    nopt.min_trajectories = 1;
    d.non_expert = bagio::readTrajectories(source.bag, nopt);
    if (d.non_expert.dim() != d.expert.dim())
      throw std::runtime_error(
          source.bag + ": non-expert topic " + non + " has " + std::to_string(d.non_expert.dim()) +
          "-dimensional states, expert topic " + topic + " has " + std::to_string(d.expert.dim()));
    if (!d.expert.state_names.empty() && d.non_expert.state_names != d.expert.state_names)
      throw std::runtime_error(source.bag + ": non-expert topic " + non +
                               " gives other state names than expert topic " + topic);
  }
  return d;
}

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

std::vector<StateTrajectory> loadExpertTrajectories(DemoSource source) {
  source.non_expert_topic = "none";
  return loadDemos(source).expert.trajectories;
}

core::SelectionRecord makeRecord(const core::SelectionResult& result,
                                 const std::vector<StateTrajectory>& expert,
                                 const core::SelectionConfig& config) {
  core::SelectionRecord r;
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
                             const core::SelectionConfig& config,
                             const std::function<void(const std::string&)>& progress) {
  SelectionOutput out;
  out.result = core::selectFeatures(expert, non_expert, state_names, task, config, progress);
  out.record = makeRecord(out.result, expert, config);
  core::validateSelection(out.record);
  return out;
}

std::string scoresCsv(const core::SelectionResult& r) {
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

std::string labelsCsv(const core::SelectionResult& r) {
  std::string out = "trajectory,expert,log_p\n";
  for (Eigen::Index i = 0; i < r.Y.size(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    out += std::to_string(r.row_source.at(u)) + "," + (r.row_is_expert.at(u) ? "1" : "0") + "," +
           num(r.Y[i]) + "\n";
  }
  return out;
}

std::string featuresCsv(const core::SelectionResult& r) {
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

std::string describeSelection(const core::SelectionRecord& rec) {
  std::ostringstream os;
  os << rec.model.numTerms() << " of " << rec.candidates_evaluated << " candidates selected (task "
     << (rec.model.task().empty() ? "-" : rec.model.task()) << ", expert mean length "
     << rec.expert_mean_length << " states, expectation " << core::toString(rec.expectation.kind)
     << "):";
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

}  // namespace treward::pipeline
