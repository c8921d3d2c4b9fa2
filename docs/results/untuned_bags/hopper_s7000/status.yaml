# treward run status (irl_learner, treward learn)
state: done
message: "runs/hopper_s7000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its episodes last 296 steps, the demos' 826 (below 0.80 of them); largest gap leg_joint 2.54 spreads (limit 2.00); next rooty 1.43, rootx_vel 0.78; demos against demos 0.02"
updated: 2026-12-25T04:52:39Z
