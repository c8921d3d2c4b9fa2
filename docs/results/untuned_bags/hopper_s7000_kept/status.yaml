# treward run status (irl_learner, treward learn)
state: done
message: "hopper_s7000_kept/reward.yaml (20 terms); policy and reward of iteration 43 of 75 kept (hopper_s7000_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.26 x the demos' distance per episode (rootx_vel 2.24, the demos' 2.39), below 0.80; its episodes last 230 steps, the demos' 826 (below 0.80 of them); largest gap thigh_joint 1.74 spreads; demos against demos 0.02"
updated: 2026-12-25T15:16:23Z
