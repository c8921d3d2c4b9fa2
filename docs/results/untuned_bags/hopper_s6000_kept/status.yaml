# treward run status (irl_learner, treward learn)
state: done
message: "hopper_s6000_kept/reward.yaml (20 terms); policy and reward of iteration 59 of 75 kept (hopper_s6000_kept/kept.yaml)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.05 x the demos' distance per episode (rootx_vel 1.09, the demos' 2.39), below 0.80; its episodes last 92 steps, the demos' 866 (below 0.80 of them); largest gap rootx_vel 2.19 spreads, beyond 2.00: it moves otherwise than the demos; next thigh_joint 1.29, rooty 1.06; demos against demos 0.02"
updated: 2026-12-25T15:40:48Z
