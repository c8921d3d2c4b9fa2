# treward run status (irl_learner, treward learn)
state: done
message: "runs/walker2d_s7000/reward.yaml (16 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its episodes last 619 steps, the demos' 1000 (below 0.80 of them); next rootx_vel 1.00, rooty 0.95; demos against demos 0.01"
updated: 2026-12-25T06:08:23Z
