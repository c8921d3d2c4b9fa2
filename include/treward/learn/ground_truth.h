#pragma once
/// @file ground_truth.h
/// @brief The ground-truth reference of the results table: the one learner loop with SAC on the
///        task's own reward (learn::LearnerKind::GroundTruth), at the same budget, iterations and
///        expert-state resets as the imitation learners: the ceiling of an imitation learner at
///        that budget. Nothing is learned but SAC. ROS-free; `treward learn --learner
///        ground_truth` runs it.
#include <string>
#include <vector>

#include "treward/core/types.h"
#include "treward/learn/learner.h"
#include "treward/learn/run_config.h"

namespace treward::learn {

/// @brief The ground-truth reference on the one learner loop (learn::Learner): no network, no
///        files beyond the loop's. SAC trains in the adversarial learners' rounds of
///        adversarial.update_every env steps (without a discriminator), so the reference runs
///        the same env steps as they do; W1 is in units of the expert's per-dimension std.
///        metrics.csv's learning_rate is 0 and its grad_norm NaN. Its checkpoint keeps the
///        form the adversarial learners' has (discriminator: none, their history columns).
class GroundTruthLearner : public Learner {
 public:
  /// @param expert the expert's trajectories (the bag's): the expert-state resets, W1 and the
  ///        verdict
  /// @throw std::invalid_argument if cfg.learner is not ground_truth, there are no
  ///        expert pairs or their dimension is not the task's.
  GroundTruthLearner(RunConfig cfg, const std::vector<StateTrajectory>& expert, std::string run_dir);
  ~GroundTruthLearner() override;

  std::string report(const IterationRecord& r) const override;
  Description describe() const override;

 protected:
  void begin(int it, IterationRecord& rec, const LogFn& log) override;
  void train(int it, long steps, const LogFn& log) override;
  void update(int it, const std::vector<Rollout>& rolls, IterationRecord& rec, const LogFn& log) override;
  io::CheckpointFields save(const IterationRecord& rec, const std::string& checkpoint_dir,
                            const std::string& tag) override;
  std::vector<std::string> restore(const io::CheckpointState& state, const std::string& checkpoint_dir,
                                   const std::string& state_file, std::vector<IterationRecord>& history) override;
};

}  // namespace treward::learn
