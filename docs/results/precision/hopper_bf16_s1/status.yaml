# treward run status (irl_learner, treward learn)
state: done
message: "hopper_bf16_s1/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 1.06 x the demos' distance per episode (rootx_vel 2.17, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap leg_joint 1.54 spreads)"
updated: 2026-12-25T12:15:08Z
