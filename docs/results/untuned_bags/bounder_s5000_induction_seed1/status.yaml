# treward run status (irl_learner, treward learn)
state: done
message: "/root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_1/run/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (its base covers 0.88 x the demos' distance per episode (rootx_vel 3.49, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap front_right_knee 0.77 spreads)"
updated: 2026-12-25T09:32:09Z
