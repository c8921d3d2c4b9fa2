#pragma once
/// @file run_dir.h
/// @brief The run directory of an IRL run: what a new run may find there, and the status file
///        that tells a script or a user how the run ended.
#include <string>
#include <vector>

namespace treward::learn {

/// The file names of a run directory, in one place (docs/architecture.md, "Run directories").
namespace run_files {
inline constexpr const char* kReward = "reward.yaml";            ///< IRL: the current reward (finished: the kept one)
inline constexpr const char* kMetrics = "metrics.csv";           ///< one row per iteration
inline constexpr const char* kFeatureExpectations = "feature_expectations.csv";  ///< IRL
inline constexpr const char* kPolicy = "policy.bin";             ///< the latest SAC actor (finished: the kept one)
/// A finished run with a kept iteration (RunConfig::keep): which, and why; the last policy.
inline constexpr const char* kKept = "kept.yaml";
inline constexpr const char* kPolicyLast = "policy_last.bin";
/// The evaluation of that last policy (scripts/untuned_bags; not an evaluation*.yaml of the run's).
inline constexpr const char* kLastEvaluation = "last_evaluation.yaml";
inline constexpr const char* kInputs = "inputs.yaml";            ///< IRL: initial model and mu_e
inline constexpr const char* kSettings = "settings.yaml";        ///< every setting of the run
inline constexpr const char* kSelection = "selection.yaml";      ///< IRL: the selection
inline constexpr const char* kInduction = "induction.yaml";      ///< IRL: the induced terms
inline constexpr const char* kStatus = "status.yaml";            ///< how the run stands (RunStatus)
inline constexpr const char* kProgress = "progress.yaml";        ///< the last iteration, for scripts
inline constexpr const char* kCheckpoint = "checkpoint";         ///< folder; state.yaml names its files
inline constexpr const char* kCheckpointState = "checkpoint/state.yaml";
inline constexpr const char* kDiscriminator = "discriminator.bin";        ///< GAIL / AIRL network
inline constexpr const char* kDiscriminatorYaml = "discriminator.yaml";
inline constexpr const char* kDiscriminatorCsv = "discriminator.csv";
/// The URDF a run learned with when its task file's robot.model is `param:<name>` (the robot's
/// robot_description): evaluate and resume read it without the parameter server.
inline constexpr const char* kRobotDescription = "robot_description.urdf";
/// `treward learn`: the bags (and topics) the run learned from; `treward evaluate --run` reads
/// them when not given (a robot's non-expert bag, its expert bag).
inline constexpr const char* kDemos = "demos.yaml";
inline constexpr const char* kEvaluation = "evaluation.yaml";    ///< `treward evaluate --out` (default name)
/// "reward_iter_007.yaml": IRL's reward after iteration @p i.
std::string rewardIter(int i);
/// "evaluation.yaml", "evaluation_paper.yaml", ...: a `treward evaluate --out` file of the run.
bool isEvaluation(const std::string& name);
/// Every name above (evaluation*.yaml and reward_iter_*.yaml by pattern): what a run writes.
bool isRunOutput(const std::string& name);
}  // namespace run_files

/// @brief What to do with a run directory that already holds a run's outputs.
enum class RunDirPolicy {
  Fresh,      ///< refuse a directory that holds a previous run's outputs
  Resume,     ///< continue the run found there (IrlLearner::resume())
  Overwrite,  ///< delete the previous run's outputs (only the files an IRL run writes) first
};

/// @brief The files and directories of an IRL run found in @p dir (reward.yaml,
///        reward_iter_NNN.yaml, metrics.csv, checkpoint/, policy.bin, ...), sorted; other files
///        (e.g. a demo.log) are not listed.
std::vector<std::string> previousRunOutputs(const std::string& dir);

/// @brief Record in @p dir's demos.yaml the bags a run learns from (absolute paths), for
///        `treward evaluate --run`; the CLI and the irl_learner node call it once the run is
///        started. Nothing is written without a bag. Written atomically.
void writeRunDemos(const std::string& dir, const std::string& bag, const std::string& non_expert_bag);

/// @brief Make @p dir ready for a run under @p policy (creates it).
/// @param how_to_resume, how_to_overwrite how the caller's user asks for the other policies
///        (e.g. "--resume", "resume:=true"), quoted in the error.
/// @throw std::runtime_error for Fresh when previousRunOutputs() is not empty, naming the
///        directory, what it holds and the options; or when a file cannot be removed.
void prepareRunDir(const std::string& dir, RunDirPolicy policy, const std::string& how_to_resume,
                   const std::string& how_to_overwrite);

/// @brief The warning for a resume that trains a run on while its directory holds evaluations.
///
/// `treward evaluate --run DIR --out DIR/evaluation*.yaml` measures the policy the run had then;
/// a resume that continues past it (e.g. a finished 400k run extended with a 1e6 profile) leaves
/// those files describing an earlier policy. They are kept (the earlier figure may be wanted), and
/// `treward evaluate` records the iteration it evaluated (`evaluated_run.completed_iterations`),
/// so a reader can tell (scripts/runs_table.py refuses a mismatch).
/// @param completed the iterations the run holds (learn::checkResume())
/// @param iterations the iterations the resumed run will hold
/// @return "" when the resume trains no further or @p dir holds no evaluation*.yaml; else the
///        warning, naming the files, both iterations and the command that evaluates again
std::string staleEvaluationWarning(const std::string& dir, int completed, int iterations);

/// @brief How a run stands, as written to `status.yaml` in its directory.
struct RunStatus {
  std::string state;    ///< running | done | failed | stopped
  std::string message;  ///< what happened (the error for failed)
  int completed_iterations = 0;
  int iterations = 0;
  std::string run_id;   ///< the writer's run id (irl_learner: RewardModel.run_id); "" = none
  /// The ground-truth-free verdict of the last iteration (core::Verdict::word and summary);
  /// "" = none yet
  std::string verdict, verdict_summary;
};

/// @brief Write @p dir/status.yaml atomically (with the time of writing).
/// @throw std::runtime_error when it cannot be written.
void writeRunStatus(const std::string& dir, const RunStatus& status);

/// @brief Read @p dir/status.yaml.
/// @throw std::runtime_error naming the file when it is missing or malformed.
RunStatus readRunStatus(const std::string& dir);

}  // namespace treward::learn
