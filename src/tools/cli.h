#pragma once
// Minimal argument parsing for the `treward` command's sub-commands.
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace treward::cli {

/// Parsed "--key value" / "--flag" arguments of one sub-command.
class Args {
 public:
  /// @param spec   allowed options: name -> help ("" value means a flag without value)
  /// @throw std::invalid_argument for an unknown option or a missing value
  Args(int argc, char** argv, int first, const std::map<std::string, std::string>& spec,
       const std::vector<std::string>& flags = {});
  bool has(const std::string& k) const { return values_.count(k) > 0; }
  std::string str(const std::string& k, const std::string& def) const;
  /// @throw std::invalid_argument naming the option when absent
  std::string required(const std::string& k) const;
  long integer(const std::string& k, long def) const;
  double number(const std::string& k, double def) const;
  bool flag(const std::string& k) const { return has(k); }

 private:
  std::map<std::string, std::string> values_;
};

/// A sub-command: name, one-line help, usage text, entry point (argc/argv after the name).
struct Command {
  std::string name;
  std::string help;
  std::function<int(int, char**)> run;
};

/// Registry filled by each tool file through a static Register object.
std::vector<Command>& commands();
struct Register {
  explicit Register(Command c) { commands().push_back(std::move(c)); }
};

/// Progress line helper: "12.3 min" / "45 s".
std::string duration(double seconds);

}  // namespace treward::cli
