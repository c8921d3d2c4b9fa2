#pragma once
/// @file run_owner.h
/// @brief The one writer of a run directory's status.yaml (docs/architecture.md, "How a run
///        ends"): learn::runLearning() records the learning through it for every front end
///        (`treward learn`, the irl_learner node), and irl_learner records its own early states
///        (waiting for the selection, a failure or a stop before it arrives) through it too.
#include <string>

#include "treward/core/verdict.h"

namespace treward::learn {

/// How a front end signs and explains the status it owns.
struct RunOwnerOptions {
  /// RunStatus::run_id ("" = none; irl_learner: its RewardModel.run_id).
  std::string run_id;
  /// How the user continues a stopped run, quoted in its message: the front end's command
  /// (`treward learn ... --resume`, `resume:=true`).
  std::string resume = "the same command with --resume";
};

/// @brief The status of one run directory, as a small state machine: running (at the start and
///        after each iteration), then done, failed (with the error) or stopped (with how to
///        continue). Every write is atomic (learn::writeRunStatus()).
///
/// Only a run that was accepted gets one: a run refused before (a used directory, a resume with
/// other settings or another selection) leaves its directory byte-identical, status.yaml
/// included, so the front ends create the owner only after those checks.
class RunOwner {
 public:
  /// @param iterations the run's iteration count (RunStatus::iterations)
  RunOwner(std::string dir, int iterations, RunOwnerOptions options = {});

  /// `running` with @p message (default "learning") after @p completed iterations.
  /// @throw std::runtime_error when status.yaml cannot be written (naming it)
  void running(int completed, const std::string& message = "learning") const;
  /// `done`: every iteration is done; @p result names the files the run leaves.
  void done(int completed, const std::string& result) const;
  /// `failed` with @p error.
  void failed(int completed, const std::string& error) const;
  /// `stopped` after @p completed iterations, between iterations (@p in_iteration false) or in
  /// the middle of the next one (its partial work dropped); the message says how to resume.
  void stopped(int completed, bool in_iteration) const;
  /// `stopped` with a message of the caller's (e.g. before anything was learned).
  void stopped(int completed, const std::string& message) const;

  /// The message stopped(completed, in_iteration) writes.
  std::string stoppedMessage(int completed, bool in_iteration) const;
  const std::string& dir() const { return dir_; }
  int iterations() const { return iterations_; }
  const RunOwnerOptions& options() const { return options_; }
  /// The verdict every later status carries (the last iteration's; core::Verdict::word and
  /// summary in status.yaml); not measured = none.
  void setVerdict(const core::Verdict& verdict) const { verdict_ = verdict; }

 private:
  void write(const char* state, const std::string& message, int completed) const;

  std::string dir_;
  int iterations_;
  RunOwnerOptions options_;
  mutable core::Verdict verdict_;
};

}  // namespace treward::learn
