#pragma once
/// @file config.h
/// @brief The one configuration layer: every YAML file treward reads goes through these checked
///        readers, so every error names the file and the key, and every config struct is described
///        by one FieldTable that drives its parsing, its emitted settings and its resume check.
///
/// Errors are std::invalid_argument with the text "<key>: <problem>" (readers) or
/// "<file>: <key>: <problem>" (after withFile()).
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "treward/core/numbers.h"
#include "treward/core/strings.h"

namespace treward::io::config {

/// @brief Throw std::invalid_argument("<key>: <problem>").
[[noreturn]] void fail(const std::string& key, const std::string& problem);

/// @brief Parse a YAML file.
/// @throw std::invalid_argument "<path>: cannot read ..." or "<path>: <YAML error with line>".
YAML::Node loadFile(const std::string& path);
/// @brief Parse YAML text; @p what names it in errors (a file name, "message field yaml").
/// @throw std::invalid_argument "<what>: <YAML error>".
YAML::Node parseText(const std::string& text, const std::string& what);

/// @brief Run @p body; an std::invalid_argument it throws is rethrown prefixed with "<path>: ".
template <class F>
auto withFile(const std::string& path, F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

/// The scalar's text, or "<list>" / "<mapping>" for a non-scalar (for messages).
std::string describe(const YAML::Node& n);

/// @brief @p node must be a mapping whose keys are all in @p allowed.
/// @throw "<path>.<key>: unknown key (known keys: ...)" or "<path>: expected a mapping".
void checkKeys(const YAML::Node& node, const std::string& path, const std::vector<std::string>& allowed);
/// @brief @p node must be a mapping (an absent or null node is an empty one).
/// @throw "<path>: expected a mapping".
void requireMap(const YAML::Node& node, const std::string& path);

/// @brief Checked scalar readers. Integers must be written as integers (no "2.5" for a count;
///        exponent forms such as 3e5 are accepted when exact); numbers must be finite; both in
///        decimal notation (core::parseInteger, core::parseNumber).
/// @throw "<key>: expects <type> in [lo, hi], got '<text>'" (or "<key>: expected <type>, got
///        '<list>'" for a non-scalar).
long readInteger(const YAML::Node& n, const std::string& key, long lo = std::numeric_limits<long>::min(),
                 long hi = std::numeric_limits<long>::max());
int readInt(const YAML::Node& n, const std::string& key, int lo = std::numeric_limits<int>::min(),
            int hi = std::numeric_limits<int>::max());
uint64_t readSeed(const YAML::Node& n, const std::string& key);
double readNumber(const YAML::Node& n, const std::string& key, double lo = -std::numeric_limits<double>::max(),
                  double hi = std::numeric_limits<double>::max());
/// @brief readNumber() in @p range (either end may be open).
double readNumber(const YAML::Node& n, const std::string& key, const core::Interval& range);
bool readBool(const YAML::Node& n, const std::string& key);
std::string readString(const YAML::Node& n, const std::string& key);
/// A list of numbers (finite), of strings, of integers; an absent or null node is an empty list.
std::vector<double> readNumbers(const YAML::Node& n, const std::string& key);
std::vector<std::string> readStrings(const YAML::Node& n, const std::string& key);
std::vector<int> readInts(const YAML::Node& n, const std::string& key, int lo = std::numeric_limits<int>::min(),
                          int hi = std::numeric_limits<int>::max());
Eigen::VectorXd readVector(const YAML::Node& n, const std::string& key);
/// @brief The enum named by the scalar (EnumNames::parse).
/// @throw "<key>: unknown <what> '<text>' (accepted: ...)".
template <class E>
E readEnum(const YAML::Node& n, const std::string& key, const core::EnumNames<E>& names) {
  const std::string s = readString(n, key);
  try {
    return names.parse(s);
  } catch (const std::invalid_argument& e) {
    fail(key, e.what());
  }
}
/// @brief The value @p parse (a function of the text that throws std::invalid_argument) makes
///        of the scalar, e.g. readChoice(n, key, parseSelectionMode).
/// @throw "<key>: <parse's message>".
template <class Parse>
auto readChoice(const YAML::Node& n, const std::string& key, Parse parse) -> decltype(parse(std::string())) {
  const std::string s = readString(n, key);
  try {
    return parse(s);
  } catch (const std::invalid_argument& e) {
    fail(key, e.what());
  }
}
/// @brief The node @p key of @p map, required.
/// @throw "<where>.<key>: missing".
YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& where);

/// @brief @p over laid over @p under, mapping by mapping (a scalar or a list in @p over
///        replaces); a new node, neither input is changed.
YAML::Node merge(const YAML::Node& under, const YAML::Node& over);

/// Shortest decimal text that reads back as the same double ("0.1", "3e-05", "4e+05").
std::string numberText(double v);

/// What a resumed run may do with a setting its checkpoint recorded.
enum class OnResume {
  fixed,  ///< must be the same (the default): a different value is another experiment
  any,    ///< may differ (e.g. the iteration budget, thread counts)
  grow,   ///< may stay or be raised, not lowered (a number; e.g. the replay buffer's capacity)
};

/// @brief A config struct's keys, in one table: reading a YAML section into it, its settings as
///        (key, canonical text) pairs (what settings.yaml records and a resume compares), and
///        what a resume may do with each (OnResume).
///
/// Each entry names a dotted key ("irl.learning_rate", "sac.hidden") and a reference into the
/// struct; numbers carry their range, checked when read (cross-field rules stay in the struct's
/// validate()).
template <class C>
class FieldTable {
 public:
  using Read = std::function<void(C&, const YAML::Node&, const std::string&)>;
  using Emit = std::function<void(YAML::Emitter&, const C&)>;
  using Text = std::function<std::string(const C&)>;

