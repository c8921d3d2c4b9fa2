#include "treward/learn/ground_truth.h"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "treward/core/random.h"
#include "treward/learn/adversarial.h"
#include "treward/learn/run_dir.h"

namespace treward::learn {

GroundTruthLearner::GroundTruthLearner(RunConfig cfg, const std::vector<StateTrajectory>& expert, std::string run_dir)
    : Learner(std::move(cfg), std::move(run_dir), stackTrajectories(expert), trajectoryLengths(expert)) {
  if (cfg_.learner != LearnerKind::GroundTruth)
    throw std::invalid_argument("GroundTruthLearner: the learner is " + learnerKindNames().name(cfg_.learner) +
                                ", not ground_truth");
  // the checks of the adversarial learners, whose settings and demonstrations it shares
  ExpertTransitions::of(expert, cfg_.train.max_episode_steps);
  if (cfg_.adversarial.hidden.empty()) throw std::invalid_argument("adversarial.hidden: needs at least one hidden layer");
  newTrainer(cfg_.seed, nullptr);  // the rewards the buffer stores are the task's
  if (expert_states_.cols() != trainer_->obsDim())
    throw std::invalid_argument("the expert states have " + std::to_string(expert_states_.cols()) +
                                " dimensions but task " + cfg_.train.task + " observes " +
                                std::to_string(trainer_->obsDim()));
  wasserstein_scale_ = expertScale(expert_states_);
  prepareRunDirectory();
}

GroundTruthLearner::~GroundTruthLearner() = default;

void GroundTruthLearner::begin(int, IterationRecord& rec, const LogFn&) { rec.learning_rate = 0.0; }

void GroundTruthLearner::train(int it, long steps, const LogFn& log) {
  const AdversarialConfig& a = cfg_.adversarial;
  trainInRounds(*trainer_, it, steps, a.update_every, a.warmup, [] {}, [] { return std::nan(""); }, log);
}

void GroundTruthLearner::update(int, const std::vector<Rollout>&, IterationRecord& rec, const LogFn&) {
  rec.grad_norm = std::nan("");  // no discriminator loss
}

std::string GroundTruthLearner::report(const IterationRecord& r) const {
  const std::string verdict = verdictLine(r);
  return adversarialSummary(r, DiscriminatorRecord{}, cfg_.iterations) + (verdict.empty() ? "" : "\n  " + verdict);
}

Learner::Description GroundTruthLearner::describe() const {
  return {"the task's ground-truth reward", run_dir_ + "/" + run_files::kPolicy + " (" +
                                                std::to_string(completedIterations()) +
                                                " iterations on the ground-truth reward)"};
}

io::CheckpointFields GroundTruthLearner::save(const IterationRecord&, const std::string&, const std::string&) {
  // The form of the adversarial learners' checkpoint, as the reference has always written it
  // (checkpoints of either version resume in the other): no discriminator, the untouched state
  // of the discriminator batches' random stream, and their statistics' columns at 0.
  io::CheckpointFields c;
  std::ostringstream rng;
  rng << std::mt19937_64(core::mixedStream(cfg_.seed, core::streams::mixed::kDiscriminatorBatches));
  c.keys.emplace_back("discriminator", io::CheckpointValue::ofText("none"));
  c.keys.emplace_back("rng", io::CheckpointValue::ofText(rng.str()));
  c.columns = discriminatorColumns();
  c.rows.assign(history().size(), std::vector<double>(c.columns.size(), 0.0));
  return c;
}

std::vector<std::string> GroundTruthLearner::restore(const io::CheckpointState& st, const std::string&,
                                                     const std::string&, std::vector<IterationRecord>& history) {
  st.own.text("discriminator");  // present, as the adversarial learners' (its value is none)
  st.own.text("rng");
  for (const std::string& c : discriminatorColumns())
    if (!history.empty() && !st.value(0, c)) throw std::invalid_argument("history_columns: no column '" + c + "'");
  return {};
}

}  // namespace treward::learn
