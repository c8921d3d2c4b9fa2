# treward run status (irl_learner, treward learn)
state: done
message: "runs/half_cheetah_s7000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: largest gap fthigh 2.58 spreads (limit 2.00); next ffoot 2.07, rootz 1.40; demos against demos 0.02"
updated: 2026-12-25T04:47:52Z
