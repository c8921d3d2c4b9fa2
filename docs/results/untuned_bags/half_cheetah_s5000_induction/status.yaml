# treward run status (irl_learner, treward learn)
state: done
message: "runs/half_cheetah_s5000_L3/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.93 x the demos' distance per episode (rootx_vel 5.24, the demos' 5.61); episodes 1000 steps, the demos' 1000; largest gap ffoot 0.52 spreads)"
updated: 2026-12-25T09:54:12Z
