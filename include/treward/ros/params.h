#pragma once
/// @file params.h
/// @brief One typed reader for the private parameters of every treward node.
///
/// `ros::NodeHandle::param` falls back to the default when a parameter has the wrong type, so
/// `_resume:=1` (an int) leaves a bool `resume` false without a word. ParamReader instead
/// refuses a value of the wrong type or out of range with an error that names the parameter,
/// the type expected and the value received, and it can list the parameters that were set
/// but never read (a typo such as `_reusme:=true`).
#include <limits>
#include <stdexcept>
#include <set>
#include <string>
#include <vector>

#include <ros/node_handle.h>

namespace treward::rosio {

/// @brief Thrown for a parameter of the wrong type or value; what() names it.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief Typed, range-checked reads of one node's private parameters.
///
/// Every getter returns @p def when the parameter is not set. Doubles accept integers
/// (`rate:=100`); strings accept integers (`out:=2024`, which roslaunch types as an int).
class ParamReader {
 public:
  /// @param pnh the node's private handle ("~"); @param node the node's name, for messages.
  ParamReader(const ros::NodeHandle& pnh, std::string node);

  /// @throw ParamError when set but not a bool.
  bool getBool(const std::string& name, bool def);
  /// True when the parameter is set (it is then read, for warnUnread()).
  bool has(const std::string& name);
  /// @throw ParamError when set but not an integer, or outside [lo, hi].
  int getInt(const std::string& name, int def, int lo = std::numeric_limits<int>::min(),
             int hi = std::numeric_limits<int>::max());
  /// @throw ParamError when set but not a number, not finite, or outside [lo, hi].
  double getDouble(const std::string& name, double def,
                   double lo = -std::numeric_limits<double>::max(),
                   double hi = std::numeric_limits<double>::max());
  /// @throw ParamError when set but not a string (or integer); when @p required and empty.
  std::string getString(const std::string& name, const std::string& def, bool required = false);
  /// @brief A file or directory path, resolved as the user typed it (resolveUserPath()).
  /// @throw ParamError as getString().
  std::string getPath(const std::string& name, const std::string& def = "", bool required = false);
  /// @brief A list of strings, given as a YAML list or as one "a, b c" string.
  /// @throw ParamError when set but neither.
  std::vector<std::string> getStringList(const std::string& name);
  /// @brief A string that must be one of @p choices.
  /// @throw ParamError otherwise, listing the choices.
  std::string getChoice(const std::string& name, const std::string& def,
                        const std::vector<std::string>& choices);

  /// @brief Parameters set under the node's private namespace that no getter asked for
  ///        (nested names count by their first component).
  std::vector<std::string> unread() const;
  /// @brief ROS_WARN once about unread() parameters, naming the ones this node knows.
  void warnUnread() const;

  /// @brief "/ns/name", as messages show it.
  std::string fullName(const std::string& name) const;
  /// @brief The error for @p name with a value that is wrong because of @p why.
  [[noreturn]] void fail(const std::string& name, const std::string& why) const;

 private:
  bool fetch(const std::string& name, XmlRpc::XmlRpcValue& v);
  [[noreturn]] void wrongType(const std::string& name, const XmlRpc::XmlRpcValue& v,
                              const char* expected) const;

  ros::NodeHandle pnh_;
  std::string node_;
  std::set<std::string> read_;
};

/// @brief "the int 1", "the string 'abc'", ...: a received XmlRpc value for messages.
std::string describe(const XmlRpc::XmlRpcValue& v);

}  // namespace treward::rosio
