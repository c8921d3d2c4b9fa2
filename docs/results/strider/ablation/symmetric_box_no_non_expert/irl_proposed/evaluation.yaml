# treward evaluate --reward runs/strider_seed0/reward.yaml --policy runs/strider_seed0/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/strider.yaml
ground_truth: true
reward_expression: -43.76*front_knee + 58.18*front_knee^2 - 105.4*front_knee^3 - 28.3*back_knee + 116.4*back_knee*front_knee - 140.5*back_knee*front_knee^2 + 38.6*back_knee^2 - 131.2*back_knee^2*front_knee - 19.33*back_knee^3 + 0.1627*back_hip + 4.613*back_hip^2 - 17.12*front_hip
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
  policy_file: runs/strider_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: -271.5607812
    return_std: 15.38682388
    mean_x_velocity: 0.004060141061
    mean_length: 1000
  std_of_seed_means: 1.699660175
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -272.5612696
        return_std: 16.7755188
        mean_x_velocity: 0.001371141863
        mean_length: 1000
        returns: [-275.7995658, -276.3870087, -279.2093189, -277.7440203, -222.4347949, -276.748174, -278.4432286, -278.0077679, -280.567549, -280.2712676]
        x_velocities: [0.006190180039, 0.005629384522, 0.003015129369, 0.004187821513, -0.01416305692, 0.004761549794, 0.004107875716, 0.002955488193, -0.001400366989, -0.001572586604]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -269.1677786
        return_std: 20.01614422
        mean_x_velocity: 0.004562646406
        mean_length: 1000
        returns: [-276.4549899, -277.4564633, -277.4605692, -267.3700041, -277.9167955, -277.6081641, -272.5237649, -278.9050714, -276.0692217, -209.9127421]
        x_velocities: [0.006061768726, 0.003838510344, 0.003909745901, 0.01078165914, 0.00374234347, 0.003603619219, 0.00715839405, 0.003497772268, 0.006051132968, -0.003018482027]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -272.9532954
        return_std: 4.419553431
        mean_x_velocity: 0.006246634915
        mean_length: 1000
        returns: [-273.5286229, -267.5015748, -270.0102233, -277.328379, -276.7672466, -265.3293355, -268.571859, -276.2882903, -276.9871699, -277.220253]
        x_velocities: [0.004475697246, 0.007755616329, 0.007404850858, 0.004398178056, 0.005358711096, 0.00963399628, 0.009268507135, 0.004780633637, 0.005331542223, 0.004058616285]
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
return_ratio: -0.1564944757
learned_return_gap: -3846.135751
correlation:
  pearson: -0.9964564768
  pearson_without_learner: 0.3369653641
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1746.550119, 192352.6931, 1000]
    - [expert_policy_rollouts, 1780.308999, 192813.8691, 1000]
    - [expert_policy_rollouts, 1740.708904, 192600.3367, 1000]
    - [expert_policy_rollouts, 1747.931123, 192637.0352, 1000]
    - [expert_policy_rollouts, 1739.363681, 192459.0899, 1000]
    - [expert_policy_rollouts, 1707.871246, 192519.5072, 1000]
    - [expert_policy_rollouts, 1746.486941, 192376.1196, 1000]
    - [expert_policy_rollouts, 1767.599601, 192758.8226, 1000]
    - [expert_policy_rollouts, 1742.969081, 192787.027, 1000]
    - [expert_policy_rollouts, 1738.775348, 192418.7904, 1000]
    - [expert_policy_rollouts, 1721.252583, 192599.2073, 1000]
    - [expert_policy_rollouts, 1743.054016, 192619.9957, 1000]
    - [expert_policy_rollouts, 1709.262228, 192526.168, 1000]
    - [expert_policy_rollouts, 1751.648646, 192572.9161, 1000]
    - [expert_policy_rollouts, 1724.796756, 192437.7423, 1000]
    - [expert_policy_rollouts, 1701.490896, 192435.3345, 1000]
    - [expert_policy_rollouts, 1729.903981, 192560.5692, 1000]
    - [expert_policy_rollouts, 1741.062121, 192700.9834, 1000]
    - [expert_policy_rollouts, 1761.338775, 192664.4574, 1000]
    - [expert_policy_rollouts, 1770.421205, 192601.39, 1000]
    - [expert_policy_rollouts, 1730.202204, 192500.9243, 1000]
    - [expert_policy_rollouts, 1730.355984, 192643.2767, 1000]
    - [expert_policy_rollouts, 1732.944159, 192271.7571, 1000]
    - [expert_policy_rollouts, 1742.307095, 192545.9382, 1000]
    - [expert_policy_rollouts, 1737.142799, 192411.687, 1000]
    - [expert_policy_rollouts, 1758.239142, 192589.6794, 1000]
    - [expert_policy_rollouts, 1738.895948, 192619.4021, 1000]
    - [expert_policy_rollouts, 1715.396972, 192644.7649, 1000]
    - [expert_policy_rollouts, 1773.38314, 192568.0432, 1000]
    - [expert_policy_rollouts, 1752.775508, 192637.1235, 1000]
    - [expert_policy_rollouts, 1746.302352, 192644.4968, 1000]
    - [expert_policy_rollouts, 1687.828562, 192434.1637, 1000]
    - [expert_policy_rollouts, 1740.93447, 192689.344, 1000]
    - [expert_policy_rollouts, 1731.905113, 192565.3561, 1000]
    - [expert_policy_rollouts, 1741.541451, 192648.7513, 1000]
    - [expert_policy_rollouts, 1720.237773, 192571.5752, 1000]
    - [expert_policy_rollouts, 1748.168815, 192279.8954, 1000]
    - [expert_policy_rollouts, 1752.40166, 192410.389, 1000]
    - [expert_policy_rollouts, 1708.067145, 192697.6044, 1000]
    - [expert_policy_rollouts, 1724.38355, 192555.8941, 1000]
    - [expert_policy_rollouts, 1732.064878, 192588.238, 1000]
    - [expert_policy_rollouts, 1761.031935, 192630.6001, 1000]
    - [expert_policy_rollouts, 1778.081257, 192646.7904, 1000]
    - [expert_policy_rollouts, 1732.487998, 192600.947, 1000]
    - [expert_policy_rollouts, 1771.695129, 192847.2408, 1000]
    - [expert_policy_rollouts, 1700.201098, 192507.0999, 1000]
    - [expert_policy_rollouts, 1751.899775, 192711.0628, 1000]
    - [expert_policy_rollouts, 1753.939288, 192505.4895, 1000]
    - [expert_policy_rollouts, 1730.084218, 192548.0193, 1000]
    - [expert_policy_rollouts, 1731.206499, 192739.6667, 1000]
    - [learner_rollouts, -278.3422498, 195544.6239, 1000]
    - [learner_rollouts, -275.9075709, 195607.6957, 1000]
    - [learner_rollouts, -278.8425979, 195510.19, 1000]
    - [learner_rollouts, -213.8789144, 196170.495, 1000]
    - [learner_rollouts, -278.1518937, 195562.3255, 1000]
    - [learner_rollouts, -278.4635779, 195584.7361, 1000]
    - [learner_rollouts, -274.6700178, 195542.9118, 1000]
    - [learner_rollouts, -266.4695489, 195674.4089, 1000]
    - [learner_rollouts, -274.2410255, 195614.8397, 1000]
    - [learner_rollouts, -276.8683348, 195564.9846, 1000]
    - [learner_rollouts, -278.2497297, 195578.8365, 1000]
    - [learner_rollouts, -268.4206456, 195593.3898, 1000]
    - [learner_rollouts, -276.7001909, 195593.2813, 1000]
    - [learner_rollouts, -278.5303584, 195555.4364, 1000]
    - [learner_rollouts, -276.5062333, 195584.7992, 1000]
    - [learner_rollouts, -275.0080638, 195549.9236, 1000]
    - [learner_rollouts, -267.9348624, 195670.1908, 1000]
    - [learner_rollouts, -277.0081965, 195555.2919, 1000]
    - [learner_rollouts, -277.2314263, 195584.6151, 1000]
    - [learner_rollouts, -277.1977454, 195546.0816, 1000]
    - [learner_rollouts, -277.9461718, 195588.0745, 1000]
    - [learner_rollouts, -278.89545, 195553.8536, 1000]
    - [learner_rollouts, -274.9889636, 195586.0061, 1000]
    - [learner_rollouts, -277.3532768, 195569.3372, 1000]
    - [learner_rollouts, -275.6551651, 195602.653, 1000]
    - [learner_rollouts, -279.0785804, 195545.4187, 1000]
    - [learner_rollouts, -277.2762744, 195579.3807, 1000]
    - [learner_rollouts, -278.5554896, 195545.3555, 1000]
    - [learner_rollouts, -270.0923315, 195577.6338, 1000]
    - [learner_rollouts, -278.1768382, 195536.3379, 1000]
    - [learner_rollouts, -210.2991001, 196153.0101, 1000]
    - [learner_rollouts, -267.3665363, 195537.2517, 1000]
    - [learner_rollouts, -273.436323, 195617.9874, 1000]
    - [learner_rollouts, -281.2449566, 195569.0862, 1000]
    - [learner_rollouts, -277.59537, 195599.5167, 1000]
    - [learner_rollouts, -275.6521971, 195624.0884, 1000]
    - [learner_rollouts, -277.4473141, 195539.9554, 1000]
    - [learner_rollouts, -267.5479118, 195552.0346, 1000]
    - [learner_rollouts, -276.1622136, 195569.1662, 1000]
    - [learner_rollouts, -276.0154062, 195585.1512, 1000]
    - [learner_rollouts, -276.8764535, 195546.9118, 1000]
    - [learner_rollouts, -277.4677172, 195577.4401, 1000]
    - [learner_rollouts, -277.2577318, 195551.7567, 1000]
    - [learner_rollouts, -279.4389637, 195561.2223, 1000]
    - [learner_rollouts, -278.6169157, 195503.8985, 1000]
    - [learner_rollouts, -276.9032175, 195599.6719, 1000]
    - [learner_rollouts, -277.3369459, 195545.2507, 1000]
    - [learner_rollouts, -277.1975143, 195516.061, 1000]
    - [learner_rollouts, -275.5958128, 195525.4641, 1000]
    - [learner_rollouts, -277.823099, 195555.6195, 1000]
    - [learner_rollouts, -275.9832668, 195597.5942, 1000]
    - [learner_rollouts, -280.2527936, 195570.0902, 1000]
    - [learner_rollouts, -279.6644692, 195507.8406, 1000]
    - [learner_rollouts, -278.2680938, 195506.2025, 1000]
    - [learner_rollouts, -276.53265, 195546.116, 1000]
    - [learner_rollouts, -271.4322421, 195613.9186, 1000]
    - [learner_rollouts, -277.126062, 195545.0953, 1000]
    - [learner_rollouts, -274.7277326, 195586.4424, 1000]
    - [learner_rollouts, -277.0306872, 195553.3523, 1000]
    - [learner_rollouts, -277.3402939, 195544.0818, 1000]
    - [learner_rollouts, -271.4267647, 195551.4027, 1000]
    - [learner_rollouts, -278.2312222, 195531.8369, 1000]
    - [learner_rollouts, -278.256756, 195585.3426, 1000]
    - [learner_rollouts, -268.11506, 195597.3136, 1000]
    - [learner_rollouts, -275.8728286, 195562.6825, 1000]
    - [learner_rollouts, -278.4137725, 195553.8416, 1000]
    - [learner_rollouts, -270.073357, 195553.0389, 1000]
    - [learner_rollouts, -273.1223154, 195595.4945, 1000]
    - [learner_rollouts, -275.0747122, 195463.1087, 1000]
    - [learner_rollouts, -289.0528934, 195489.4149, 1000]
    - [learner_rollouts, -275.1465001, 195581.3958, 1000]
    - [learner_rollouts, -261.0769918, 195690.3278, 1000]
    - [learner_rollouts, -276.361953, 195531.3462, 1000]
    - [learner_rollouts, -274.1280149, 195584.9994, 1000]
    - [learner_rollouts, -268.2926939, 195540.0726, 1000]
    - [learner_rollouts, -278.4836721, 195594.9497, 1000]
    - [learner_rollouts, -276.568568, 195549.2141, 1000]
    - [learner_rollouts, -277.7695634, 195543.6375, 1000]
    - [learner_rollouts, -267.0066945, 195530.9937, 1000]
    - [learner_rollouts, -280.4643787, 195470.8445, 1000]
    - [learner_rollouts, -277.8156666, 195561.1971, 1000]
    - [learner_rollouts, -277.0729657, 195573.9742, 1000]
    - [learner_rollouts, -269.5860641, 195587.7843, 1000]
    - [learner_rollouts, -269.1290087, 195589.678, 1000]
    - [learner_rollouts, -272.1531921, 195534.228, 1000]
    - [learner_rollouts, -277.4474433, 195588.3598, 1000]
    - [learner_rollouts, -275.9849962, 195631.1157, 1000]
    - [learner_rollouts, -277.3395934, 195557.8286, 1000]
    - [learner_rollouts, -265.9445348, 195700.9527, 1000]
    - [learner_rollouts, -276.3234035, 195583.8323, 1000]
    - [learner_rollouts, -276.8094242, 195559.1033, 1000]
    - [learner_rollouts, -278.1066909, 195484.6758, 1000]
    - [learner_rollouts, -274.195009, 195620.4742, 1000]
    - [learner_rollouts, -276.4389396, 195549.3067, 1000]
    - [learner_rollouts, -275.6888533, 195563.778, 1000]
    - [learner_rollouts, -279.5855813, 195536.7276, 1000]
    - [learner_rollouts, -264.2874492, 195666.9078, 1000]
    - [learner_rollouts, -273.92867, 195577.2615, 1000]
    - [learner_rollouts, -273.8729089, 195634.2697, 1000]
    - [learner_rollouts, -259.642665, 195787.9251, 1000]
wasserstein:
  w1: 0.9213975799
  w2: 0.9503680149
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 21.13299323
