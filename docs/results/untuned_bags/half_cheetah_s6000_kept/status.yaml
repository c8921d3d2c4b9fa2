# treward run status (irl_learner, treward learn)
state: done
message: "half_cheetah_s6000_kept/reward.yaml (20 terms); policy and reward of iteration 70 of 75 kept (half_cheetah_s6000_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.90 x the demos' distance per episode (rootx_vel 5.04, the demos' 5.63); episodes 1000 steps, the demos' 1000; largest gap rootx_vel 0.48 spreads)"
updated: 2026-12-25T15:44:29Z
