#include "treward/learn/learning_job.h"

#include <stdexcept>

#include "treward/core/factored.h"
#include "treward/core/strings.h"

namespace treward::learn {

void checkSelectionForProfile(const core::SelectionRecord& sel, const IrlConfig& cfg) {
  const auto& a = sel.expectation;
  const auto& b = cfg.expectation;
  const bool gamma_matters = b.kind == core::ExpectationKind::Discounted;
  if (a.kind != b.kind || (gamma_matters && a.gamma != b.gamma)) {
    const auto text = [gamma_matters](const core::ExpectationOptions& o) {
      return "'" + core::toString(o.kind) + "'" + (gamma_matters ? " (gamma " + core::formatNumber(o.gamma, 6) + ")" : "");
    };
    throw std::invalid_argument("the selection's mu_e was computed with expectation " + text(a) +
                                " but the profile's IRL uses " + text(b) +
                                " for mu_a: set selection.expectation in the task file and irl.expectation in "
                                "the profile alike");
  }
}

IrlInputs irlInputsFromSelection(const core::SelectionRecord& sel, const IrlConfig& cfg, RowMatrixXd expert_states) {
  checkSelectionForProfile(sel, cfg);
  return IrlInputs{sel.model, sel.mu_e, sel.expert_mean_length, std::move(expert_states), sel.feature_scale};
}

std::string iterationReport(const IterationRecord& r, const core::RewardModel& model, int iterations) {
  return iterationSummary(r, iterations) + "\n  R = " + model.expression(3) + "\n    = " +
         core::factoredExpression(core::factorReward(model), model.stateNames());
}

LearningOutcome runLearning(const IrlConfig& cfg, const core::SelectionRecord& sel, RowMatrixXd expert_states,
                            const std::string& out, bool resume, const LearningCallbacks& cb) {
  IrlInputs inputs = irlInputsFromSelection(sel, cfg, std::move(expert_states));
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
