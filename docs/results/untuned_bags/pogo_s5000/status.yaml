# treward run status (irl_learner, treward learn)
state: done
message: "runs/pogo_s5000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers -0.09 x the demos' distance per episode (rootx_vel -0.07, the demos' 0.76), below 0.80; largest gap rooty 16.59 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 14.93, rootx_vel 6.66; demos against demos 0.02"
updated: 2026-12-25T06:53:54Z
