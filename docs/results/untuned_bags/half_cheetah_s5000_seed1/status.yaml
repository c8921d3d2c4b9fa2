# treward run status (irl_learner, treward learn)
state: done
message: "runs/half_cheetah_s5000_seed1/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 1.04 x the demos' distance per episode (rootx_vel 5.84, the demos' 5.61); episodes 1000 steps, the demos' 1000; largest gap rootz 0.30 spreads)"
updated: 2026-12-25T07:04:57Z
