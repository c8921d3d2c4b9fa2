# treward run status (irl_learner, treward learn)
state: done
message: "runs/w2_long_drop_unhealthy_target_entropy_-12_seed2/reward.yaml (16 terms)"
completed_iterations: 195
iterations: 195
updated: 2026-12-24T14:52:21Z
