#include "cli.h"

#include <signal.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <sstream>
#include <filesystem>
#include <fstream>


#include "treward/core/numbers.h"
#include "treward/io/package_paths.h"
#include "treward/io/task_file.h"

namespace treward::cli {

std::vector<Command>& commands() {
  static std::vector<Command> c;
  return c;
}

Args::Args(int argc, char** argv, int first, const std::map<std::string, std::string>& spec,
           const std::vector<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + a + "'");
    std::string key = a.substr(2), val;
    const auto eq = key.find('=');
    if (eq != std::string::npos) {
      val = key.substr(eq + 1);
      key = key.substr(0, eq);
    }
    const bool is_flag = std::find(flags.begin(), flags.end(), key) != flags.end();
    if (!spec.count(key) && !is_flag) {
      std::string known;
      for (const auto& kv : spec) known += " --" + kv.first;
      for (const auto& f : flags) known += " --" + f;
      throw std::invalid_argument("unknown option --" + key + " (options:" + known + ")");
    }
    if (!is_flag && eq == std::string::npos) {
      if (i + 1 >= argc) throw std::invalid_argument("option --" + key + " needs a value");
      val = argv[++i];
    }
    values_[key] = val;
  }
}

std::string Args::str(const std::string& k, const std::string& def) const {
  auto it = values_.find(k);
  return it == values_.end() ? def : it->second;
}

std::string Args::required(const std::string& k) const {
  auto it = values_.find(k);
  if (it == values_.end() || it->second.empty())
    throw std::invalid_argument("missing required option --" + k);
  return it->second;
}

long Args::integer(const std::string& k, long def, long lo, long hi) const {
  auto it = values_.find(k);
  if (it == values_.end()) return def;
  return static_cast<long>(core::parseInteger(it->second, "--" + k, lo, hi));
}

double Args::number(const std::string& k, double def, double lo, double hi) const {
  auto it = values_.find(k);
  if (it == values_.end()) return def;
  return core::parseNumber(it->second, "--" + k, lo, hi);
}

std::uint64_t Args::seed(const std::string& k, std::uint64_t def) const {
  auto it = values_.find(k);
  if (it == values_.end()) return def;
  return static_cast<std::uint64_t>(
      core::parseInteger(it->second, "--" + k, 0, std::numeric_limits<std::int64_t>::max()));
}

std::string duration(double s) {
  char buf[32];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}


std::string trainProgressLine(const std::string& tag, const learn::TrainProgress& p,
                              long total_steps, bool with_learned) {
  const double eta =
      p.env_steps_per_s > 0 ? static_cast<double>(total_steps - p.env_steps) / p.env_steps_per_s : 0;
  char learned[48] = "";
  if (with_learned) std::snprintf(learned, sizeof learned, "  learned %.1f", p.recent_return_train);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "[%s] %ld/%ld steps  episodes %d  return(last 10) %.1f%s  updates/s %.0f  "
                "env steps/s %.0f  ETA %s",
                tag.c_str(), p.env_steps, total_steps, p.episodes, p.recent_return_gt, learned,
                p.updates_per_s, p.env_steps_per_s, duration(eta).c_str());
  return buf;
}

std::vector<std::string> splitList(const std::string& s) {
  std::string t = s;
  for (char& c : t)
    if (c == ',') c = ' ';
  std::istringstream is(t);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

namespace {

// The DemoSource options as command-line flags.
class FlagOptions : public rosio::DemoOptionReader {
 public:
  explicit FlagOptions(const Args& a) : a_(a) {}
  std::string text(const rosio::DemoOption& o, const std::string& def) override { return a_.str(o.flag, def); }
  std::string path(const rosio::DemoOption& o) override { return a_.str(o.flag, ""); }
  std::vector<std::string> list(const rosio::DemoOption& o) override { return splitList(a_.str(o.flag, "")); }
  bool enabled(const rosio::DemoOption& o, bool def) override { return a_.flag(o.flag) ? !def : def; }
  double number(const rosio::DemoOption& o, double def) override { return a_.number(o.flag, def); }
  bool given(const rosio::DemoOption& o) override { return a_.has(o.flag); }
  long count(const rosio::DemoOption& o) override { return a_.integer(o.flag, 0, 0, std::numeric_limits<int>::max()); }
  [[noreturn]] void fail(const rosio::DemoOption& o, const std::string& why) override {
    throw std::invalid_argument("--" + std::string(o.flag) + ": " + why);
  }

 private:
  const Args& a_;
};

bool isValueless(const rosio::DemoOption& o) { return std::string(o.param) == "joint_velocities"; }

}  // namespace

void addDemoOptionFlags(std::map<std::string, std::string>& spec, std::vector<std::string>& flags) {
  for (const rosio::DemoOption& o : rosio::demoOptions()) {
    if (isValueless(o))
      flags.push_back(o.flag);
    else
      spec[o.flag] = o.help;
  }
}

bool isDemoOptionFlag(const std::string& flag) {
  for (const rosio::DemoOption& o : rosio::demoOptions())
    if (flag == o.flag) return true;
  return false;
}

void printDemoOptionFlags() {
  std::printf("reading the bag:\n");
  for (const rosio::DemoOption& o : rosio::demoOptions()) std::printf("  --%-18s %s\n", o.flag, o.help);
}

void readDemoOptionFlags(const Args& a, rosio::DemoSource& src) {
  FlagOptions options(a);
  rosio::readDemoOptions(options, src);
}

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_stop_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag is set in a signal handler");
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[3];

extern "C" void onStopSignal(int sig) {
  g_stop_signal = sig;
  g_stop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal: the default action, the process ends at once
  for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &sa, &g_previous[i]);
}

StopSignals::~StopSignals() {
  for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &g_previous[i], nullptr);
}

const std::atomic<bool>* StopSignals::flag() const { return &g_stop; }

int StopSignals::signal() const { return g_stop_signal; }

std::string StopSignals::name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(sig);
  }
}

std::string shellCommand(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& a : args) {
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-./:=,+@%") == std::string::npos;
    std::string w = plain ? a : "'";
    if (!plain) {
      for (char c : a) w += c == '\'' ? std::string("'\\''") : std::string(1, c);
      w += "'";
    }
    out += (out.empty() ? "" : " ") + w;
  }
  return out;
}

}  // namespace treward::cli
