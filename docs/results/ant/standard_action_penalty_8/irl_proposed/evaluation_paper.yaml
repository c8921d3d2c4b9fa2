# treward evaluate --reward runs/ant_standard_action_penalty_8/reward.yaml --policy runs/ant_standard_action_penalty_8/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.148*ankle_3_vel + 0.6152*ankle_4_vel - 153.1*ankle_3_vel^2 + 107.1*ankle_3_vel*ankle_4_vel - 95.43*ankle_3_vel^2*ankle_4_vel - 16.3*ankle_1 + 0.08386*torso_vz + 0.533*torso_wx - 1.783*ankle_1*torso_vz - 12.32*ankle_1*torso_wx + 75.2*torso_vz*torso_wx + 120.1*ankle_1*torso_vz*torso_wx + 67.26*torso_z + 0.005852*torso_z*torso_vz + 1.653*torso_z*torso_wx + 153.4*torso_z*torso_vz*torso_wx - 0.425*hip_2 + 152.9*torso_vx - 8.388*hip_2*torso_vx - 12.2*torso_z*ankle_4_vel
reward_parameters: 20
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/ant_standard_action_penalty_8/policy.bin
  pooled:
    episodes: 5
    return_mean: 1600.061252
    return_std: 206.0742473
    mean_x_velocity: 1.071888442
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1600.061252
        return_std: 206.0742473
        mean_x_velocity: 1.071888442
        mean_length: 1000
        returns: [1653.526345, 1192.48105, 1748.394246, 1712.360355, 1693.544265]
        x_velocities: [1.118303968, 0.6658973117, 1.215401124, 1.184440348, 1.175399458]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 5
    return_mean: 4362.108686
    return_std: 152.3521516
    mean_x_velocity: 4.484587773
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4362.108686
        return_std: 152.3521516
        mean_x_velocity: 4.484587773
        mean_length: 1000
        returns: [4469.453649, 4083.194095, 4364.708893, 4367.670946, 4525.515848]
        x_velocities: [4.587168485, 4.203450928, 4.475345429, 4.496114976, 4.660859047]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.3919194787
