# treward evaluate --reward /work/main/runs/ablation_half_cheetah_quick/uniform_init/reward.yaml --policy /work/main/runs/ablation_half_cheetah_quick/uniform_init/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 57.56*rootx_vel - 1.543*rooty_vel + 0.7987*ffoot_vel - 14.9*rootx_vel*rooty_vel - 43.93*rootx_vel*ffoot_vel - 7.957*rooty_vel*ffoot_vel - 41.32*rootx_vel*rooty_vel*ffoot_vel + 8.811*ffoot + 51.42*ffoot*rootx_vel + 30.54*rootx_vel^2 + 81.44*ffoot*rootx_vel^2 + 135.1*rootx_vel^3
reward_parameters: 12
config:
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: /work/main/runs/ablation_half_cheetah_quick/uniform_init/policy.bin
  pooled:
    episodes: 30
    return_mean: 3382.127301
    return_std: 242.2447584
    mean_x_velocity: 3.825885852
    mean_length: 1000
  std_of_seed_means: 123.6301539
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3336.324542
        return_std: 244.6957698
        mean_x_velocity: 3.778393608
        mean_length: 1000
        returns: [3679.687966, 3442.063431, 3298.030578, 3595.722942, 3292.4267, 3238.410977, 3313.017833, 3489.215796, 3280.304645, 2734.364549]
        x_velocities: [4.129905033, 3.888079126, 3.742884774, 4.039484431, 3.734238073, 3.679990521, 3.757633486, 3.934805658, 3.720764748, 3.156150233]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3551.156032
        return_std: 217.6744775
        mean_x_velocity: 3.996485832
        mean_length: 1000
        returns: [3771.477462, 3335.825762, 3402.151209, 3718.670224, 3387.276519, 3766.188817, 3520.162755, 3256.197723, 3416.019755, 3937.590099]
        x_velocities: [4.217904904, 3.779023921, 3.847259927, 4.170093885, 3.836438249, 4.213186586, 3.960962764, 3.697485874, 3.858556939, 4.383945269]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3258.901329
        return_std: 151.4467764
        mean_x_velocity: 3.702778117
        mean_length: 1000
        returns: [3142.271702, 3250.927319, 3123.370034, 3335.809313, 3390.671555, 2961.220004, 3220.216749, 3263.590924, 3377.94157, 3522.994124]
        x_velocities: [3.584506521, 3.695580499, 3.570351397, 3.777294266, 3.836858215, 3.398912817, 3.663894164, 3.705378504, 3.821150765, 3.973854025]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5639.95614
    return_std: 61.33952041
    mean_x_velocity: 6.058532234
    mean_length: 1000
  std_of_seed_means: 12.81281263
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5626.714474
        return_std: 40.37163878
        mean_x_velocity: 6.045406152
        mean_length: 1000
        returns: [5670.926512, 5564.906078, 5606.295614, 5627.582219, 5642.305869, 5698.496953, 5600.122308, 5613.043252, 5578.336339, 5665.129598]
        x_velocities: [6.092455107, 5.980505745, 6.025123054, 6.046277447, 6.061758187, 6.117106134, 6.018087268, 6.031368076, 5.996536386, 6.084844114]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5635.865019
        return_std: 76.98615202
        mean_x_velocity: 6.055015535
        mean_length: 1000
        returns: [5740.795305, 5508.353431, 5657.983064, 5599.708524, 5708.45508, 5710.299066, 5514.178727, 5590.247435, 5685.357194, 5643.27236]
        x_velocities: [6.160380203, 5.92323902, 6.079091017, 6.01886863, 6.126557826, 6.131562848, 5.934895532, 6.008474008, 6.104181217, 6.062905045]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5657.288927
        return_std: 56.90666894
        mean_x_velocity: 6.075175014
        mean_length: 1000
        returns: [5698.673936, 5607.682882, 5588.139721, 5608.342697, 5740.790105, 5620.475944, 5632.441964, 5706.214454, 5748.904439, 5621.223131]
        x_velocities: [6.120290483, 6.025886103, 6.004587409, 6.02667108, 6.157616057, 6.036842064, 6.047678823, 6.12256541, 6.170204658, 6.039408056]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 0.6429691181
