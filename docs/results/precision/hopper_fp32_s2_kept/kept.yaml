# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 66
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: does what the demos do (its base covers 1.00 x the demos' distance per episode (rootx_vel 2.13, the demos' 2.39); episodes 964 steps, the demos' 854; largest gap rooty 0.55 spreads)
length_ratio: 1.127955982
progress_ratio: 1.003998562
wasserstein: 0.2682297244
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
