# treward run status (irl_learner, treward learn)
state: done
message: "runs/ant_s5000/reward.yaml (28 terms)"
completed_iterations: 75
iterations: 75
updated: 2026-12-25T03:48:37Z
