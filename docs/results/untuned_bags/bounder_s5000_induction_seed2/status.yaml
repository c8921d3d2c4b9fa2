# treward run status (irl_learner, treward learn)
state: done
message: "/root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_2/run/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.23 x the demos' distance per episode (rootx_vel 0.92, the demos' 4.00), below 0.80; largest gap rooty 20.66 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 5.30, front_left_hip 4.79; demos against demos 0.03"
updated: 2026-12-25T09:45:24Z