  /// An integer field (int, long, std::size_t ...) in [lo, hi].
  template <class T>
  FieldTable& integer(std::string key, std::function<T&(C&)> ref, long lo, long hi, OnResume on_resume = OnResume::fixed) {
    add(std::move(key), on_resume,
        [ref, lo, hi](C& c, const YAML::Node& n, const std::string& at) {
          ref(c) = static_cast<T>(readInteger(n, at, lo, hi));
        },
        [ref](YAML::Emitter& y, const C& c) { y << ref(const_cast<C&>(c)); },
        [ref](const C& c) { return std::to_string(ref(const_cast<C&>(c))); });
    return *this;
  }
  /// A finite number in [lo, hi].
  FieldTable& number(std::string key, std::function<double&(C&)> ref, double lo = -std::numeric_limits<double>::max(),
                     double hi = std::numeric_limits<double>::max(), OnResume on_resume = OnResume::fixed) {
    add(std::move(key), on_resume,
        [ref, lo, hi](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readNumber(n, at, lo, hi); },
        [ref](YAML::Emitter& y, const C& c) { y << ref(const_cast<C&>(c)); },
        [ref](const C& c) { return numberText(ref(const_cast<C&>(c))); });
    return *this;
  }
  /// A finite number in @p range (an Interval: either end may be open), the range the struct
  /// itself declares for the field.
  FieldTable& number(std::string key, std::function<double&(C&)> ref, core::Interval range, OnResume on_resume = OnResume::fixed) {
    add(std::move(key), on_resume,
        [ref, range](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readNumber(n, at, range); },
        [ref](YAML::Emitter& y, const C& c) { y << ref(const_cast<C&>(c)); },
        [ref](const C& c) { return numberText(ref(const_cast<C&>(c))); });
    return *this;
  }
  FieldTable& flag(std::string key, std::function<bool&(C&)> ref) {
    add(std::move(key), OnResume::fixed,
        [ref](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readBool(n, at); },
        [ref](YAML::Emitter& y, const C& c) { y << ref(const_cast<C&>(c)); },
        [ref](const C& c) { return std::string(ref(const_cast<C&>(c)) ? "true" : "false"); });
    return *this;
  }
  FieldTable& seed(std::string key, std::function<uint64_t&(C&)> ref) {
    add(std::move(key), OnResume::fixed,
        [ref](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readSeed(n, at); },
        [ref](YAML::Emitter& y, const C& c) { y << ref(const_cast<C&>(c)); },
        [ref](const C& c) { return std::to_string(ref(const_cast<C&>(c))); });
    return *this;
  }
  template <class E>
  FieldTable& choice(std::string key, std::function<E&(C&)> ref, const core::EnumNames<E>& names,
                     OnResume on_resume = OnResume::fixed) {
    add(std::move(key), on_resume,
        [ref, &names](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readEnum(n, at, names); },
        [ref, &names](YAML::Emitter& y, const C& c) { y << names.name(ref(const_cast<C&>(c))); },
        [ref, &names](const C& c) { return names.name(ref(const_cast<C&>(c))); });
    return *this;
  }
  /// A list of integers in [lo, hi], written "[a b c]" in settings.
  FieldTable& integers(std::string key, std::function<std::vector<int>&(C&)> ref, int lo, int hi) {
    add(std::move(key), OnResume::fixed,
        [ref, lo, hi](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readInts(n, at, lo, hi); },
        [ref](YAML::Emitter& y, const C& c) { y << YAML::Flow << ref(const_cast<C&>(c)); },
        [ref](const C& c) {
          std::vector<std::string> parts;
          for (int v : ref(const_cast<C&>(c))) parts.push_back(std::to_string(v));
          return "[" + core::join(parts, " ") + "]";
        });
    return *this;
  }
  /// A list of finite numbers (an absent or null value is an empty list).
  FieldTable& numbers(std::string key, std::function<std::vector<double>&(C&)> ref) {
    add(std::move(key), OnResume::fixed,
        [ref](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readNumbers(n, at); },
        [ref](YAML::Emitter& y, const C& c) { y << YAML::Flow << ref(const_cast<C&>(c)); },
        [ref](const C& c) {
          std::vector<std::string> parts;
          for (double v : ref(const_cast<C&>(c))) parts.push_back(numberText(v));
          return "[" + core::join(parts, " ") + "]";
        });
    return *this;
  }
  /// A list of strings.
  FieldTable& strings(std::string key, std::function<std::vector<std::string>&(C&)> ref) {
    add(std::move(key), OnResume::fixed,
        [ref](C& c, const YAML::Node& n, const std::string& at) { ref(c) = readStrings(n, at); },
        [ref](YAML::Emitter& y, const C& c) { y << YAML::Flow << ref(const_cast<C&>(c)); },
        [ref](const C& c) { return "[" + core::join(ref(const_cast<C&>(c)), ", ") + "]"; });
    return *this;
  }
  /// A field with its own reader and writer (a value of several forms, e.g. a rule or a number).
  FieldTable& custom(std::string key, Read read, Emit emit, Text text) {
    add(std::move(key), OnResume::fixed, std::move(read), std::move(emit), std::move(text));
    return *this;
  }
  /// A setting that is recorded (settings()) but not read from a profile (e.g. the task name).
  FieldTable& recorded(std::string key, Text text, OnResume on_resume = OnResume::fixed) {
    add(std::move(key), on_resume, nullptr, nullptr, std::move(text));
    return *this;
  }

