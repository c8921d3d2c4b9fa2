# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 43
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: does what the demos do (its base covers 0.94 x the demos' distance per episode (rootx_vel 2.12, the demos' 2.39); episodes 877 steps, the demos' 826; largest gap thigh_joint 1.12 spreads)
length_ratio: 1.062331953
progress_ratio: 0.9397055199
wasserstein: 0.2911027881
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
