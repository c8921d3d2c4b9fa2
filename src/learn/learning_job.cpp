#include "treward/learn/learning_job.h"

#include <stdexcept>

#include "treward/core/parallel.h"
#include "treward/learn/adversarial.h"
#include "treward/learn/ground_truth.h"
#include "treward/learn/run_dir.h"
#include "treward/rl/gemm.h"

namespace treward::learn {

RunConfig configForSelection(RunConfig cfg, const io::SelectionRecord& sel) {
  cfg.expectation = sel.expectation;
  return cfg;
}

IrlInputs irlInputsFromSelection(const io::SelectionRecord& sel, const std::vector<StateTrajectory>& expert) {
  IrlInputs in{sel.model, sel.mu_e, sel.expert_mean_length, stackTrajectories(expert), sel.feature_scale, {}};
  for (const StateTrajectory& t : expert)
    if (t.rows() > 0) in.expert_lengths.push_back(t.rows());
  return in;
}

LearningOutcome runLearning(const RunConfig& profile_cfg, const io::SelectionRecord* sel,
                            const std::vector<StateTrajectory>& expert, const std::string& out, bool resume,
                            const LearningCallbacks& cb, const RunOwnerOptions& owner_options) {
  const LearnerKind kind = profile_cfg.learner;
  // The checks that can refuse the run come first: a refused resume (other settings or another
  // selection) leaves every file as it was, status.yaml included.
  RunConfig cfg = profile_cfg;
  IrlInputs inputs;
  int completed = 0;
  if (kind == LearnerKind::Irl) {
    if (!sel) throw std::invalid_argument("IRL needs a feature selection (treward learn --bag, or --selection)");
    cfg = configForSelection(profile_cfg, *sel);
    inputs = irlInputsFromSelection(*sel, expert);
    if (resume) completed = checkResume(out, cfg, &inputs);
  } else {
    if (sel)
      throw std::invalid_argument("a selection does not apply to the " + learnerKindNames().name(kind) +
                                  " learner (it has no transparent reward)");
    if (resume) completed = checkResume(out, profile_cfg, nullptr);
  }
  // Accepted: from here on this run's status is recorded, whatever ends it.
  const RunOwner owner(out, cfg.iterations, owner_options);
  LearningOutcome outcome;
  const auto endEarly = [&](bool in_iteration) {
    const std::string reason = cb.abort_reason ? cb.abort_reason() : std::string();
    if (reason.empty()) {
      outcome.state = "stopped";
      outcome.message = owner.stoppedMessage(completed, in_iteration);
      owner.stopped(completed, in_iteration);
    } else {
      outcome.state = "failed";
      outcome.message = reason + " (stopped after iteration " + std::to_string(completed) + "; " +
                        owner_options.resume + " continues from the last checkpoint)";
      owner.failed(completed, outcome.message);
    }
  };
  try {
    std::unique_ptr<Learner> learner;
    if (kind == LearnerKind::Irl) {
      learner = std::make_unique<IrlLearner>(cfg, std::move(inputs), out);
      io::saveSelectionYaml(*sel, out + "/" + run_files::kSelection);
    } else if (kind == LearnerKind::GroundTruth) {
      learner = std::make_unique<GroundTruthLearner>(profile_cfg, expert, out);
    } else {
      learner = std::make_unique<AdversarialLearner>(profile_cfg, expert, out);
    }
    learner->setStopFlag(cb.stop_flag);
    if (cb.log) {
      const rl::SacConfig& sac = learner->config().train.sac;
      cb.log("SAC update on " + std::to_string(sac.threads) + (sac.threads == 1 ? " thread" : " threads") +
             (profile_cfg.train.sac.threads == 0 ? " (sac.threads auto: " + std::to_string(core::availableCpus()) +
                                                       " CPU(s) for this process)"
                                                 : " (sac.threads)") +
             ", " + (sac.precision == rl::gemm::Precision::Bf16 ? "bf16" : "fp32") + " products" +
             (profile_cfg.train.sac.precision == rl::gemm::Precision::Auto
                  ? std::string(" (sac.precision auto: ") +
                        (rl::gemm::bf16Available() ? "this CPU and build have bf16)" : "no bf16 on this CPU or build)")
                  : std::string(" (sac.precision)")));
    }
    if (resume) outcome.resumed_from = completed = learner->resume();
    if (!learner->history().empty()) {  // a resumed run's last verdict
      outcome.verdict = learner->history().back().verdict;
      owner.setVerdict(outcome.verdict);
    }
    owner.running(completed);
    if (cb.started) cb.started(*learner, learner->completedIterations());
    while (!learner->finished() && !(cb.should_stop && cb.should_stop())) {
      const IterationRecord r = learner->runIteration(cb.log);
      completed = learner->completedIterations();
      outcome.verdict = r.verdict;
      owner.setVerdict(r.verdict);
      owner.running(completed);
      if (cb.iteration) cb.iteration(r, *learner);
    }
    outcome.finished = learner->finished();
    outcome.completed = completed;
    if (const core::RewardModel* m = learner->resultRewardModel()) outcome.model = *m;  // finished: the kept one
    outcome.result = learner->resultFiles();
    if (outcome.finished) {
      outcome.verdict = learner->resultVerdict();  // the kept iteration's check, when one is kept
      owner.setVerdict(outcome.verdict);
      outcome.state = "done";
      outcome.message = outcome.result;
      owner.done(completed, outcome.result);
    } else {
      endEarly(false);
    }
  } catch (const TrainingStopped&) {
    outcome.completed = completed;
    endEarly(true);
  } catch (const std::exception& e) {
    try {
      owner.failed(completed, e.what());
    } catch (const std::exception&) {
      // status.yaml cannot be written: the error the caller gets is the first one
    }
    throw;
  }
  return outcome;
}

}  // namespace treward::learn
