# treward run status (irl_learner, treward learn)
state: done
message: "runs/walker2d_s5000/reward.yaml (16 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its episodes last 637 steps, the demos' 1000 (below 0.80 of them); largest gap rootx_vel 2.42 spreads (limit 2.00); next rooty 1.02, leg_left_joint 0.42; demos against demos 0.01"
updated: 2026-12-25T04:16:12Z
