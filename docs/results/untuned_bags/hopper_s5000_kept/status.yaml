# treward run status (irl_learner, treward learn)
state: done
message: "hopper_s5000_kept/reward.yaml (20 terms); policy and reward of iteration 48 of 75 kept (hopper_s5000_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.99 x the demos' distance per episode (rootx_vel 1.94, the demos' 2.40); episodes 1000 steps, the demos' 819; largest gap thigh_joint 1.18 spreads)"
updated: 2026-12-25T16:05:49Z
