# treward run status (irl_learner, treward learn)
state: done
message: "runs/half_cheetah_s6000_seed1/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.88 x the demos' distance per episode (rootx_vel 4.94, the demos' 5.63); episodes 1000 steps, the demos' 1000; largest gap rooty 0.65 spreads)"
updated: 2026-12-25T07:37:10Z
