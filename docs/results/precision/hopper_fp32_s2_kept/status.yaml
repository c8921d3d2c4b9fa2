# treward run status (irl_learner, treward learn)
state: done
message: "hopper_fp32_s2_kept/reward.yaml (20 terms); policy and reward of iteration 66 of 75 kept (hopper_fp32_s2_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.85 x the demos' distance per episode (rootx_vel 2.11, the demos' 2.39); episodes 826 steps, the demos' 854; largest gap leg_joint 1.20 spreads)"
updated: 2026-12-25T16:33:04Z
