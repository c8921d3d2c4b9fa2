# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 63
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: "does what the demos do (its base covers 1.05 x the demos' distance per episode (rootx_vel 5.92, the demos' 5.64); episodes 1000 steps, the demos' 1000; largest gap ffoot 2.11 spreads, beyond 2.00: it moves otherwise than the demos; next fthigh 1.64, rooty 1.13)"
length_ratio: 1
progress_ratio: 1.049040742
wasserstein: 1.029681767
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
