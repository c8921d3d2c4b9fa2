#include "treward/io/config.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <stdexcept>

#include "treward/core/numbers.h"
#include "treward/io/files.h"

namespace treward::io::config {

using namespace core;

void fail(const std::string& key, const std::string& problem) {
  throw std::invalid_argument(key + ": " + problem);
}

YAML::Node loadFile(const std::string& path) {
  if (!fileExists(path)) throw std::invalid_argument(path + ": cannot read the file (missing or not readable)");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

YAML::Node parseText(const std::string& text, const std::string& what) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
}

std::string describe(const YAML::Node& n) {
  if (!n || n.IsNull()) return "<nothing>";
  if (n.IsScalar()) return n.Scalar();
  return n.IsSequence() ? "<list>" : "<mapping>";
}

void requireMap(const YAML::Node& node, const std::string& path) {
  if (node && !node.IsNull() && !node.IsMap()) fail(path, "expected a mapping, got '" + describe(node) + "'");
}

void checkKeys(const YAML::Node& node, const std::string& path, const std::vector<std::string>& allowed) {
  if (!node.IsMap()) fail(path, "expected a mapping, got '" + describe(node) + "'");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail(path + "." + key, "unknown key (known keys: " + join(allowed) + ")");
  }
}

namespace {
const std::string& scalar(const YAML::Node& n, const std::string& key, const char* what) {
  if (!n || !n.IsScalar()) fail(key, std::string("expected ") + what + ", got '" + describe(n) + "'");
  return n.Scalar();
}
}  // namespace

long readInteger(const YAML::Node& n, const std::string& key, long lo, long hi) {
  return static_cast<long>(parseInteger(scalar(n, key, "an integer"), key + ":", lo, hi));
}

int readInt(const YAML::Node& n, const std::string& key, int lo, int hi) {
  if (lo == std::numeric_limits<int>::min() && hi == std::numeric_limits<int>::max()) {
    const long v = readInteger(n, key);
    if (v < lo || v > hi) fail(key, "expects an integer, got '" + n.Scalar() + "' (out of range)");
    return static_cast<int>(v);
  }
  return static_cast<int>(readInteger(n, key, lo, hi));
}

uint64_t readSeed(const YAML::Node& n, const std::string& key) {
  const std::string& t = scalar(n, key, "a non-negative integer");
  uint64_t v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail(key, "expected a non-negative integer, got '" + t + "'");
  return v;
}

double readNumber(const YAML::Node& n, const std::string& key, double lo, double hi) {
  return parseNumber(scalar(n, key, "a number"), key + ":", lo, hi);
}

double readNumber(const YAML::Node& n, const std::string& key, const Interval& range) {
  return parseNumber(scalar(n, key, "a number"), key + ":", range);
}

bool readBool(const YAML::Node& n, const std::string& key) {
  const std::string& t = scalar(n, key, "true or false");
  bool v = false;
  if (!YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false, got '" + t + "'");
  return v;
}

std::string readString(const YAML::Node& n, const std::string& key) { return scalar(n, key, "a string"); }

namespace {
template <class T, class Read>
std::vector<T> readList(const YAML::Node& n, const std::string& key, const char* what, Read read) {
  std::vector<T> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, std::string("expected a list of ") + what + ", got '" + describe(n) + "'");
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(read(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}
}  // namespace

std::vector<double> readNumbers(const YAML::Node& n, const std::string& key) {
  return readList<double>(n, key, "numbers", [](const YAML::Node& v, const std::string& k) { return readNumber(v, k); });
}

std::vector<std::string> readStrings(const YAML::Node& n, const std::string& key) {
  return readList<std::string>(n, key, "strings", readString);
}

std::vector<int> readInts(const YAML::Node& n, const std::string& key, int lo, int hi) {
  return readList<int>(n, key, "integers",
                       [lo, hi](const YAML::Node& v, const std::string& k) { return readInt(v, k, lo, hi); });
}

Eigen::VectorXd readVector(const YAML::Node& n, const std::string& key) {
  if (!n) fail(key, "missing (expected a list of numbers)");
  const std::vector<double> v = readNumbers(n, key);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& where) {
  const YAML::Node n = map[key];
  if (!n) fail(where.empty() ? key : where + "." + key, "missing");
  return n;
}

YAML::Node merge(const YAML::Node& under, const YAML::Node& over) {
  if (!under || !under.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(under);
  for (const auto& kv : over) {
    const std::string k = kv.first.as<std::string>();
    out[k] = merge(out[k], kv.second);
  }
  return out;
}

std::string numberText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace treward::io::config
