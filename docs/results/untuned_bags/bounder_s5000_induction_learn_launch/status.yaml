# treward run status (irl_learner, treward learn)
state: done
message: "run/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
run_id: "/irl_learner@vm:850:20261225T102607Z"
verdict: does
verdict_summary: "does what the demos do (its base covers 1.00 x the demos' distance per episode (rootx_vel 4.00, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap rooty 1.78 spreads)"
updated: 2026-12-25T10:41:46Z
