# treward run status (irl_learner, treward learn)
state: done
message: "runs/walker2d_s5000_L3/reward.yaml (24 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.17 x the demos' distance per episode (rootx_vel 0.93, the demos' 2.97), below 0.80; its episodes last 558 steps, the demos' 1000 (below 0.80 of them); largest gap rootx_vel 1.85 spreads; demos against demos 0.01"
updated: 2026-12-25T10:19:30Z
