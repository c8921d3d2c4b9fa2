#include "treward/learn/run_owner.h"

#include <utility>

#include "treward/learn/run_dir.h"

namespace treward::learn {

RunOwner::RunOwner(std::string dir, int iterations, RunOwnerOptions options)
    : dir_(std::move(dir)), iterations_(iterations), options_(std::move(options)) {}

void RunOwner::write(const char* state, const std::string& message, int completed) const {
  RunStatus st{state, message, completed, iterations_, options_.run_id};
  if (verdict_.measured) {
    st.verdict = verdict_.word();
    st.verdict_summary = verdict_.summary();
  }
  writeRunStatus(dir_, st);
}

void RunOwner::running(int completed, const std::string& message) const { write("running", message, completed); }

void RunOwner::done(int completed, const std::string& result) const { write("done", result, completed); }

void RunOwner::failed(int completed, const std::string& error) const { write("failed", error, completed); }

std::string RunOwner::stoppedMessage(int completed, bool in_iteration) const {
  const std::string n = std::to_string(completed);
  if (!in_iteration) return "stopped after iteration " + n + " of " + std::to_string(iterations_) + "; " +
                            options_.resume + " continues it";
  const std::string during = "stopped during iteration " + std::to_string(completed + 1) + ", whose partial work is dropped";
  if (completed == 0) return during + " (no iteration was complete); " + options_.resume + " starts the run again";
  return during + "; the checkpoint of iteration " + n + " is complete: " + options_.resume + " continues from it";
}

void RunOwner::stopped(int completed, bool in_iteration) const {
  write("stopped", stoppedMessage(completed, in_iteration), completed);
}

void RunOwner::stopped(int completed, const std::string& message) const { write("stopped", message, completed); }

}  // namespace treward::learn
