# treward run status (irl_learner, treward learn)
state: done
message: "runs/pogo_s5000_L3/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.37 x the demos' distance per episode (rootx_vel 0.28, the demos' 0.76), below 0.80; largest gap rootx_vel 3.85 spreads, beyond 2.00: it moves otherwise than the demos; next knee_vel 1.58, knee 0.91; demos against demos 0.02"
updated: 2026-12-25T09:30:02Z
