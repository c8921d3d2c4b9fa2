# treward run status (irl_learner, treward learn)
state: done
message: "half_cheetah_s7000_kept/reward.yaml (20 terms); policy and reward of iteration 63 of 75 kept (half_cheetah_s7000_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.98 x the demos' distance per episode (rootx_vel 5.51, the demos' 5.64); episodes 1000 steps, the demos' 1000; largest gap ffoot 1.80 spreads)"
updated: 2026-12-25T15:57:05Z
