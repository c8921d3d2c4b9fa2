# treward run status (irl_learner, treward learn)
state: done
message: "runs/bounder_s5000_L1/reward.yaml (14 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.90 x the demos' distance per episode (rootx_vel 3.60, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap rooty 8.78 spreads, beyond 2.00: it moves otherwise than the demos; next front_right_knee 2.16, front_left_knee 1.96)"
updated: 2026-12-25T08:52:24Z
