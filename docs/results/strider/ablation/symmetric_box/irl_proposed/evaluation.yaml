# treward evaluate --reward runs/strider_ne_seed0/reward.yaml --policy runs/strider_ne_seed0/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/strider.yaml
ground_truth: true
reward_expression: 58.77*back_knee_vel + 18.36*front_knee_vel - 320.2*back_knee_vel*front_knee_vel - 641.5*back_knee_vel^2 + 467.1*back_knee_vel^2*front_knee_vel + 21.59*rootz - 4.044*front_hip - 0.6656*front_hip_vel - 15.24*rootz*front_hip - 135.8*rootz*front_hip_vel + 0.9247*front_hip*front_hip_vel + 520.3*rootz*front_hip*front_hip_vel
reward_parameters: 12
config:
  protocol: gymnasium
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
  policy_file: runs/strider_ne_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: -97.13735028
    return_std: 908.8090135
    mean_x_velocity: 0.2630437928
    mean_length: 1000
  std_of_seed_means: 238.7418681
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 66.70745219
        return_std: 11.3178483
        mean_x_velocity: 0.2670946718
        mean_length: 1000
        returns: [82.29224256, 46.60779096, 67.43616911, 54.83850933, 58.61336899, 58.64716333, 68.7299945, 75.47489837, 71.72622305, 82.70816175]
        x_velocities: [0.2829847377, 0.2423450356, 0.2673807987, 0.2581557306, 0.2591039981, 0.2588255359, 0.2724724959, 0.2751841499, 0.2700897538, 0.284404482]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -434.7210115
        return_std: 1518.717312
        mean_x_velocity: 0.2429874378
        mean_length: 1000
        returns: [66.79674875, 48.15803683, 78.8305585, 95.65475031, 68.99449202, 55.68322798, 62.26073886, -4990.600422, 105.0107141, 62.00103964]
        x_velocities: [0.2651678055, 0.2474743336, 0.2817035853, 0.2988386355, 0.2686679337, 0.2552332168, 0.2646053166, -0.02444408446, 0.3103467128, 0.2622809229]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 76.60150851
        return_std: 13.34406396
        mean_x_velocity: 0.2790492686
        mean_length: 1000
        returns: [89.78007478, 54.41141194, 76.73622495, 84.30176297, 60.17713645, 63.38704971, 74.31006397, 75.17518478, 95.78078405, 91.95539147]
        x_velocities: [0.2985540832, 0.2558552349, 0.277181397, 0.2862145626, 0.2603003981, 0.2664630481, 0.272970916, 0.2775444636, 0.3017804756, 0.2936281068]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: strider/expert/policy.bin
  pooled:
    episodes: 30
    return_mean: 1735.273913
    return_std: 30.19264606
    mean_x_velocity: 1.938299529
    mean_length: 1000
  std_of_seed_means: 9.869352179
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1737.67002
        return_std: 24.85709515
        mean_x_velocity: 1.938884205
        mean_length: 1000
        returns: [1715.339728, 1748.08092, 1780.995205, 1724.600859, 1713.459578, 1743.994902, 1736.070411, 1776.485261, 1700.409422, 1737.263919]
        x_velocities: [1.915561912, 1.948622325, 1.985099061, 1.928251573, 1.911941342, 1.947245314, 1.938660824, 1.974649869, 1.901077603, 1.937732224]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1745.983847
        return_std: 37.85226726
        mean_x_velocity: 1.94949938
        mean_length: 1000
        returns: [1704.703994, 1741.795491, 1725.807344, 1713.332249, 1725.553459, 1778.261368, 1695.908634, 1772.603501, 1786.474944, 1815.397488]
        x_velocities: [1.899577815, 1.952555406, 1.931051443, 1.91325716, 1.928043403, 1.987209099, 1.894710705, 1.974796556, 1.990929188, 2.022863029]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1722.167872
        return_std: 19.79661524
        mean_x_velocity: 1.926515004
        mean_length: 1000
        returns: [1743.744091, 1688.320885, 1721.984, 1703.210957, 1716.668854, 1731.179454, 1712.325917, 1718.702835, 1721.803926, 1763.737798]
        x_velocities: [1.948937532, 1.898142228, 1.928434208, 1.900444879, 1.916354073, 1.930778095, 1.915402031, 1.924221596, 1.922830725, 1.979604667]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 1735.273913
