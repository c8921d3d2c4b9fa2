# treward run status (irl_learner, treward learn)
state: done
message: "runs/hopper_s5000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (largest gap thigh_joint 1.30 spreads, limit 2.00; demos against demos 0.05; episodes 1000 steps, the demos' 819)"
updated: 2026-12-25T03:38:09Z
