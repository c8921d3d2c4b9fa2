# treward run status (irl_learner, treward learn)
state: done
message: "hopper_bf16_s4/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.89 x the demos' distance per episode (rootx_vel 1.81, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap leg_joint 2.64 spreads, beyond 2.00: it moves otherwise than the demos; next thigh_joint 1.59, rootx_vel 0.97)"
updated: 2026-12-25T13:03:05Z
