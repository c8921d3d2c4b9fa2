#pragma once
/// @file numbers.h
/// @brief Strict parsing of numbers typed by a user (command-line options, text fields): the
///        whole text must be the number, and it must lie in the caller's range.
#include <cstdint>
#include <limits>
#include <string>

namespace treward::core {

/// @brief Parse @p text as an integer in [@p lo, @p hi].
///
/// Accepted: decimal digits with an optional sign ("42", "-3"), and an integer written in
/// exponent form when its value is exact ("3e5" = 300000, handy for step counts). Refused:
/// an empty text, leading or trailing characters ("12abc", " 7"), fractions ("2.5"), "inf",
/// "nan", and anything outside [lo, hi] (so "1e10" is refused where the range ends lower,
/// instead of wrapping around in a cast).
/// @param what the option's name as the user typed it (e.g. "--envs"), for the message
/// @throw std::invalid_argument "<what> expects an integer in [lo, hi], got '<text>'" (the
///        range part is left out when it is the whole int64 range)
std::int64_t parseInteger(const std::string& text, const std::string& what,
                          std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                          std::int64_t hi = std::numeric_limits<std::int64_t>::max());

/// @brief Parse @p text as a finite number in [@p lo, @p hi] ("0.5", "-3", "3e-4").
/// @throw std::invalid_argument "<what> expects a number in [lo, hi], got '<text>'" for an
///        empty text, trailing characters, "inf", "nan", or a value outside the range.
double parseNumber(const std::string& text, const std::string& what,
                   double lo = -std::numeric_limits<double>::max(),
                   double hi = std::numeric_limits<double>::max());

/// A setting's range of numbers: [lo, hi], with either end open. The one place a setting's
/// range is written, read both by its YAML key table (io::config::FieldTable) and by the
/// struct's validate() for a config built in code.
struct Interval {
  double lo = -std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::max();
  bool lo_open = false;  ///< lo itself is outside
  bool hi_open = false;  ///< hi itself is outside
  /// @brief Whether @p v is finite and inside.
  bool contains(double v) const;
  /// @brief "[0, 1]", "(0, 1]", "> 0" (an open end at +-max is left out), "" for everything.
  std::string text() const;
};

/// @brief An interval (lo, +max]: "> lo".
constexpr Interval above(double lo) { return Interval{lo, std::numeric_limits<double>::max(), true, false}; }

/// @brief parseNumber() checking @p range: "<what> expects a number in (0, 1], got '<text>'".
double parseNumber(const std::string& text, const std::string& what, const Interval& range);

}  // namespace treward::core
