#include "treward/ros/params.h"

#include "treward/core/strings.h"

#include <cmath>
#include <sstream>

#include <ros/console.h>
#include <ros/param.h>

#include "treward/ros/paths.h"

namespace treward::rosio {

std::string describe(const XmlRpc::XmlRpcValue& v) {
  using X = XmlRpc::XmlRpcValue;
  XmlRpc::XmlRpcValue c = v;  // the XmlRpc accessors are not const
  std::ostringstream os;
  switch (c.getType()) {
    case X::TypeBoolean: os << "the bool " << (static_cast<bool>(c) ? "true" : "false"); break;
    case X::TypeInt: os << "the int " << static_cast<int>(c); break;
    case X::TypeDouble: os << "the double " << static_cast<double>(c); break;
    case X::TypeString: os << "the string '" << static_cast<std::string>(c) << "'"; break;
    case X::TypeArray: os << "a list of " << c.size() << " values"; break;
    case X::TypeStruct: os << "a dictionary"; break;
    default: os << "a value of XmlRpc type " << static_cast<int>(c.getType()); break;
  }
  return os.str();
}

ParamReader::ParamReader(const ros::NodeHandle& pnh, std::string node)
    : pnh_(pnh), node_(std::move(node)) {}

std::string ParamReader::fullName(const std::string& name) const {
  return pnh_.getNamespace() + "/" + name;
}

void ParamReader::fail(const std::string& name, const std::string& why) const {
  throw ParamError(node_ + ": parameter " + fullName(name) + " " + why);
}

void ParamReader::wrongType(const std::string& name, const XmlRpc::XmlRpcValue& v,
                            const char* expected) const {
  fail(name, std::string("must be ") + expected + ", got " + describe(v));
}

bool ParamReader::fetch(const std::string& name, XmlRpc::XmlRpcValue& v) {
  read_.insert(name);
  return pnh_.hasParam(name) && pnh_.getParam(name, v);
}

bool ParamReader::getBool(const std::string& name, bool def) {
  XmlRpc::XmlRpcValue v;
  if (!fetch(name, v)) return def;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) wrongType(name, v, "a bool (true or false)");
  return static_cast<bool>(v);
}

int ParamReader::getInt(const std::string& name, int def, int lo, int hi) {
  XmlRpc::XmlRpcValue v;
  int out = def;
  if (fetch(name, v)) {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) wrongType(name, v, "an integer");
    out = static_cast<int>(v);
  }
  if (out < lo || out > hi)
    fail(name, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                   std::to_string(out));
  return out;
}

bool ParamReader::has(const std::string& name) {
  XmlRpc::XmlRpcValue v;
  return fetch(name, v);
}

double ParamReader::getDouble(const std::string& name, double def, double lo, double hi) {
  XmlRpc::XmlRpcValue v;
  double out = def;
  if (fetch(name, v)) {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) out = static_cast<int>(v);
    else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) out = static_cast<double>(v);
    else wrongType(name, v, "a number");
  }
  if (!std::isfinite(out)) fail(name, "must be a finite number");
  if (out < lo || out > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "], got " << out;
    fail(name, os.str());
  }
  return out;
}

std::string ParamReader::getString(const std::string& name, const std::string& def, bool required) {
  XmlRpc::XmlRpcValue v;
  std::string out = def;
  if (fetch(name, v)) {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeString) out = static_cast<std::string>(v);
    else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) out = std::to_string(static_cast<int>(v));
    else wrongType(name, v, "a string");
  }
  if (required && out.empty()) fail(name, "is required and must not be empty");
  return out;
}

std::string ParamReader::getPath(const std::string& name, const std::string& def, bool required) {
  return resolveUserPath(getString(name, def, required));
}

std::vector<std::string> ParamReader::getStringList(const std::string& name) {
  XmlRpc::XmlRpcValue v;
  if (!fetch(name, v)) return {};
  std::vector<std::string> out;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
    std::string s = static_cast<std::string>(v);
    for (char& c : s)
      if (c == ',') c = ' ';
    std::istringstream is(s);
    for (std::string w; is >> w;) out.push_back(w);
    return out;
  }
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
    wrongType(name, v, "a list of strings or one comma-separated string");
  for (int i = 0; i < v.size(); ++i) {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
      fail(name, "[" + std::to_string(i) + "] must be a string, got " + describe(v[i]));
    out.push_back(static_cast<std::string>(v[i]));
  }
  return out;
}

std::string ParamReader::getChoice(const std::string& name, const std::string& def,
                                   const std::vector<std::string>& choices) {
  const std::string s = getString(name, def);
  for (const auto& c : choices)
    if (s == c) return s;
  fail(name, "must be one of " + core::join(choices) + ", got '" + s + "'");
}

std::vector<std::string> ParamReader::unread() const {
  std::vector<std::string> all;
  if (!ros::param::getParamNames(all)) return {};
  const std::string prefix = pnh_.getNamespace() + "/";
  std::set<std::string> extra;
  for (const auto& n : all) {
    if (n.rfind(prefix, 0) != 0) continue;
    std::string rest = n.substr(prefix.size());
    rest = rest.substr(0, rest.find('/'));
    if (!rest.empty() && !read_.count(rest)) extra.insert(rest);
  }
  return {extra.begin(), extra.end()};
}

void ParamReader::warnUnread() const {
  const std::vector<std::string> extra = unread();
  if (extra.empty()) return;
  std::string names, known;
  for (const auto& n : extra) names += (names.empty() ? "" : ", ") + fullName(n);
  for (const auto& n : read_) known += (known.empty() ? "" : ", ") + n;
  ROS_WARN("%s: ignoring unknown parameter%s %s (a typo? this node reads: %s)", node_.c_str(),
           extra.size() > 1 ? "s" : "", names.c_str(), known.c_str());
}

}  // namespace treward::rosio
