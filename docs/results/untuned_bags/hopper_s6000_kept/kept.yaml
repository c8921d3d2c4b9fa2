# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 59
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: does what the demos do (its base covers 1.06 x the demos' distance per episode (rootx_vel 2.38, the demos' 2.39); episodes 921 steps, the demos' 866; largest gap rooty 0.33 spreads)
length_ratio: 1.062939404
progress_ratio: 1.058438904
wasserstein: 0.2354626216
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
