# treward run status (irl_learner, treward learn)
state: done
message: "runs/walker2d_s6000/reward.yaml (16 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its episodes last 176 steps, the demos' 1000 (below 0.80 of them); largest gap thigh_left_joint 2.02 spreads (limit 2.00); next rootz 1.46, rootx_vel 1.16; demos against demos 0.01"
updated: 2026-12-25T05:01:19Z
