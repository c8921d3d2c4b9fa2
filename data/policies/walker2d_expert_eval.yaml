task: walker2d
env_steps: 800000
# the 800k-step checkpoint of the 1e6-step run (docs/data.md); evaluated with
# treward record-demo --task walker2d --policy data/policies/walker2d_expert.bin --episodes 30 --seed 900000
#     --non-expert-episodes 0 --tf-episodes 0 --actions deterministic --out /tmp/w.bag
eval_episodes: 30
return_mean: 3737.95
return_std: 93.889
returns: [3859.00, 3626.30, 3840.30, 3619.20, 3800.10, 3730.40, 3740.30, 3855.10, 3752.80, 3882.70, 3667.10, 3815.60, 3588.50, 3676.20, 3766.50, 3902.70, 3638.00, 3596.80, 3748.10, 3648.60, 3822.40, 3772.90, 3588.00, 3672.80, 3828.60, 3729.40, 3706.80, 3651.10, 3875.40, 3736.70]
