# treward run status (irl_learner, treward learn)
state: done
message: "runs/w2_second_bag_long_drop_unhealthy_target_entropy_-12/reward.yaml (16 terms)"
completed_iterations: 195
iterations: 195
updated: 2026-12-24T14:54:18Z
