# treward run status (irl_learner, treward learn)
state: done
message: "hopper_bf16_s3/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.91 x the demos' distance per episode (rootx_vel 1.86, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.37 spreads)"
updated: 2026-12-25T12:47:04Z
