#pragma once
// Minimal argument parsing for the `treward` command's sub-commands.
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "treward/io/package_paths.h"
#include "treward/learn/irl.h"
#include "treward/learn/sac_trainer.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/robot.h"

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
  /// @brief The integer value of --k (core::parseInteger: "3e5" is accepted, "1e10" outside
  ///        [lo, hi], "inf", "nan", "2.5" and "12abc" are refused), or @p def when absent.
  /// @throw std::invalid_argument naming --k, the range and the text
  long integer(const std::string& k, long def, long lo = std::numeric_limits<int>::min(),
               long hi = std::numeric_limits<int>::max()) const;
  /// @brief The finite number value of --k in [lo, hi] (core::parseNumber), or @p def.
  /// @throw std::invalid_argument naming --k, the range and the text
  double number(const std::string& k, double def, double lo = -std::numeric_limits<double>::max(),
                double hi = std::numeric_limits<double>::max()) const;
  /// @brief integer() for a seed: any value in [0, 2^63).
  std::uint64_t seed(const std::string& k, std::uint64_t def) const;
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

/// The profile of a command given no --profile (launch/learn.launch's `profile` default says
/// the same for roslaunch).
inline constexpr char kDefaultProfile[] = "quick";


/// @brief Progress line of a SAC training run: "[<tag>] <steps>/<total> steps  episodes N
///        return(last 10) R [learned L]  updates/s U  env steps/s E  ETA T".
std::string trainProgressLine(const std::string& tag, const learn::TrainProgress& p,
                              long total_steps, bool with_learned);

/// @brief Words of a list option: split on commas and white space ("a,b c" = a, b, c).
std::vector<std::string> splitList(const std::string& s);

/// @brief Add the bag-reading options of a DemoSource (rosio::demoOptions(): --topic,
///        --time-gap, ...; --no-velocities as a flag) to a command's @p spec and @p flags.
void addDemoOptionFlags(std::map<std::string, std::string>& spec, std::vector<std::string>& flags);
/// @brief Whether --@p flag is one of them (a help text lists them apart).
bool isDemoOptionFlag(const std::string& flag);
/// @brief Print them as a help section ("reading the bag:").
void printDemoOptionFlags();
/// @brief Fill @p src from them (rosio::readDemoOptions()).
/// @throw std::invalid_argument "--<flag>: ..." for a bad value.
void readDemoOptionFlags(const Args& a, rosio::DemoSource& src);

/// @brief While it lives, SIGINT, SIGTERM and SIGHUP raise a stop flag instead of ending the
///        process (`treward learn`: Ctrl-C, `kill`, Slurm's scancel and time limit, a closed
///        terminal), so that the learner ends the iteration in progress within milliseconds and
///        the run is recorded `stopped`. A second such signal ends the process at once (the
///        default action). The destructor restores the previous handlers.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// The flag to hand to the learner (learn::LearningCallbacks::stop_flag).
  const std::atomic<bool>* flag() const;
  bool raised() const { return flag()->load(); }
  /// The signal that raised the flag (0 = none yet).
  int signal() const;
  /// The exit status of a process ended by @p sig: 128 + @p sig (130 SIGINT, 143 SIGTERM).
  static int exitStatus(int sig) { return 128 + sig; }
  /// "SIGINT", "SIGTERM", "SIGHUP".
  static std::string name(int sig);
};

/// @brief @p args as a shell command line: each word as it is, or in single quotes when it holds
///        anything a shell would read otherwise.
std::string shellCommand(const std::vector<std::string>& args);

}  // namespace treward::cli