return_ratio: -0.05597810786
learned_return_gap: -1806.270752
correlation:
  pearson: -0.00731895308
  pearson_without_learner: -0.02342767173
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1746.550119, -2625.901475, 1000]
    - [expert_policy_rollouts, 1780.308999, -2761.085246, 1000]
    - [expert_policy_rollouts, 1740.708904, -2790.396164, 1000]
    - [expert_policy_rollouts, 1747.931123, -2534.333795, 1000]
    - [expert_policy_rollouts, 1739.363681, -2466.547576, 1000]
    - [expert_policy_rollouts, 1707.871246, -2700.79164, 1000]
    - [expert_policy_rollouts, 1746.486941, -2581.901671, 1000]
    - [expert_policy_rollouts, 1767.599601, -2545.210816, 1000]
    - [expert_policy_rollouts, 1742.969081, -2672.781246, 1000]
    - [expert_policy_rollouts, 1738.775348, -2942.982273, 1000]
    - [expert_policy_rollouts, 1721.252583, -2569.449153, 1000]
    - [expert_policy_rollouts, 1743.054016, -2555.930194, 1000]
    - [expert_policy_rollouts, 1709.262228, -2793.334633, 1000]
    - [expert_policy_rollouts, 1751.648646, -2709.063909, 1000]
    - [expert_policy_rollouts, 1724.796756, -2709.164148, 1000]
    - [expert_policy_rollouts, 1701.490896, -2707.08042, 1000]
    - [expert_policy_rollouts, 1729.903981, -2609.02917, 1000]
    - [expert_policy_rollouts, 1741.062121, -2722.701718, 1000]
    - [expert_policy_rollouts, 1761.338775, -2845.167545, 1000]
    - [expert_policy_rollouts, 1770.421205, -2754.672697, 1000]
    - [expert_policy_rollouts, 1730.202204, -2774.561671, 1000]
    - [expert_policy_rollouts, 1730.355984, -2553.8368, 1000]
    - [expert_policy_rollouts, 1732.944159, -2783.432704, 1000]
    - [expert_policy_rollouts, 1742.307095, -2743.859543, 1000]
    - [expert_policy_rollouts, 1737.142799, -2653.346641, 1000]
    - [expert_policy_rollouts, 1758.239142, -2594.281258, 1000]
    - [expert_policy_rollouts, 1738.895948, -2630.20379, 1000]
    - [expert_policy_rollouts, 1715.396972, -2815.060017, 1000]
    - [expert_policy_rollouts, 1773.38314, -2741.310664, 1000]
    - [expert_policy_rollouts, 1752.775508, -2588.188315, 1000]
    - [expert_policy_rollouts, 1746.302352, -2542.231484, 1000]
    - [expert_policy_rollouts, 1687.828562, -2649.322536, 1000]
    - [expert_policy_rollouts, 1740.93447, -2590.370127, 1000]
    - [expert_policy_rollouts, 1731.905113, -2715.569834, 1000]
    - [expert_policy_rollouts, 1741.541451, -2796.627078, 1000]
    - [expert_policy_rollouts, 1720.237773, -2498.698246, 1000]
    - [expert_policy_rollouts, 1748.168815, -2614.20588, 1000]
    - [expert_policy_rollouts, 1752.40166, -2640.212093, 1000]
    - [expert_policy_rollouts, 1708.067145, -2570.780433, 1000]
    - [expert_policy_rollouts, 1724.38355, -2625.494392, 1000]
    - [expert_policy_rollouts, 1732.064878, -2484.815541, 1000]
    - [expert_policy_rollouts, 1761.031935, -2738.8599, 1000]
    - [expert_policy_rollouts, 1778.081257, -2694.768478, 1000]
    - [expert_policy_rollouts, 1732.487998, -2648.590522, 1000]
    - [expert_policy_rollouts, 1771.695129, -2746.416253, 1000]
    - [expert_policy_rollouts, 1700.201098, -2861.303227, 1000]
    - [expert_policy_rollouts, 1751.899775, -2574.134705, 1000]
    - [expert_policy_rollouts, 1753.939288, -2796.207109, 1000]
    - [expert_policy_rollouts, 1730.084218, -2638.916166, 1000]
    - [expert_policy_rollouts, 1731.206499, -2677.802972, 1000]
    - [learner_rollouts, 81.47506028, -496.4491692, 1000]
    - [learner_rollouts, 53.80832077, -573.6493047, 1000]
    - [learner_rollouts, 54.0502944, -524.9221527, 1000]
    - [learner_rollouts, 94.72556196, -495.0169373, 1000]
    - [learner_rollouts, 89.23686531, -464.0681988, 1000]
    - [learner_rollouts, 91.49736102, -533.6642769, 1000]
    - [learner_rollouts, 108.8952835, -448.6485601, 1000]
    - [learner_rollouts, 99.86757671, -521.1118182, 1000]
    - [learner_rollouts, 101.7914043, -568.3057151, 1000]
    - [learner_rollouts, 71.60971781, -513.4666756, 1000]
    - [learner_rollouts, 93.91194131, -404.1980546, 1000]
    - [learner_rollouts, 97.71730291, -474.1434905, 1000]
    - [learner_rollouts, 96.55333822, -516.1625874, 1000]
    - [learner_rollouts, 56.51118373, -508.3430386, 1000]
    - [learner_rollouts, 75.52606504, -434.25267, 1000]
    - [learner_rollouts, -170.1565488, -2554.972207, 1000]
    - [learner_rollouts, 65.49416128, -582.0593649, 1000]
    - [learner_rollouts, 65.37880657, -496.954775, 1000]
    - [learner_rollouts, 58.74689429, -507.2426212, 1000]
    - [learner_rollouts, 36.40815547, -589.9596874, 1000]
    - [learner_rollouts, 54.61515632, -625.420468, 1000]
    - [learner_rollouts, 69.54018697, -430.6111481, 1000]
    - [learner_rollouts, 85.11198576, -445.3481574, 1000]
    - [learner_rollouts, 57.85971182, -509.7863051, 1000]
    - [learner_rollouts, -165.4566722, -2562.55838, 1000]
    - [learner_rollouts, 48.05544481, -492.9559338, 1000]
    - [learner_rollouts, 77.94815704, -553.0708628, 1000]
    - [learner_rollouts, 58.35092377, -511.6652371, 1000]
    - [learner_rollouts, 58.20272586, -577.0226822, 1000]
    - [learner_rollouts, 60.41979925, -488.6376055, 1000]
    - [learner_rollouts, -165.0388376, -2552.500212, 1000]
    - [learner_rollouts, 109.7451858, -426.5306548, 1000]
    - [learner_rollouts, 73.01124749, -482.6191824, 1000]
    - [learner_rollouts, 83.87877698, -584.2659191, 1000]
    - [learner_rollouts, 105.3401142, -568.7380208, 1000]
    - [learner_rollouts, 47.45368133, -624.6571978, 1000]
    - [learner_rollouts, 85.48788313, -472.3207647, 1000]
    - [learner_rollouts, 69.75599058, -572.2850346, 1000]
    - [learner_rollouts, 84.93234782, -425.9810981, 1000]
    - [learner_rollouts, 57.97869388, -535.9277352, 1000]
    - [learner_rollouts, 48.34890245, -544.8383565, 1000]
    - [learner_rollouts, 83.89426926, -581.5188988, 1000]
    - [learner_rollouts, 103.7450298, -452.8544767, 1000]
    - [learner_rollouts, 74.25851324, -526.1308385, 1000]
    - [learner_rollouts, 78.09721153, -538.2322074, 1000]
    - [learner_rollouts, -5034.154146, -11236.65943, 1000]
    - [learner_rollouts, 86.06146336, -498.165512, 1000]
    - [learner_rollouts, 86.52472191, -498.1029435, 1000]
    - [learner_rollouts, 81.55922523, -478.0214644, 1000]
    - [learner_rollouts, 90.79954963, -478.1326712, 1000]
    - [learner_rollouts, 67.43063932, -585.950864, 1000]
    - [learner_rollouts, 70.91894608, -471.0163574, 1000]
    - [learner_rollouts, 96.89804584, -508.6374597, 1000]
    - [learner_rollouts, 61.8637629, -525.6374701, 1000]
    - [learner_rollouts, 101.544275, -488.7653705, 1000]
    - [learner_rollouts, 72.9950312, -512.1008366, 1000]
    - [learner_rollouts, 77.96667253, -534.2096306, 1000]
    - [learner_rollouts, 68.70543962, -424.0643474, 1000]
    - [learner_rollouts, 95.48476796, -553.6148586, 1000]
    - [learner_rollouts, 117.6353243, -446.5052415, 1000]
    - [learner_rollouts, 49.92306277, -586.8828358, 1000]
    - [learner_rollouts, 38.2799647, -523.5419318, 1000]
    - [learner_rollouts, 86.31137693, -555.846488, 1000]
    - [learner_rollouts, 99.20294378, -409.9014692, 1000]
    - [learner_rollouts, 81.94866754, -492.7416024, 1000]
    - [learner_rollouts, 68.72716193, -546.4041056, 1000]
    - [learner_rollouts, 57.31501058, -493.1628534, 1000]
    - [learner_rollouts, 88.38305048, -539.9508349, 1000]
    - [learner_rollouts, 72.7845381, -519.0472602, 1000]
    - [learner_rollouts, 40.67056795, -495.7933942, 1000]
    - [learner_rollouts, 68.35227041, -448.670735, 1000]
    - [learner_rollouts, 76.8249168, -507.8445072, 1000]
    - [learner_rollouts, 68.95515759, -625.5477586, 1000]
    - [learner_rollouts, 59.88014388, -490.9440889, 1000]
    - [learner_rollouts, -5034.258968, -11529.75134, 1000]
    - [learner_rollouts, 67.43652929, -485.8008331, 1000]
    - [learner_rollouts, 78.26492065, -504.0978101, 1000]
    - [learner_rollouts, 67.9867645, -579.6817682, 1000]
    - [learner_rollouts, 73.53143042, -471.8318201, 1000]
    - [learner_rollouts, 73.13272209, -475.4235726, 1000]
    - [learner_rollouts, 93.80632144, -532.0685945, 1000]
    - [learner_rollouts, 65.92526315, -536.3201048, 1000]
    - [learner_rollouts, 92.01002905, -476.3296971, 1000]
    - [learner_rollouts, 50.31021515, -485.9052057, 1000]
    - [learner_rollouts, 59.58806728, -488.680777, 1000]
    - [learner_rollouts, 58.36316708, -594.2643038, 1000]
    - [learner_rollouts, 121.5855475, -472.8691984, 1000]
    - [learner_rollouts, 90.74959059, -461.0212801, 1000]
    - [learner_rollouts, 81.55758453, -501.9675847, 1000]
    - [learner_rollouts, 105.6474017, -471.5008091, 1000]
    - [learner_rollouts, 13.62500518, -589.8948508, 1000]
    - [learner_rollouts, 98.58537819, -366.9886225, 1000]
    - [learner_rollouts, 100.256635, -415.7015107, 1000]
    - [learner_rollouts, 44.42491945, -626.2929148, 1000]
    - [learner_rollouts, 85.27370632, -544.9778883, 1000]
    - [learner_rollouts, 79.34974785, -519.1124376, 1000]
    - [learner_rollouts, 67.76165087, -514.5719878, 1000]
    - [learner_rollouts, 78.23651085, -444.7067955, 1000]
    - [learner_rollouts, 51.45596972, -455.0389269, 1000]
    - [learner_rollouts, 64.86380939, -503.4270236, 1000]
wasserstein:
  w1: 1.185555334
  w2: 1.214754829
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 22.63496629
