#include "treward/io/checkpoint_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "treward/io/config.h"
#include "treward/io/files.h"

namespace treward::io {

namespace {

// The keys of state.yaml that are the loop's; every other key is the learner kind's.
bool loopKey(const std::string& k) {
  static const char* const keys[] = {"completed_iterations", "kind",   "trainer",         "with_buffer", "wall_s_total",
                                     "config",               "history_columns", "history"};
  return std::find(std::begin(keys), std::end(keys), k) != std::end(keys);
}

// A number of a checkpoint written as text: .nan (a quantity that was not measured) or a number.
double numberOf(const std::string& text, const std::string& where, bool nan_allowed) {
  if (nan_allowed && (text == ".nan" || text == "nan" || text == ".NaN" || text == "NaN")) return std::nan("");
  return config::readNumber(YAML::Node(text), where);
}

const CheckpointScalar* field(const CheckpointRecord& r, const std::string& key, const std::string& where) {
  for (const auto& [k, v] : r.fields)
    if (k == key) return &v;
  throw std::invalid_argument(where + "." + key + ": missing");
}

const CheckpointValue* find(const CheckpointFields& f, const std::string& key) {
  for (const auto& [k, v] : f.keys)
    if (k == key) return &v;
  return nullptr;
}

void emitScalar(YAML::Emitter& y, const CheckpointScalar& v) {
  if (const long* i = std::get_if<long>(&v)) y << *i;
  else if (const double* d = std::get_if<double>(&v)) y << *d;
  else y << std::get<std::string>(v);
}

void emitValue(YAML::Emitter& y, const CheckpointValue& v) {
  switch (v.form) {
    case CheckpointValue::Form::Text:
      y << v.text;
      break;
    case CheckpointValue::Form::Numbers:
      y << YAML::Flow << v.numbers;
      break;
    case CheckpointValue::Form::Texts:
      y << YAML::BeginSeq;
      for (const std::string& t : v.texts) y << t;
      y << YAML::EndSeq;
      break;
    case CheckpointValue::Form::Records:
      y << YAML::BeginSeq;
      for (const CheckpointRecord& r : v.records) {
        y << YAML::Flow << YAML::BeginMap;
        for (const auto& [k, f] : r.fields) {
          y << YAML::Key << k << YAML::Value;
          emitScalar(y, f);
        }
        y << YAML::EndMap;
      }
      y << YAML::EndSeq;
      break;
  }
}

// A kind's key as read: a scalar as text, a list of scalars as texts, a list of maps as records.
CheckpointValue readValue(const YAML::Node& n, const std::string& key) {
  if (n.IsScalar()) return CheckpointValue::ofText(n.Scalar());
  if (!n.IsSequence()) {
    if (n.IsNull()) return CheckpointValue::ofTexts({});
    throw std::invalid_argument(key + ": expected a value or a list");
  }
  bool maps = n.size() > 0;
  for (std::size_t i = 0; i < n.size(); ++i) maps = maps && n[i].IsMap();
  if (!maps) return CheckpointValue::ofTexts(config::readStrings(n, key));
  std::vector<CheckpointRecord> records;
  for (std::size_t i = 0; i < n.size(); ++i) {
    CheckpointRecord r;
    for (const auto& kv : n[i]) {
      const std::string k = kv.first.as<std::string>();
      r.fields.emplace_back(k, config::readString(kv.second, key + "[" + std::to_string(i) + "]." + k));
    }
    records.push_back(std::move(r));
  }
  return CheckpointValue::ofRecords(std::move(records));
}

}  // namespace

// ---- records and values -------------------------------------------------------------------------

double CheckpointRecord::number(const std::string& key, const std::string& where) const {
  const CheckpointScalar* v = field(*this, key, where);
  if (const double* d = std::get_if<double>(v)) return *d;
  if (const long* i = std::get_if<long>(v)) return static_cast<double>(*i);
  return numberOf(std::get<std::string>(*v), where + "." + key, false);
}

long CheckpointRecord::integer(const std::string& key, const std::string& where) const {
  const CheckpointScalar* v = field(*this, key, where);
  if (const long* i = std::get_if<long>(v)) return *i;
  if (const double* d = std::get_if<double>(v)) return static_cast<long>(*d);
  return config::readInteger(YAML::Node(std::get<std::string>(*v)), where + "." + key);
}

std::string CheckpointRecord::text(const std::string& key, const std::string& where) const {
  const CheckpointScalar* v = field(*this, key, where);
  if (const std::string* s = std::get_if<std::string>(v)) return *s;
  throw std::invalid_argument(where + "." + key + ": expected a string");
}

CheckpointValue CheckpointValue::ofText(std::string t) {
  CheckpointValue v;
  v.form = Form::Text;
  v.text = std::move(t);
  return v;
}

CheckpointValue CheckpointValue::ofNumbers(std::vector<double> n) {
  CheckpointValue v;
  v.form = Form::Numbers;
  v.numbers = std::move(n);
  return v;
}

CheckpointValue CheckpointValue::ofTexts(std::vector<std::string> t) {
  CheckpointValue v;
  v.form = Form::Texts;
  v.texts = std::move(t);
  return v;
}

CheckpointValue CheckpointValue::ofRecords(std::vector<CheckpointRecord> r) {
  CheckpointValue v;
  v.form = Form::Records;
  v.records = std::move(r);
  return v;
}

bool CheckpointFields::has(const std::string& key) const { return find(*this, key) != nullptr; }

std::string CheckpointFields::text(const std::string& key) const {
  const CheckpointValue* v = find(*this, key);
  if (!v) throw std::invalid_argument(key + ": missing");
  if (v->form != CheckpointValue::Form::Text) throw std::invalid_argument(key + ": expected a string");
  return v->text;
}

std::vector<double> CheckpointFields::numbers(const std::string& key) const {
  const CheckpointValue* v = find(*this, key);
  if (!v) throw std::invalid_argument(key + ": missing (expected a list of numbers)");
  if (v->form == CheckpointValue::Form::Numbers) return v->numbers;
  if (v->form != CheckpointValue::Form::Texts) throw std::invalid_argument(key + ": expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v->texts.size(); ++i)
    out.push_back(numberOf(v->texts[i], key + "[" + std::to_string(i) + "]", false));
  return out;
}

std::vector<std::string> CheckpointFields::texts(const std::string& key) const {
  const CheckpointValue* v = find(*this, key);
  if (!v) return {};
  if (v->form != CheckpointValue::Form::Texts) throw std::invalid_argument(key + ": expected a list of strings");
  return v->texts;
}

std::vector<CheckpointRecord> CheckpointFields::records(const std::string& key) const {
  const CheckpointValue* v = find(*this, key);
  if (!v) return {};
  if (v->form == CheckpointValue::Form::Texts && v->texts.empty()) return {};
  if (v->form != CheckpointValue::Form::Records) throw std::invalid_argument(key + ": expected a list");
  return v->records;
}

std::optional<double> CheckpointState::value(std::size_t row, const std::string& column) const {
  const auto c = std::find(history_columns.begin(), history_columns.end(), column);
  if (c == history_columns.end() || row >= history.size()) return std::nullopt;
  const std::size_t i = static_cast<std::size_t>(c - history_columns.begin());
  if (i >= history[row].size()) return std::nullopt;
  return history[row][i];
}

// ---- state.yaml -------------------------------------------------------------------------------------

std::string checkpointStateText(const CheckpointState& s) {
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::Comment("treward checkpoint (written last; names the files it needs)");
  y << YAML::BeginMap;
  y << YAML::Key << "completed_iterations" << YAML::Value << s.completed_iterations;
  y << YAML::Key << "kind" << YAML::Value << s.kind;
  y << YAML::Key << "trainer" << YAML::Value << s.trainer;
  y << YAML::Key << "with_buffer" << YAML::Value << s.with_buffer.value_or(false);
  y << YAML::Key << "wall_s_total" << YAML::Value << s.wall_s_total.value_or(0.0);
  for (const auto& [key, value] : s.own.keys) {
    y << YAML::Key << key << YAML::Value;
    emitValue(y, value);
  }
  y << YAML::Key << "config" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : s.config) y << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;  // text, as compared
  y << YAML::EndMap;
  y << YAML::Key << "history_columns" << YAML::Value << YAML::Flow << s.history_columns;
  y << YAML::Key << "history" << YAML::Value << YAML::BeginSeq;
  for (const std::vector<double>& row : s.history) y << YAML::Flow << row;
  y << YAML::EndSeq << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::optional<CheckpointState> readCheckpointStateFile(const std::string& path) {
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
  YAML::Node n;
  try {
    n = config::parseText(text, path);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string(e.what()) + " (unreadable checkpoint)");
  }
  if (!n || n.IsNull()) return std::nullopt;
  try {
    using namespace config;
    CheckpointState s;
    s.completed_iterations = readInt(require(n, "completed_iterations", ""), "completed_iterations", 0);
    if (n["kind"]) s.kind = readString(n["kind"], "kind");
    if (n["trainer"]) s.trainer = readString(n["trainer"], "trainer");
    if (n["with_buffer"]) s.with_buffer = readBool(n["with_buffer"], "with_buffer");
    if (n["wall_s_total"]) s.wall_s_total = readNumber(n["wall_s_total"], "wall_s_total");
    if (n.IsMap()) {
      for (const auto& kv : n) {
        const std::string key = kv.first.as<std::string>();
        if (!loopKey(key)) s.own.keys.emplace_back(key, readValue(kv.second, key));
      }
    }
    if (const YAML::Node c = n["config"]) {
      s.has_config = true;
      if (c.IsMap())
        for (const auto& kv : c) {
          const std::string key = kv.first.as<std::string>();
          s.config.emplace_back(key, readString(kv.second, "config." + key));
        }
    }
    if (const YAML::Node cols = n["history_columns"]) {
      s.has_history_columns = true;
      s.history_columns = readStrings(cols, "history_columns");
    }
    const YAML::Node h = n["history"];
    for (std::size_t r = 0; h && r < h.size(); ++r) {
      const std::string where = "history[" + std::to_string(r) + "]";
      if (!h[r].IsSequence()) throw std::invalid_argument(where + ": expected a list of values");
      std::vector<double> row;
      for (std::size_t c = 0; c < h[r].size(); ++c) {
        const std::string at = where + "[" + std::to_string(c) + "]";
        row.push_back(h[r][c].IsScalar() ? numberOf(h[r][c].Scalar(), at, true) : readNumber(h[r][c], at));
      }
      s.history.push_back(std::move(row));
    }
    return s;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": unreadable checkpoint: " + e.what());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": unreadable checkpoint: " + e.what());
  }
}

// ---- progress.yaml ----------------------------------------------------------------------------------

std::string progressText(const ProgressRecord& p) {
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::Comment("treward run progress: the last finished iteration (written after it)");
  y << YAML::BeginMap;
  y << YAML::Key << "learner" << YAML::Value << p.learner;
  y << YAML::Key << "iteration" << YAML::Value << p.iteration;
  y << YAML::Key << "iterations" << YAML::Value << p.iterations;
  y << YAML::Key << "return_gt_mean" << YAML::Value << p.return_gt_mean;
  y << YAML::Key << "return_gt_std" << YAML::Value << p.return_gt_std;
  y << YAML::Key << "x_velocity_mean" << YAML::Value << p.x_velocity_mean;
  y << YAML::Key << "wasserstein" << YAML::Value << p.wasserstein;
  y << YAML::Key << "env_steps_total" << YAML::Value << p.env_steps_total;
  y << YAML::Key << "wall_s_total" << YAML::Value << p.wall_s_total;
  y << YAML::Key << "eta_s" << YAML::Value << p.eta_s;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace treward::io
