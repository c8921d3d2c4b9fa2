#pragma once
/// @file checkpoint_file.h
/// @brief A learner run's checkpoint/state.yaml and progress.yaml as plain structs: the learn
///        layer's loop fills them, this layer writes and reads the YAML. A learner kind's own
///        keys (IRL's weights and Adam moments, a discriminator's file name, ...) are named
///        values of a few forms, so a new kind needs no code here.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace treward::io {

/// One field of a checkpoint record: an integer, a number or a text.
using CheckpointScalar = std::variant<long, double, std::string>;

/// @brief A record of named fields, written as one flow map (IRL's induced terms). A record
///        read from a file holds every field as its text.
struct CheckpointRecord {
  std::vector<std::pair<std::string, CheckpointScalar>> fields;  ///< in the order written
  /// @brief The field @p key as a number / integer / text.
  /// @throw std::invalid_argument "<where>.<key>: missing" or naming the bad value.
  double number(const std::string& key, const std::string& where) const;
  long integer(const std::string& key, const std::string& where) const;
  std::string text(const std::string& key, const std::string& where) const;
};

/// @brief One value of a learner kind's own checkpoint keys: a text (a plain scalar, e.g. a file
///        name), numbers (a flow list), texts (a block list) or records (a block list of flow
///        maps). A value read from a file holds a scalar as text, a list of scalars as texts.
struct CheckpointValue {
  enum class Form { Text, Numbers, Texts, Records };
  Form form = Form::Text;
  std::string text;
  std::vector<double> numbers;
  std::vector<std::string> texts;
  std::vector<CheckpointRecord> records;

  static CheckpointValue ofText(std::string t);
  static CheckpointValue ofNumbers(std::vector<double> v);
  static CheckpointValue ofTexts(std::vector<std::string> v);
  static CheckpointValue ofRecords(std::vector<CheckpointRecord> v);
};

/// @brief A learner kind's part of a checkpoint: its keys (written after the loop's own, in
///        this order) and the history columns it adds, with their values per history row.
struct CheckpointFields {
  std::vector<std::pair<std::string, CheckpointValue>> keys;
  std::vector<std::string> columns;           ///< the kind's history columns
  std::vector<std::vector<double>> rows;      ///< one per history row: a value per column
  /// The checkpoint files these keys name (removed once a later checkpoint no longer needs them).
  std::vector<std::string> files;

  /// Whether the key @p key is present.
  bool has(const std::string& key) const;
  /// @brief The key @p key: a text / numbers (NaN for .nan) / texts / records.
  /// @throw std::invalid_argument "<key>: missing" or naming the bad value; an absent
  ///        texts / records key is an empty list.
  std::string text(const std::string& key) const;
  std::vector<double> numbers(const std::string& key) const;
  std::vector<std::string> texts(const std::string& key) const;
  std::vector<CheckpointRecord> records(const std::string& key) const;
};

/// @brief checkpoint/state.yaml: the learner loop's keys, the kind's, the settings and the
///        history.
///
/// Keys in the file's order: completed_iterations, kind (absent in the oldest checkpoints),
/// trainer (the trainer's checkpoint file), with_buffer, wall_s_total, the kind's keys,
/// config (RunConfig::settings() as text), history_columns (absent before they were named:
/// rows by position) and history (one flow list of numbers per completed iteration, .nan
/// where not measured).
struct CheckpointState {
  int completed_iterations = 0;
  std::string kind;            ///< "" when not recorded
  std::string trainer;         ///< "" when not recorded (a reader that needs it says so)
  std::optional<bool> with_buffer;
  std::optional<double> wall_s_total;
  CheckpointFields own;        ///< the kind's keys (read: every key not listed here)
  /// The settings as recorded, in order; a key an older checkpoint did not record is absent.
  std::vector<std::pair<std::string, std::string>> config;
  bool has_config = false;     ///< read: whether the file has a config map at all
  std::vector<std::string> history_columns;  ///< read: empty when not recorded (positional rows)
  bool has_history_columns = false;
  std::vector<std::vector<double>> history;

  /// The value of @p column in history row @p row (nullopt when there is no such column).
  std::optional<double> value(std::size_t row, const std::string& column) const;
};

/// @brief The text of state.yaml for @p s (history_columns: s.history_columns; every number
///        with 17 significant digits).
std::string checkpointStateText(const CheckpointState& s);

/// @brief Read the state.yaml at @p path; nullopt when there is no such file.
/// @throw std::runtime_error naming @p path: "... (unreadable checkpoint)" when it does not
///        parse, "<path>: unreadable checkpoint: <what>" when a key is missing or malformed.
std::optional<CheckpointState> readCheckpointStateFile(const std::string& path);

/// progress.yaml: the last finished iteration of a run, for scripts.
struct ProgressRecord {
  std::string learner;
  int iteration = 0;
  int iterations = 0;
  double return_gt_mean = 0, return_gt_std = 0, x_velocity_mean = 0, wasserstein = 0;
  long env_steps_total = 0;
  double wall_s_total = 0, eta_s = 0;
};

/// The text of progress.yaml for @p p (numbers with 10 significant digits).
std::string progressText(const ProgressRecord& p);

}  // namespace treward::io