correlation:
  pearson: 0.9973681938
  pearson_without_learner: 0.9995747163
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5606.869722, 50531.0405, 1000]
    - [expert_policy_rollouts, 5624.405185, 49881.17304, 1000]
    - [expert_policy_rollouts, 5616.655601, 49970.82446, 1000]
    - [expert_policy_rollouts, 5594.431746, 50206.94678, 1000]
    - [expert_policy_rollouts, 5691.660904, 51833.46597, 1000]
    - [expert_policy_rollouts, 5661.33955, 50928.8035, 1000]
    - [expert_policy_rollouts, 5553.067325, 49366.54607, 1000]
    - [expert_policy_rollouts, 5666.927337, 52669.92358, 1000]
    - [expert_policy_rollouts, 5653.474002, 51714.54702, 1000]
    - [expert_policy_rollouts, 5624.070541, 50883.17324, 1000]
    - [expert_policy_rollouts, 5616.549071, 51349.4239, 1000]
    - [expert_policy_rollouts, 5711.550922, 53187.08885, 1000]
    - [expert_policy_rollouts, 5670.81147, 51296.05573, 1000]
    - [expert_policy_rollouts, 5652.86555, 50480.49198, 1000]
    - [expert_policy_rollouts, 5683.53291, 52343.77201, 1000]
    - [expert_policy_rollouts, 5587.838547, 50469.26964, 1000]
    - [expert_policy_rollouts, 5657.098791, 50736.90716, 1000]
    - [expert_policy_rollouts, 5713.166104, 52139.73005, 1000]
    - [expert_policy_rollouts, 5620.013315, 50383.82416, 1000]
    - [expert_policy_rollouts, 5599.58568, 50397.52242, 1000]
    - [expert_policy_rollouts, 5777.899189, 54458.61855, 1000]
    - [expert_policy_rollouts, 5589.613914, 50138.95103, 1000]
    - [expert_policy_rollouts, 5663.894599, 51538.62138, 1000]
    - [expert_policy_rollouts, 5681.955439, 51836.60544, 1000]
    - [expert_policy_rollouts, 5491.572499, 47819.44823, 1000]
    - [expert_policy_rollouts, 5667.094429, 52678.31964, 1000]
    - [expert_policy_rollouts, 5609.370264, 49597.33938, 1000]
    - [expert_policy_rollouts, 5664.687068, 51327.7722, 1000]
    - [expert_policy_rollouts, 5643.495763, 50940.91605, 1000]
    - [expert_policy_rollouts, 5568.981601, 49951.81274, 1000]
    - [expert_policy_rollouts, 5703.370383, 52164.30904, 1000]
    - [expert_policy_rollouts, 5669.212104, 51776.28083, 1000]
    - [expert_policy_rollouts, 5636.828758, 50991.5979, 1000]
    - [expert_policy_rollouts, 5687.879326, 52290.96697, 1000]
    - [expert_policy_rollouts, 5571.773934, 48826.93496, 1000]
    - [expert_policy_rollouts, 5615.938274, 50573.13293, 1000]
    - [expert_policy_rollouts, 5565.794153, 49239.93449, 1000]
    - [expert_policy_rollouts, 5613.227516, 50545.79272, 1000]
    - [expert_policy_rollouts, 5674.989732, 52404.09775, 1000]
    - [expert_policy_rollouts, 5578.039538, 50243.8086, 1000]
    - [expert_policy_rollouts, 5679.422712, 51240.76131, 1000]
    - [expert_policy_rollouts, 5507.31518, 48931.10115, 1000]
    - [expert_policy_rollouts, 5682.240744, 52841.33262, 1000]
    - [expert_policy_rollouts, 5571.854482, 49838.62628, 1000]
    - [expert_policy_rollouts, 5616.011376, 50592.88582, 1000]
    - [expert_policy_rollouts, 5627.243964, 51622.89384, 1000]
    - [expert_policy_rollouts, 5551.539162, 49140.7877, 1000]
    - [expert_policy_rollouts, 5642.677896, 51109.96633, 1000]
    - [expert_policy_rollouts, 5675.702021, 51757.41095, 1000]
    - [expert_policy_rollouts, 5657.47645, 51841.51403, 1000]
    - [non_expert_demos, 2174.461132, -3967.648113, 1000]
    - [non_expert_demos, 2238.504833, -3588.400453, 1000]
    - [non_expert_demos, 2381.159331, -2067.094268, 1000]
    - [non_expert_demos, 2290.359535, -2998.061284, 1000]
    - [non_expert_demos, 2030.073683, -5370.085991, 1000]
    - [non_expert_demos, 2463.701224, -1384.657356, 1000]
    - [non_expert_demos, 2285.122749, -3046.026768, 1000]
    - [non_expert_demos, 2283.553456, -3072.306461, 1000]
    - [non_expert_demos, 2126.655732, -4461.37823, 1000]
    - [non_expert_demos, 2286.56797, -2997.51977, 1000]
    - [non_expert_demos, 2312.804213, -2802.971002, 1000]
    - [non_expert_demos, 2064.029238, -4942.994641, 1000]
    - [non_expert_demos, 2453.879998, -1618.326898, 1000]
    - [non_expert_demos, 1957.985227, -5935.601623, 1000]
    - [non_expert_demos, 2253.091117, -3125.816888, 1000]
    - [non_expert_demos, 2369.583829, -2259.582641, 1000]
    - [non_expert_demos, 2397.543881, -2077.374634, 1000]
    - [non_expert_demos, 2465.650439, -1480.282858, 1000]
    - [non_expert_demos, 2194.465919, -4105.340905, 1000]
    - [non_expert_demos, 2262.963228, -3246.910404, 1000]
    - [learner_rollouts, 3609.879722, 14845.42365, 1000]
    - [learner_rollouts, 3342.838608, 11221.62739, 1000]
    - [learner_rollouts, 3666.172978, 15527.3003, 1000]
    - [learner_rollouts, 3283.579995, 10777.79241, 1000]
    - [learner_rollouts, 2814.415198, 5368.178481, 1000]
    - [learner_rollouts, 3204.246338, 9929.049394, 1000]
    - [learner_rollouts, 3692.198555, 15753.88206, 1000]
    - [learner_rollouts, 2999.380693, 7440.635065, 1000]
    - [learner_rollouts, 3378.345162, 11984.51624, 1000]
    - [learner_rollouts, 3398.922621, 12215.49594, 1000]
    - [learner_rollouts, 3550.850935, 14478.55204, 1000]
    - [learner_rollouts, 3363.081269, 11541.16624, 1000]
    - [learner_rollouts, 3231.764619, 10160.3366, 1000]
    - [learner_rollouts, 3308.877691, 11097.30226, 1000]
    - [learner_rollouts, 3512.424301, 13900.50269, 1000]
    - [learner_rollouts, 3298.963019, 11065.6647, 1000]
    - [learner_rollouts, 3444.720638, 13109.70618, 1000]
    - [learner_rollouts, 3480.855714, 13184.23212, 1000]
    - [learner_rollouts, 3300.496309, 11112.1969, 1000]
    - [learner_rollouts, 3572.395054, 14689.35395, 1000]
    - [learner_rollouts, 3664.285861, 15716.78688, 1000]
    - [learner_rollouts, 3418.315134, 12740.34262, 1000]
    - [learner_rollouts, 3672.687033, 15741.36167, 1000]
    - [learner_rollouts, 3531.231982, 13287.42986, 1000]
    - [learner_rollouts, 3473.199067, 13231.43746, 1000]
    - [learner_rollouts, 3548.081151, 13592.95594, 1000]
    - [learner_rollouts, 3389.956661, 12120.74353, 1000]
    - [learner_rollouts, 3814.764, 17887.05412, 1000]
    - [learner_rollouts, 3609.765915, 14483.72535, 1000]
    - [learner_rollouts, 3540.229145, 14024.38453, 1000]
    - [learner_rollouts, 3427.801689, 12633.33585, 1000]
    - [learner_rollouts, 3507.947186, 13714.66827, 1000]
    - [learner_rollouts, 3374.568614, 11882.51685, 1000]
    - [learner_rollouts, 3522.835383, 13832.95418, 1000]
    - [learner_rollouts, 3597.213993, 14627.23155, 1000]
    - [learner_rollouts, 3574.507145, 14472.49767, 1000]
    - [learner_rollouts, 3078.653659, 8624.973868, 1000]
    - [learner_rollouts, 3563.699794, 14595.60686, 1000]
    - [learner_rollouts, 3314.05952, 11860.43272, 1000]
    - [learner_rollouts, 3418.426834, 12357.73438, 1000]
    - [learner_rollouts, 3223.374376, 10481.24172, 1000]
    - [learner_rollouts, 3405.194506, 12594.68451, 1000]
    - [learner_rollouts, 3411.218378, 12374.15707, 1000]
    - [learner_rollouts, 3572.741531, 14520.47222, 1000]
    - [learner_rollouts, 3645.354776, 15307.92292, 1000]
    - [learner_rollouts, 3412.556081, 12728.73731, 1000]
    - [learner_rollouts, 3175.029251, 9712.679355, 1000]
    - [learner_rollouts, 3638.527871, 15221.43035, 1000]
    - [learner_rollouts, 3291.692885, 11260.60592, 1000]
    - [learner_rollouts, 3268.892659, 10861.67197, 1000]
    - [learner_rollouts, 3344.147982, 11748.83684, 1000]
    - [learner_rollouts, 3236.883557, 10591.26413, 1000]
    - [learner_rollouts, 3567.689682, 14245.06389, 1000]
    - [learner_rollouts, 3164.790092, 9285.619864, 1000]
    - [learner_rollouts, 3481.800072, 13673.9332, 1000]
    - [learner_rollouts, 3208.332723, 9671.709229, 1000]
    - [learner_rollouts, 3305.768029, 11268.06206, 1000]
    - [learner_rollouts, 3576.839738, 14419.60073, 1000]
    - [learner_rollouts, 3265.625531, 10774.87013, 1000]
    - [learner_rollouts, 3455.692411, 12722.74772, 1000]
    - [learner_rollouts, 3378.5982, 11871.5159, 1000]
    - [learner_rollouts, 3504.067796, 13507.49203, 1000]
    - [learner_rollouts, 3604.644397, 14771.44407, 1000]
    - [learner_rollouts, 3588.28594, 14582.5934, 1000]
    - [learner_rollouts, 3620.083328, 15241.93269, 1000]
    - [learner_rollouts, 3084.036824, 8467.485481, 1000]
    - [learner_rollouts, 3557.337024, 14208.39644, 1000]
    - [learner_rollouts, 3350.610748, 11603.42643, 1000]
    - [learner_rollouts, 3534.637272, 13997.73608, 1000]
    - [learner_rollouts, 3512.968141, 13576.38964, 1000]
    - [learner_rollouts, 3609.997854, 15034.20269, 1000]
    - [learner_rollouts, 3178.576786, 9663.046535, 1000]
    - [learner_rollouts, 3514.03911, 13456.00437, 1000]
    - [learner_rollouts, 3690.873425, 15746.41157, 1000]
    - [learner_rollouts, 3737.119458, 16413.53967, 1000]
    - [learner_rollouts, 3648.42938, 15569.07247, 1000]
    - [learner_rollouts, 3255.917311, 10549.85749, 1000]
    - [learner_rollouts, 3483.952298, 13245.24361, 1000]
    - [learner_rollouts, 3542.017769, 14316.61466, 1000]
    - [learner_rollouts, 3672.618306, 15400.28849, 1000]
wasserstein:
  w1: 1.102217131
  w2: 1.131008347
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.150843225
