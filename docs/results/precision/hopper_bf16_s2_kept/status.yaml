# treward run status (irl_learner, treward learn)
state: done
message: "hopper_bf16_s2_kept/reward.yaml (20 terms); policy and reward of iteration 69 of 75 kept (hopper_bf16_s2_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.58 x the demos' distance per episode (rootx_vel 1.19, the demos' 2.39), below 0.80; largest gap rootx_vel 2.01 spreads, beyond 2.00: it moves otherwise than the demos; next thigh_joint 1.01, rooty 0.43; demos against demos 0.03"
updated: 2026-12-25T16:34:07Z
