# treward evaluate --reward runs/hc_induction_trajectory_seed0/reward.yaml --policy runs/hc_induction_trajectory_seed0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 53.79*rootx_vel - 1.769*rooty_vel + 0.6839*ffoot_vel - 19.34*rootx_vel*rooty_vel - 39.7*rootx_vel*ffoot_vel - 45.71*rooty_vel*ffoot_vel - 133.1*rootx_vel*rooty_vel*ffoot_vel - 2.967*ffoot + 29.77*ffoot*rootx_vel + 48.18*rootx_vel^2 + 36.53*ffoot*rootx_vel^2 + 135.9*rootx_vel^3 + 12.59*rootz*rooty^2 - 7.324*rooty^3 + 64.83*rooty^2*bfoot - 17.6*rooty*bfoot - 70.69*bthigh*fthigh*ffoot + 7.025*bshin*ffoot - 44.42*ffoot^2*bfoot_vel + 76.67*rooty*ffoot*bfoot_vel
reward_parameters: 20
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
  policy_file: runs/hc_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 6146.676779
    return_std: 106.0965124
    mean_x_velocity: 6.551331038
    mean_length: 1000
  std_of_seed_means: 42.69386025
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 6204.400824
        return_std: 90.43855956
        mean_x_velocity: 6.609178084
        mean_length: 1000
        returns: [6154.273423, 6222.277358, 6222.970114, 6178.620956, 6094.690455, 6331.708688, 6333.456417, 6099.111927, 6308.242148, 6098.656757]
        x_velocities: [6.561009647, 6.628822521, 6.629705053, 6.585145978, 6.499909796, 6.739812192, 6.734079194, 6.503609641, 6.711386592, 6.498300225]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 6102.481801
        return_std: 104.7962096
        mean_x_velocity: 6.507217351
        mean_length: 1000
        returns: [5882.106115, 6193.288822, 5949.117894, 6164.833013, 6054.061263, 6136.728217, 6160.251708, 6208.663026, 6088.04861, 6187.719344]
        x_velocities: [6.287509087, 6.598375035, 6.352332811, 6.569135826, 6.457363999, 6.54433734, 6.564005608, 6.616082841, 6.489626096, 6.593404865]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 6133.147712
        return_std: 95.60195653
        mean_x_velocity: 6.537597679
        mean_length: 1000
        returns: [6074.103241, 6076.638292, 6220.398234, 6193.419973, 6191.909229, 6223.847898, 5943.774588, 6144.35834, 6245.091257, 6017.936071]
        x_velocities: [6.476901653, 6.479525632, 6.620483386, 6.599106754, 6.596506928, 6.629358347, 6.347116656, 6.553114036, 6.65593421, 6.417929182]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5638.136675
    return_std: 62.09803982
    mean_x_velocity: 6.056317088
    mean_length: 1000
  std_of_seed_means: 29.96361454
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5651.374388
        return_std: 56.24494592
        mean_x_velocity: 6.069762902
        mean_length: 1000
        returns: [5676.593811, 5643.318807, 5496.999396, 5622.574324, 5657.449815, 5700.364115, 5682.694881, 5687.123737, 5655.784072, 5690.840922]
        x_velocities: [6.095223524, 6.061172098, 5.914002176, 6.039285093, 6.080414131, 6.116858028, 6.101440383, 6.105378677, 6.074576736, 6.109278173]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5596.656673
        return_std: 41.47044008
        mean_x_velocity: 6.014246604
        mean_length: 1000
        returns: [5576.627735, 5612.168546, 5536.456805, 5562.307594, 5640.456278, 5586.047166, 5612.113418, 5664.252791, 5539.253869, 5636.882523]
        x_velocities: [5.990944153, 6.029763131, 5.954547227, 5.978321094, 6.062438574, 6.004288572, 6.028139615, 6.082491136, 5.959299591, 6.052232947]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5666.378965
        return_std: 63.18032699
        mean_x_velocity: 6.084941756
        mean_length: 1000
        returns: [5664.658684, 5593.942654, 5787.609218, 5549.674952, 5664.470317, 5666.862458, 5693.29053, 5699.941627, 5718.788679, 5624.550528]
        x_velocities: [6.085056786, 6.012900454, 6.206409823, 5.967540482, 6.08554525, 6.083151343, 6.110857548, 6.119938661, 6.13742603, 6.040591188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 1.168531813
learned_return_gap: -23300.27622
correlation:
  pearson: 0.9918040664
  pearson_without_learner: 0.9994865755
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 47163.97306, 1000]
    - [expert_policy_rollouts, 5516.444315, 44527.65824, 1000]
    - [expert_policy_rollouts, 5705.221824, 49844.39383, 1000]
    - [expert_policy_rollouts, 5535.580375, 45127.77419, 1000]
    - [expert_policy_rollouts, 5693.466849, 48700.09998, 1000]
    - [expert_policy_rollouts, 5525.734575, 45141.8277, 1000]
    - [expert_policy_rollouts, 5495.14379, 44509.04565, 1000]
    - [expert_policy_rollouts, 5663.237617, 48635.19015, 1000]
    - [expert_policy_rollouts, 5574.007402, 46017.8784, 1000]
    - [expert_policy_rollouts, 5575.568602, 45933.6416, 1000]
    - [expert_policy_rollouts, 5382.354018, 41432.63511, 1000]
    - [expert_policy_rollouts, 5637.947771, 47787.09811, 1000]
    - [expert_policy_rollouts, 5633.585168, 47601.66917, 1000]
    - [expert_policy_rollouts, 5714.946025, 49320.71301, 1000]
    - [expert_policy_rollouts, 5591.384995, 47339.5208, 1000]
    - [expert_policy_rollouts, 5620.163879, 46986.58411, 1000]
    - [expert_policy_rollouts, 5685.453349, 49315.21803, 1000]
    - [expert_policy_rollouts, 5700.89128, 49134.28341, 1000]
    - [expert_policy_rollouts, 5620.805973, 47234.05646, 1000]
    - [expert_policy_rollouts, 5675.758826, 48821.26192, 1000]
    - [expert_policy_rollouts, 5658.891706, 48387.24424, 1000]
    - [expert_policy_rollouts, 5682.468694, 48954.00408, 1000]
    - [expert_policy_rollouts, 5630.423941, 47589.20847, 1000]
    - [expert_policy_rollouts, 5615.643035, 47098.16926, 1000]
    - [expert_policy_rollouts, 5527.276105, 45049.35961, 1000]
    - [expert_policy_rollouts, 5542.543462, 45345.2895, 1000]
    - [expert_policy_rollouts, 5606.505707, 47090.00242, 1000]
    - [expert_policy_rollouts, 5593.955701, 46844.94453, 1000]
    - [expert_policy_rollouts, 5660.693622, 48056.28047, 1000]
    - [expert_policy_rollouts, 5607.383154, 47261.57403, 1000]
    - [expert_policy_rollouts, 5701.912259, 49168.51647, 1000]
    - [expert_policy_rollouts, 5587.315214, 46581.9657, 1000]
    - [expert_policy_rollouts, 5580.017276, 46106.4611, 1000]
    - [expert_policy_rollouts, 5577.410829, 45682.24204, 1000]
    - [expert_policy_rollouts, 5658.118261, 47978.18566, 1000]
    - [expert_policy_rollouts, 5626.344991, 47482.48894, 1000]
    - [expert_policy_rollouts, 5572.835391, 46060.39572, 1000]
    - [expert_policy_rollouts, 5649.156632, 47920.10119, 1000]
    - [expert_policy_rollouts, 5675.92379, 48800.55184, 1000]
    - [expert_policy_rollouts, 5651.796395, 48273.17012, 1000]
    - [expert_policy_rollouts, 5651.299773, 48136.79035, 1000]
    - [expert_policy_rollouts, 5563.935557, 45891.59855, 1000]
    - [expert_policy_rollouts, 5715.930951, 49870.8822, 1000]
    - [expert_policy_rollouts, 5585.651744, 46795.56192, 1000]
    - [expert_policy_rollouts, 5588.122432, 46398.98128, 1000]
    - [expert_policy_rollouts, 5644.324053, 47546.37947, 1000]
    - [expert_policy_rollouts, 5592.972003, 46674.68525, 1000]
    - [expert_policy_rollouts, 5644.175305, 47415.94786, 1000]
    - [expert_policy_rollouts, 5653.833459, 47805.07063, 1000]
    - [expert_policy_rollouts, 5665.017827, 48588.59014, 1000]
    - [non_expert_demos, 2174.461132, -4029.899596, 1000]
    - [non_expert_demos, 2238.504833, -3829.157608, 1000]
    - [non_expert_demos, 2381.159331, -2539.296767, 1000]
    - [non_expert_demos, 2290.359535, -3189.779611, 1000]
    - [non_expert_demos, 2030.073683, -5624.118251, 1000]
    - [non_expert_demos, 2463.701224, -1478.939727, 1000]
    - [non_expert_demos, 2285.122749, -3295.744362, 1000]
    - [non_expert_demos, 2283.553456, -3161.396851, 1000]
    - [non_expert_demos, 2126.655732, -4447.364277, 1000]
    - [non_expert_demos, 2286.56797, -3206.900282, 1000]
    - [non_expert_demos, 2312.804213, -2975.427864, 1000]
    - [non_expert_demos, 2064.029238, -5081.293142, 1000]
    - [non_expert_demos, 2453.879998, -1810.780554, 1000]
    - [non_expert_demos, 1957.985227, -6092.693496, 1000]
    - [non_expert_demos, 2253.091117, -3413.398661, 1000]
    - [non_expert_demos, 2369.583829, -2547.032609, 1000]
    - [non_expert_demos, 2397.543881, -2268.066234, 1000]
    - [non_expert_demos, 2465.650439, -1686.964506, 1000]
    - [non_expert_demos, 2194.465919, -3901.628576, 1000]
    - [non_expert_demos, 2262.963228, -3525.350696, 1000]
    - [learner_rollouts, 6137.703155, 60672.33663, 1000]
    - [learner_rollouts, 6073.944286, 59310.47804, 1000]
    - [learner_rollouts, 6219.728797, 62471.89904, 1000]
    - [learner_rollouts, 6018.402157, 57691.41318, 1000]
    - [learner_rollouts, 6217.970995, 63142.50004, 1000]
    - [learner_rollouts, 6049.233461, 59662.48017, 1000]
    - [learner_rollouts, 6116.624351, 60101.08444, 1000]
    - [learner_rollouts, 6044.937989, 59493.55071, 1000]
    - [learner_rollouts, 6352.186221, 66727.26891, 1000]
    - [learner_rollouts, 6058.400499, 59032.46658, 1000]
    - [learner_rollouts, 6277.655509, 64926.64445, 1000]
    - [learner_rollouts, 6203.933836, 62448.43039, 1000]
    - [learner_rollouts, 6370.413134, 68123.61074, 1000]
    - [learner_rollouts, 6144.532561, 61142.93251, 1000]
    - [learner_rollouts, 6072.282675, 58806.25608, 1000]
    - [learner_rollouts, 6173.9028, 61725.79916, 1000]
    - [learner_rollouts, 6010.34961, 57849.54725, 1000]
    - [learner_rollouts, 6273.159678, 64558.33752, 1000]
    - [learner_rollouts, 6129.228036, 60304.65325, 1000]
    - [learner_rollouts, 6263.708315, 64847.0754, 1000]
    - [learner_rollouts, 6361.281333, 67176.69348, 1000]
    - [learner_rollouts, 6204.290602, 62729.19937, 1000]
    - [learner_rollouts, 6150.998486, 60899.13918, 1000]
    - [learner_rollouts, 6146.152661, 61171.28321, 1000]
    - [learner_rollouts, 6150.502178, 61555.11459, 1000]
    - [learner_rollouts, 6267.991444, 63730.50228, 1000]
    - [learner_rollouts, 6198.029471, 63154.32157, 1000]
    - [learner_rollouts, 6207.347427, 63071.30566, 1000]
    - [learner_rollouts, 6270.250447, 64378.06173, 1000]
    - [learner_rollouts, 6160.03522, 61186.02223, 1000]
    - [learner_rollouts, 6333.485823, 66311.81223, 1000]
    - [learner_rollouts, 6035.853203, 58320.56852, 1000]
    - [learner_rollouts, 6271.410973, 64769.62737, 1000]
    - [learner_rollouts, 6153.742686, 61756.36402, 1000]
    - [learner_rollouts, 6218.228319, 62549.1101, 1000]
    - [learner_rollouts, 6276.280271, 64891.96965, 1000]
    - [learner_rollouts, 6038.90694, 58592.07901, 1000]
    - [learner_rollouts, 6291.092517, 65234.37981, 1000]
    - [learner_rollouts, 6084.442535, 59737.04517, 1000]
    - [learner_rollouts, 6063.040788, 59010.72589, 1000]
    - [learner_rollouts, 6078.422786, 59619.71722, 1000]
    - [learner_rollouts, 6172.507104, 61768.86946, 1000]
    - [learner_rollouts, 6149.723138, 61020.85479, 1000]
    - [learner_rollouts, 6219.802233, 63235.77747, 1000]
    - [learner_rollouts, 6157.302064, 61290.87883, 1000]
    - [learner_rollouts, 5984.458341, 56388.80756, 1000]
    - [learner_rollouts, 6252.533844, 64085.18413, 1000]
    - [learner_rollouts, 6170.033465, 61865.04136, 1000]
    - [learner_rollouts, 6195.257349, 62762.36293, 1000]
    - [learner_rollouts, 6096.296397, 59183.97912, 1000]
    - [learner_rollouts, 6166.275655, 61596.12707, 1000]
    - [learner_rollouts, 6015.388205, 56972.67439, 1000]
    - [learner_rollouts, 6145.613946, 61492.14036, 1000]
    - [learner_rollouts, 6078.863092, 58799.90834, 1000]
    - [learner_rollouts, 6064.3988, 58668.07427, 1000]
    - [learner_rollouts, 5979.043282, 56803.77319, 1000]
    - [learner_rollouts, 6227.283884, 63352.92828, 1000]
    - [learner_rollouts, 6101.254697, 60269.81147, 1000]
    - [learner_rollouts, 6087.784559, 59756.71622, 1000]
    - [learner_rollouts, 6023.360871, 57108.79589, 1000]
    - [learner_rollouts, 6158.356195, 60638.64306, 1000]
    - [learner_rollouts, 6061.221847, 58893.75946, 1000]
    - [learner_rollouts, 6266.636155, 64802.57471, 1000]
    - [learner_rollouts, 6154.191437, 60861.74051, 1000]
    - [learner_rollouts, 6135.810602, 60869.66259, 1000]
    - [learner_rollouts, 6231.055223, 63333.71641, 1000]
    - [learner_rollouts, 6249.253106, 63747.71254, 1000]
    - [learner_rollouts, 6215.192389, 63546.17545, 1000]
    - [learner_rollouts, 6310.282953, 65638.94179, 1000]
    - [learner_rollouts, 5913.972505, 55572.7065, 1000]
    - [learner_rollouts, 6287.037372, 66138.96201, 1000]
    - [learner_rollouts, 6280.307065, 64543.60091, 1000]
    - [learner_rollouts, 6076.107572, 58981.58371, 1000]
    - [learner_rollouts, 6088.299268, 59934.96337, 1000]
    - [learner_rollouts, 6429.310391, 70075.75159, 1000]
    - [learner_rollouts, 6039.053397, 57552.28082, 1000]
    - [learner_rollouts, 6304.457553, 65753.80506, 1000]
    - [learner_rollouts, 6295.401518, 65085.3906, 1000]
    - [learner_rollouts, 6386.028568, 67370.93752, 1000]
    - [learner_rollouts, 6250.758188, 64348.31034, 1000]
wasserstein:
  w1: 0.6703207711
  w2: 0.6987244322
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.491919964
