#include "treward/learn/learning_job.h"

#include <stdexcept>

#include "treward/core/factored.h"

namespace treward::learn {

IrlConfig configForSelection(IrlConfig cfg, const core::SelectionRecord& sel) {
  if (cfg.profile_expectation && *cfg.profile_expectation != sel.expectation.kind)
    throw std::invalid_argument("the selection's mu_e was computed with expectation '" +
                                core::toString(sel.expectation.kind) + "' but the profile's irl.expectation says '" +
                                core::toString(*cfg.profile_expectation) +
                                "': the IRL uses the selection's (the task file's selection.expectation); "
                                "remove irl.expectation from the profile");
  cfg.expectation = sel.expectation;
  return cfg;
}

IrlInputs irlInputsFromSelection(const core::SelectionRecord& sel, const std::vector<StateTrajectory>& expert) {
  IrlInputs in{sel.model, sel.mu_e, sel.expert_mean_length, stackTrajectories(expert), sel.feature_scale};
  for (const StateTrajectory& t : expert)
    if (t.rows() > 0) in.expert_lengths.push_back(t.rows());
  return in;
}

std::string iterationReport(const IterationRecord& r, const core::RewardModel& model, int iterations) {
  return iterationSummary(r, iterations) + "\n  R = " + model.expression(3) + "\n    = " +
         core::factoredExpression(core::factorReward(model), model.stateNames());
}

LearningOutcome runLearning(const IrlConfig& profile_cfg, const core::SelectionRecord& sel,
                            const std::vector<StateTrajectory>& expert, const std::string& out, bool resume,
                            const LearningCallbacks& cb) {
  const IrlConfig cfg = configForSelection(profile_cfg, sel);
  IrlInputs inputs = irlInputsFromSelection(sel, expert);
  // A refused resume (other settings or another selection) leaves every file as it was: the
  // check comes before IrlLearner and the selection writer touch the run directory.
  if (resume) checkResume(out, cfg, &inputs);
  IrlLearner learner(cfg, std::move(inputs), out);
  learner.setStopFlag(cb.stop_flag);
  core::saveSelectionYaml(sel, out + "/selection.yaml");
  LearningOutcome outcome;
  if (resume) outcome.resumed_from = learner.resume();
  if (cb.started) cb.started(learner.model(), learner.completedIterations());
  while (!learner.finished() && !(cb.should_stop && cb.should_stop())) {
    const IterationRecord r = learner.runIteration(cb.log);
    if (cb.iteration) cb.iteration(r, learner.model());
  }
  outcome.finished = learner.finished();
  outcome.completed = learner.completedIterations();
  outcome.model = learner.model();
  return outcome;
}

}  // namespace treward::learn
