# treward run status (irl_learner, treward learn)
state: done
message: "hopper_bf16_s1_kept/reward.yaml (20 terms); policy and reward of iteration 67 of 75 kept (hopper_bf16_s1_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 1.06 x the demos' distance per episode (rootx_vel 2.17, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap leg_joint 1.54 spreads)"
updated: 2026-12-25T16:43:23Z
