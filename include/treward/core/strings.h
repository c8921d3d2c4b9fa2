#pragma once
/// @file strings.h
/// @brief Small string helpers used across the layers (ROS-free), and EnumNames: the one table
///        of names per enum that both parses (case-insensitive, with aliases) and prints it.
#include <chrono>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace treward::core {

/// ASCII lower case (locale-independent).
std::string lower(std::string s);

/// Whether @p s ends with @p tail.
inline bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// @p parts joined with @p sep ("a, b, c").
std::string join(const std::vector<std::string>& parts, const std::string& sep = ", ");

/// @p v with @p precision significant digits (std::ostream's default notation).
std::string formatNumber(double v, int precision = 4);

/// Seconds elapsed since @p t0 on the steady clock.
inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// @brief The names of one enum: the first entry for a value is its canonical name (name(),
///        written into files); further entries for the same value are aliases parse() accepts.
///
/// Declare one per enum, e.g.
///   const EnumNames<LabelMode> kLabelModeNames{"label mode", {{"joint", LabelMode::Joint},
///                                                            {"marginal", LabelMode::Marginal}}};
template <class E>
class EnumNames {
 public:
  EnumNames(std::string what, std::initializer_list<std::pair<const char*, E>> entries)
      : what_(std::move(what)), entries_(entries) {}

  /// @brief The value named @p text, compared case-insensitively.
  /// @throw std::invalid_argument "unknown <what> '<text>' (accepted: a, b, c)".
  E parse(const std::string& text) const {
    const std::string t = lower(text);
    for (const auto& e : entries_)
      if (t == e.first) return e.second;
    throw std::invalid_argument("unknown " + what_ + " '" + text + "' (accepted: " + accepted() + ")");
  }

  /// The canonical name of @p v (the first entry for it).
  std::string name(E v) const {
    for (const auto& e : entries_)
      if (e.second == v) return e.first;
    return "?";
  }

  /// The canonical names, in table order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      bool first = true;
      for (std::size_t j = 0; j < i; ++j)
        if (entries_[j].second == entries_[i].second) first = false;
      if (first) out.emplace_back(entries_[i].first);
    }
    return out;
  }

  /// Whether @p text names a value (parse() would accept it).
  bool has(const std::string& text) const {
    const std::string t = lower(text);
    for (const auto& e : entries_)
      if (t == e.first) return true;
    return false;
  }

  /// The canonical names, in table order, joined with ", ".
  std::string accepted() const { return join(names()); }

 private:
  std::string what_;
  std::vector<std::pair<const char*, E>> entries_;
};

}  // namespace treward::core