learned_return_gap: 34120.65941
correlation:
  pearson: 0.9773103127
  pearson_without_learner: 0.9971690053
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 82490.78476, 1000]
    - [expert_policy_rollouts, 4069.085201, 75343.64638, 1000]
    - [expert_policy_rollouts, 4466.268593, 79270.63651, 1000]
    - [expert_policy_rollouts, 4616.9704, 82993.91276, 1000]
    - [expert_policy_rollouts, 4462.268195, 79326.34353, 1000]
    - [expert_policy_rollouts, 4257.440553, 77571.44468, 1000]
    - [expert_policy_rollouts, 4619.037987, 82155.27674, 1000]
    - [expert_policy_rollouts, 4612.49619, 82055.50065, 1000]
    - [expert_policy_rollouts, 4530.145487, 81055.82516, 1000]
    - [expert_policy_rollouts, 4289.379547, 77683.30928, 1000]
    - [expert_policy_rollouts, 4484.455314, 80220.39263, 1000]
    - [expert_policy_rollouts, 4718.360772, 83249.23798, 1000]
    - [expert_policy_rollouts, 1652.869029, 28979.02622, 1000]
    - [expert_policy_rollouts, 4364.07619, 78938.3472, 1000]
    - [expert_policy_rollouts, 4312.233515, 78807.05767, 1000]
    - [expert_policy_rollouts, 4344.440161, 78687.69715, 1000]
    - [expert_policy_rollouts, 4411.372583, 79595.14953, 1000]
    - [expert_policy_rollouts, 4643.455105, 82252.97499, 1000]
    - [expert_policy_rollouts, 4459.851667, 80167.39398, 1000]
    - [expert_policy_rollouts, 4601.949527, 80826.18537, 1000]
    - [expert_policy_rollouts, 4441.343103, 78549.40263, 1000]
    - [expert_policy_rollouts, 1277.101644, 20078.71963, 1000]
    - [expert_policy_rollouts, 4156.022265, 76407.3105, 1000]
    - [expert_policy_rollouts, 3389.34695, 58760.81039, 1000]
    - [expert_policy_rollouts, 4432.937146, 79731.90803, 1000]
    - [expert_policy_rollouts, 4652.391334, 81972.36503, 1000]
    - [expert_policy_rollouts, 1010.821529, 15972.87121, 1000]
    - [expert_policy_rollouts, 4433.250959, 79333.82093, 1000]
    - [expert_policy_rollouts, 4094.084297, 75305.34848, 1000]
    - [expert_policy_rollouts, 444.3483421, 20770.86667, 1000]
    - [expert_policy_rollouts, 4540.199873, 81112.60284, 1000]
    - [expert_policy_rollouts, 4416.78171, 78762.35909, 1000]
    - [expert_policy_rollouts, 4461.865316, 80184.61552, 1000]
    - [expert_policy_rollouts, 4540.590248, 80767.37521, 1000]
    - [expert_policy_rollouts, 4449.174856, 80345.39179, 1000]
    - [expert_policy_rollouts, 4448.870466, 79874.53055, 1000]
    - [expert_policy_rollouts, 4274.71491, 77543.37682, 1000]
    - [expert_policy_rollouts, 4430.16955, 79731.17091, 1000]
    - [expert_policy_rollouts, 4200.811188, 76447.7364, 1000]
    - [expert_policy_rollouts, 4451.323994, 80176.50253, 1000]
    - [expert_policy_rollouts, 4276.818287, 78121.87808, 1000]
    - [expert_policy_rollouts, 4401.359936, 78893.28868, 1000]
    - [expert_policy_rollouts, 4199.009764, 76589.14869, 1000]
    - [expert_policy_rollouts, 4623.23815, 81884.51249, 1000]
    - [expert_policy_rollouts, 4536.825867, 80904.67383, 1000]
    - [expert_policy_rollouts, 4462.352222, 79796.0618, 1000]
    - [expert_policy_rollouts, 4524.842645, 80015.03378, 1000]
    - [expert_policy_rollouts, 4264.799302, 76855.77651, 1000]
    - [expert_policy_rollouts, 2949.879662, 51002.24314, 1000]
    - [expert_policy_rollouts, 4414.216822, 79565.83792, 1000]
    - [non_expert_demos, 560.291428, 16972.9902, 1000]
    - [non_expert_demos, 851.0480317, 17049.68087, 1000]
    - [non_expert_demos, 295.8808268, 17267.20889, 1000]
    - [non_expert_demos, 841.5335258, 16990.30472, 1000]
    - [non_expert_demos, 851.8970256, 17133.41114, 1000]
    - [non_expert_demos, 852.7809493, 17127.28734, 1000]
    - [non_expert_demos, 451.744037, 17205.01645, 1000]
    - [non_expert_demos, 824.6002671, 17351.12556, 1000]
    - [non_expert_demos, 842.6573053, 17219.22202, 1000]
    - [non_expert_demos, 825.3701471, 17044.92527, 1000]
    - [non_expert_demos, 839.8825528, 17160.6902, 1000]
    - [non_expert_demos, 813.6113791, 16940.0805, 1000]
    - [non_expert_demos, 829.7060302, 16976.53981, 1000]
    - [non_expert_demos, 846.6551972, 17002.86793, 1000]
    - [non_expert_demos, 817.6618984, 17183.98115, 1000]
    - [non_expert_demos, 845.9031692, 17207.54568, 1000]
    - [non_expert_demos, 845.2692949, 16949.37958, 1000]
    - [non_expert_demos, 821.2874739, 17013.98574, 1000]
    - [non_expert_demos, 829.1927565, 16943.72798, 1000]
    - [non_expert_demos, 845.245289, 17015.73528, 1000]
    - [learner_rollouts, 1657.055064, 41998.08366, 1000]
    - [learner_rollouts, 1720.081605, 42625.05289, 1000]
    - [learner_rollouts, 1761.742003, 43109.85382, 1000]
    - [learner_rollouts, 1675.823338, 42709.12278, 1000]
    - [learner_rollouts, 1551.031593, 41213.2672, 1000]
    - [learner_rollouts, 1648.416186, 41503.27418, 1000]
    - [learner_rollouts, 1683.620834, 41622.57853, 1000]
    - [learner_rollouts, 1642.581979, 41606.48698, 1000]
    - [learner_rollouts, 1680.3758, 41625.24708, 1000]
    - [learner_rollouts, 1798.247098, 42889.80404, 1000]
    - [learner_rollouts, 707.5993919, 11312.30944, 1000]
    - [learner_rollouts, 1729.960138, 42492.17174, 1000]
    - [learner_rollouts, 1683.794917, 41465.64414, 1000]
    - [learner_rollouts, 1637.863841, 41607.0214, 1000]
    - [learner_rollouts, 1582.95305, 40869.05836, 1000]
    - [learner_rollouts, 1151.879389, 26255.31842, 1000]
    - [learner_rollouts, 1688.395526, 42546.96269, 1000]
    - [learner_rollouts, 1748.675397, 42495.71637, 1000]
    - [learner_rollouts, 1610.253868, 40731.06596, 1000]
    - [learner_rollouts, 1714.508429, 42113.41376, 1000]
    - [learner_rollouts, 1625.469761, 40908.87478, 1000]
    - [learner_rollouts, 1683.206632, 42442.57878, 1000]
    - [learner_rollouts, 852.2755895, 22100.1172, 1000]
    - [learner_rollouts, 1703.275209, 42523.33919, 1000]
    - [learner_rollouts, 1674.804579, 42068.65437, 1000]
    - [learner_rollouts, 1747.370795, 43381.46205, 1000]
    - [learner_rollouts, 1607.722524, 40950.54675, 1000]
    - [learner_rollouts, 1642.506835, 41997.73794, 1000]
    - [learner_rollouts, 1716.062531, 42211.93779, 1000]
    - [learner_rollouts, 1635.606133, 41229.6021, 1000]
    - [learner_rollouts, 789.0070153, 14798.08886, 1000]
    - [learner_rollouts, 1730.036559, 42166.88937, 1000]
    - [learner_rollouts, 1742.53986, 42144.5021, 1000]
    - [learner_rollouts, 1686.099997, 42363.10093, 1000]
    - [learner_rollouts, 1731.418536, 42864.67243, 1000]
    - [learner_rollouts, 1718.188924, 42281.1424, 1000]
    - [learner_rollouts, 1683.844567, 42231.9135, 1000]
    - [learner_rollouts, 1724.226205, 42728.95216, 1000]
    - [learner_rollouts, 1632.874782, 41158.96918, 1000]
    - [learner_rollouts, 1684.658802, 42345.31729, 1000]
    - [learner_rollouts, 1637.254954, 41682.95156, 1000]
    - [learner_rollouts, 1740.258022, 42630.67172, 1000]
    - [learner_rollouts, 1592.58241, 41502.28614, 1000]
    - [learner_rollouts, 1698.793737, 41893.78633, 1000]
    - [learner_rollouts, 1673.583201, 42206.49319, 1000]
    - [learner_rollouts, 1648.624719, 41221.90574, 1000]
    - [learner_rollouts, 1654.439065, 41913.774, 1000]
    - [learner_rollouts, 1678.456889, 42351.59384, 1000]
    - [learner_rollouts, 1679.708903, 42192.10132, 1000]
    - [learner_rollouts, 1695.862132, 42828.86574, 1000]
    - [learner_rollouts, 1626.249682, 41950.44765, 1000]
    - [learner_rollouts, 811.5030132, 13077.03942, 1000]
    - [learner_rollouts, 990.2005794, 18477.16269, 1000]
    - [learner_rollouts, 1322.566584, 33757.85583, 1000]
    - [learner_rollouts, 1698.069862, 42254.70785, 1000]
    - [learner_rollouts, 1720.739959, 42555.867, 1000]
    - [learner_rollouts, 1624.524321, 41202.75274, 1000]
    - [learner_rollouts, 1633.599821, 41755.01374, 1000]
    - [learner_rollouts, 1708.105985, 42544.228, 1000]
    - [learner_rollouts, 1675.791163, 42430.26761, 1000]
    - [learner_rollouts, 595.0127592, 9083.783407, 1000]
    - [learner_rollouts, 796.9449046, 13787.40998, 1000]
    - [learner_rollouts, 1655.041924, 41685.94188, 1000]
    - [learner_rollouts, 1643.470917, 41876.29555, 1000]
    - [learner_rollouts, 1648.755766, 41352.48807, 1000]
    - [learner_rollouts, 1596.604285, 41547.96627, 1000]
    - [learner_rollouts, 1640.041369, 41743.94214, 1000]
    - [learner_rollouts, 1703.495704, 42218.72581, 1000]
    - [learner_rollouts, 1665.503501, 41647.13348, 1000]
    - [learner_rollouts, 1632.501354, 41451.06876, 1000]
    - [learner_rollouts, 1674.659679, 41956.60989, 1000]
    - [learner_rollouts, 1743.539847, 42554.89973, 1000]
    - [learner_rollouts, 1703.424055, 42012.26447, 1000]
    - [learner_rollouts, 1723.514446, 42547.78283, 1000]
    - [learner_rollouts, 1649.098883, 42303.99702, 1000]
    - [learner_rollouts, 1301.132481, 37464.57906, 1000]
    - [learner_rollouts, 1586.670486, 41079.08965, 1000]
    - [learner_rollouts, 1646.576872, 41627.90408, 1000]
    - [learner_rollouts, 1712.785569, 42293.91716, 1000]
    - [learner_rollouts, 1639.101582, 41275.72941, 1000]
wasserstein:
  w1: 1.521509931
  w2: 1.539757235
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 29.73120874
