# treward run status (irl_learner, treward learn)
state: done
message: "hopper_bf16_s0_kept/reward.yaml (20 terms); policy and reward of iteration 69 of 75 kept (hopper_bf16_s0_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.73 x the demos' distance per episode (rootx_vel 1.87, the demos' 2.39), below 0.80; largest gap thigh_joint 1.17 spreads; demos against demos 0.03"
updated: 2026-12-25T16:42:04Z
