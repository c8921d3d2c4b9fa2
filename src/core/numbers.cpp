#include "treward/core/numbers.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace treward::core {
namespace {

std::string rangeText(double lo, double hi, bool integer) {
  std::ostringstream os;
  os.precision(integer ? 19 : 6);
  if (integer) {
    os << " in [" << static_cast<std::int64_t>(lo) << ", " << static_cast<std::int64_t>(hi) << "]";
  } else {
    os << " in [" << lo << ", " << hi << "]";
  }
  return os.str();
}

[[noreturn]] void refuse(const std::string& what, const char* kind, const std::string& range,
                         const std::string& text, const std::string& why = "") {
  throw std::invalid_argument(what + " expects " + kind + range + ", got '" + text + "'" +
                              (why.empty() ? "" : " (" + why + ")"));
}

// strtod/strtoll skip leading white space; a typed option must not have any.
bool startsClean(const std::string& t) {
  return !t.empty() && !std::isspace(static_cast<unsigned char>(t.front()));
}

// Only decimal notation: strtod also reads hexadecimal ("0x10") and words ("infinity").
bool decimalOnly(const std::string& t) {
  return t.find_first_not_of("0123456789+-.eE") == std::string::npos;
}

}  // namespace

std::int64_t parseInteger(const std::string& text, const std::string& what, std::int64_t lo,
                          std::int64_t hi) {
  const bool full = lo == std::numeric_limits<std::int64_t>::min() &&
                    hi == std::numeric_limits<std::int64_t>::max();
  const std::string range = full ? "" : rangeText(static_cast<double>(lo), static_cast<double>(hi), true);
  if (!startsClean(text)) refuse(what, "an integer", range, text);
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s, &end, 10);
  if (end != s && *end == '\0') {
    if (errno == ERANGE || v < lo || v > hi) refuse(what, "an integer", range, text, "out of range");
    return static_cast<std::int64_t>(v);
  }
  // Not plain digits: an exact integer in exponent form ("3e5") is accepted.
  if (!decimalOnly(text)) refuse(what, "an integer", range, text);
  errno = 0;
  const double d = std::strtod(s, &end);
  if (end == s || *end != '\0' || !std::isfinite(d)) refuse(what, "an integer", range, text);
  if (d != std::floor(d)) refuse(what, "an integer", range, text, "not a whole number");
  // 2^63 and beyond do not fit; compare in double before converting.
  if (d < static_cast<double>(lo) || d > static_cast<double>(hi) || d >= 9223372036854775808.0 ||
      d < -9223372036854775808.0)
    refuse(what, "an integer", range, text, "out of range");
  return static_cast<std::int64_t>(d);
}

double parseNumber(const std::string& text, const std::string& what, double lo, double hi) {
  return parseNumber(text, what, Interval{lo, hi});
}

bool Interval::contains(double v) const {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Interval::text() const {
  constexpr double kMax = std::numeric_limits<double>::max();
  std::ostringstream os;
  os.precision(6);
  if (lo == -kMax && hi == kMax) return "";
  if (hi == kMax) {
    os << (lo_open ? "> " : ">= ") << lo;
  } else if (lo == -kMax) {
    os << (hi_open ? "< " : "<= ") << hi;
  } else {
    os << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  }
  return os.str();
}

double parseNumber(const std::string& text, const std::string& what, const Interval& r) {
  const double lo = r.lo, hi = r.hi;
  const bool full = lo == -std::numeric_limits<double>::max() && hi == std::numeric_limits<double>::max();
  // the closed form keeps its old wording ("in [lo, hi]"); an open end is written as the interval
  std::string range;
  if (!full && !r.lo_open && !r.hi_open) {
    range = rangeText(lo, hi, false);
  } else if (!full) {
    const std::string t = r.text();
    range = (t[0] == '(' || t[0] == '[' ? " in " : " ") + t;
  }
  if (!startsClean(text)) refuse(what, "a number", range, text);
  const char* s = text.c_str();
  char* end = nullptr;
  const double d = std::strtod(s, &end);
  if (end == s || *end != '\0') refuse(what, "a number", range, text);
  if (!std::isfinite(d)) refuse(what, "a finite number", range, text);
  if (!decimalOnly(text)) refuse(what, "a number", range, text, "decimal notation only");
  if (!r.contains(d)) refuse(what, "a number", range, text, "out of range");
  return d;
}

}  // namespace treward::core
