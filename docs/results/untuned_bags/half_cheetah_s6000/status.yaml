# treward run status (irl_learner, treward learn)
state: done
message: "runs/half_cheetah_s6000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does
verdict_summary: "does what the demos do (largest gap ffoot 0.94 spreads, limit 2.00; demos against demos 0.04; episodes 1000 steps, the demos' 1000)"
updated: 2026-12-25T04:24:55Z
