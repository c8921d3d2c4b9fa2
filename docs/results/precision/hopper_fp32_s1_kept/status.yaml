# treward run status (irl_learner, treward learn)
state: done
message: "hopper_fp32_s1_kept/reward.yaml (20 terms); policy and reward of iteration 63 of 75 kept (hopper_fp32_s1_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 1.03 x the demos' distance per episode (rootx_vel 2.11, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.03 spreads)"
updated: 2026-12-25T16:25:31Z
