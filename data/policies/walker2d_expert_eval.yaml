task: walker2d
env_steps: 900000
# the 900k-step checkpoint of the seed-1 run (docs/data.md; 3 x 10 episodes from reset seeds
# 3000000+, the docs/RESULTS.md evaluation: 4027 +- 27); evaluated with
# treward record-demo --task walker2d --policy data/policies/walker2d_expert.bin --episodes 30 --seed 900000
#     --non-expert-episodes 0 --tf-episodes 0 --actions deterministic --out /tmp/w.bag
eval_episodes: 30
return_mean: 4018.26
return_std: 29.367
returns: [3985.60, 4052.90, 4012.10, 4028.50, 3966.40, 4040.70, 4022.70, 4026.00, 4006.90, 4034.40, 4012.20, 4101.40, 3972.70, 4020.80, 4012.80, 3990.50, 3995.50, 4006.80, 3991.40, 4002.30, 4048.70, 4002.60, 4011.00, 4042.40, 4073.90, 4002.50, 3976.40, 4047.20, 4017.60, 4042.80]
