# treward run status (irl_learner, treward learn)
state: done
message: "runs/bounder_s5000_L3/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 1.00 x the demos' distance per episode (rootx_vel 4.00, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap rooty 1.78 spreads)"
updated: 2026-12-25T09:07:59Z