  /// @brief Read every key of the mapping @p section as "<prefix>.<key>" (e.g. prefix "sac").
  ///        Absent keys keep their values. @p where names the section in errors
  ///        ("tasks.ant.sac").
  /// @throw "<where>.<key>: unknown key (known keys: ...)" or the reader's error.
  void read(const YAML::Node& section, const std::string& prefix, const std::string& where, C& c) const {
    if (!section || section.IsNull()) return;
    requireMap(section, where);
    for (const auto& kv : section) {
      const std::string k = kv.first.as<std::string>();
      const Entry* e = find(prefix + "." + k);
      if (!e || !e->read) fail(where + "." + k, "unknown key (known keys: " + core::join(keysUnder(prefix)) + ")");
      e->read(c, kv.second, where + "." + k);
    }
  }
  /// @brief Read a mapping whose keys are the table's own ("mode") and its sections' ("box" with
  ///        the keys "box.low", ...); a null section is left as it is. @p skip lists keys read
  ///        elsewhere (e.g. a preset).
  /// @throw "<where>.<key>: unknown key (known keys: ...)" or the reader's error.
  void readNested(const YAML::Node& node, const std::string& where, C& c,
                  const std::vector<std::string>& skip = {}) const {
    if (!node || node.IsNull()) return;
    requireMap(node, where);
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
      if (const Entry* e = find(k); e && e->read) {
        e->read(c, kv.second, where + "." + k);
      } else if (!keysUnder(k).empty()) {
        read(kv.second, k, where + "." + k, c);
      } else {
        std::vector<std::string> known = skip;
        for (const std::string& t : topKeys()) known.push_back(t);
        fail(where + "." + k, "unknown key (known keys: " + core::join(known) + ")");
      }
    }
  }
  /// @brief Emit every readable entry as a mapping, sections ("box.low") as nested mappings, in
  ///        table order (a section's entries must be contiguous).
  void emit(YAML::Emitter& y, const C& c) const {
    y << YAML::BeginMap;
    std::string open;  // the section being written
    for (const Entry& e : entries_) {
      if (!e.emit) continue;
      const auto dot = e.key.find('.');
      const std::string section = dot == std::string::npos ? "" : e.key.substr(0, dot);
      if (section != open) {
        if (!open.empty()) y << YAML::EndMap;
        if (!section.empty()) y << YAML::Key << section << YAML::Value << YAML::BeginMap;
        open = section;
      }
      y << YAML::Key << (dot == std::string::npos ? e.key : e.key.substr(dot + 1)) << YAML::Value;
      e.emit(y, c);
    }
    if (!open.empty()) y << YAML::EndMap;
    y << YAML::EndMap;
  }
  /// Every setting as (key, canonical text), in table order.
  std::vector<std::pair<std::string, std::string>> settings(const C& c) const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Entry& e : entries_) out.emplace_back(e.key, e.text(c));
    return out;
  }
  /// What a resume may do with @p key (an unknown key is OnResume::fixed).
  OnResume onResume(const std::string& key) const {
    const Entry* e = find(key);
    return e ? e->on_resume : OnResume::fixed;
  }
  /// @brief Whether a run whose setting @p key is @p now (its settings() text) may resume a
  ///        checkpoint that recorded @p was.
  /// @return empty when it may; else what the user should do ("resume with <key> >= <was>"
  ///         for an OnResume::grow key set lower, "resume with the profile of the original
  ///         run, or start a new run" for a fixed one)
  std::string resumeConflict(const std::string& key, const std::string& was, const std::string& now) const {
    switch (onResume(key)) {
      case OnResume::any:
        return "";
      case OnResume::grow: {
        const YAML::Node w = YAML::Load(was), n = YAML::Load(now);
        const std::string hint = "a resume may raise " + key + ", not lower it: resume with " + key + " >= " + was;
        try {
          return readNumber(n, key) < readNumber(w, key) ? hint : "";
        } catch (const std::invalid_argument&) {
          return was == now ? "" : hint;  // not numbers: only the same text resumes
        }
      }
      case OnResume::fixed:
        break;
    }
    return was == now ? "" : "resume with the profile of the original run, or start a new run";
  }
  /// The dotted keys, in table order.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.key);
    return out;
  }

 private:
  struct Entry {
    std::string key;
    OnResume on_resume;
    Read read;
    Emit emit;
    Text text;
  };
  void add(std::string key, OnResume on_resume, Read read, Emit emit, Text text) {
    entries_.push_back({std::move(key), on_resume, std::move(read), std::move(emit), std::move(text)});
  }
  const Entry* find(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }
  // The readable keys "<prefix>.x", as "x".
  std::vector<std::string> keysUnder(const std::string& prefix) const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
      if (e.read && e.key.rfind(prefix + ".", 0) == 0) out.push_back(e.key.substr(prefix.size() + 1));
    return out;
  }
  // The readable top-level keys and section names, in table order.
  std::vector<std::string> topKeys() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) {
      if (!e.read) continue;
      const std::string t = e.key.substr(0, e.key.find('.'));
      if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
    }
    return out;
  }
  std::vector<Entry> entries_;
};

}  // namespace treward::io::config
