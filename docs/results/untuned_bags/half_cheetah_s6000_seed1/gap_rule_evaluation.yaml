# treward evaluate --reward runs/half_cheetah_s6000_seed1/reward.yaml --policy runs/half_cheetah_s6000_seed1/policy.bin --bag bags/half_cheetah_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: -13.9*rootz + 2.107*bthigh + 118.1*rootx_vel + 42.77*rootz*bthigh - 234.8*rootz*rootx_vel - 33.98*bthigh*rootx_vel + 96.65*rootz*bthigh*rootx_vel - 3.825*fshin - 0.3334*rootz*fshin - 44.02*bthigh*fshin + 10.26*rootz*bthigh*fshin + 1.35*ffoot_vel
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
  policy_file: runs/half_cheetah_s6000_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 4901.817809
    return_std: 133.2639431
    mean_x_velocity: 5.30839805
    mean_length: 1000
  std_of_seed_means: 30.44996784
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4944.640653
        return_std: 101.4592548
        mean_x_velocity: 5.350830914
        mean_length: 1000
        returns: [4927.855353, 5098.297463, 5036.260395, 5079.941311, 4974.771898, 4932.295825, 4940.434645, 4771.084348, 4856.461189, 4829.004106]
        x_velocities: [5.333930313, 5.502047367, 5.44296702, 5.4839593, 5.381242565, 5.342001873, 5.344435426, 5.176740919, 5.265646137, 5.235338222]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4884.337522
        return_std: 131.6506267
        mean_x_velocity: 5.290705643
        mean_length: 1000
        returns: [4908.864893, 4880.331849, 4734.793159, 5045.782588, 4895.58089, 4738.798513, 4785.633046, 4863.569537, 4810.220825, 5179.799919]
        x_velocities: [5.316662853, 5.288535515, 5.14314843, 5.446585223, 5.303837891, 5.147213696, 5.192220495, 5.270032367, 5.216645538, 5.582174425]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4876.475252
        return_std: 151.2295145
        mean_x_velocity: 5.283657593
        mean_length: 1000
        returns: [4685.829346, 5023.938715, 4686.087241, 4761.940426, 5073.962519, 4964.642279, 4978.972339, 4853.780905, 5045.704732, 4689.894019]
        x_velocities: [5.096296879, 5.428283905, 5.09395658, 5.171038148, 5.479859747, 5.369521038, 5.385722626, 5.262727612, 5.449779427, 5.099389969]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/half_cheetah_expert.bin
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
  return_mean: 5245.605942
  return_std: 99.91324453
expert_reference: expert_demos
expert_return: 5245.605942
return_ratio: 0.9344616929
learned_return_gap: 1982.48398
correlation:
  pearson: 0.9948403207
  pearson_without_learner: 0.9984997261
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 61626.20412, 1000]
    - [expert_policy_rollouts, 5516.444315, 60716.74986, 1000]
    - [expert_policy_rollouts, 5705.221824, 62629.41658, 1000]
    - [expert_policy_rollouts, 5535.580375, 61049.33073, 1000]
    - [expert_policy_rollouts, 5693.466849, 62664.87825, 1000]
    - [expert_policy_rollouts, 5525.734575, 61211.06887, 1000]
    - [expert_policy_rollouts, 5495.14379, 59481.53792, 1000]
    - [expert_policy_rollouts, 5663.237617, 62242.21024, 1000]
    - [expert_policy_rollouts, 5574.007402, 60276.83458, 1000]
    - [expert_policy_rollouts, 5575.568602, 60933.96193, 1000]
    - [expert_policy_rollouts, 5382.354018, 57899.01933, 1000]
    - [expert_policy_rollouts, 5637.947771, 61802.58267, 1000]
    - [expert_policy_rollouts, 5633.585168, 61723.51473, 1000]
    - [expert_policy_rollouts, 5714.946025, 62803.194, 1000]
    - [expert_policy_rollouts, 5591.384995, 61788.563, 1000]
    - [expert_policy_rollouts, 5620.163879, 61884.70531, 1000]
    - [expert_policy_rollouts, 5685.453349, 62192.54272, 1000]
    - [expert_policy_rollouts, 5700.89128, 62870.2081, 1000]
    - [expert_policy_rollouts, 5620.805973, 61863.92797, 1000]
    - [expert_policy_rollouts, 5675.758826, 62462.24918, 1000]
    - [expert_policy_rollouts, 5658.891706, 62635.08571, 1000]
    - [expert_policy_rollouts, 5682.468694, 62551.3068, 1000]
    - [expert_policy_rollouts, 5630.423941, 62000.77921, 1000]
    - [expert_policy_rollouts, 5615.643035, 61367.58242, 1000]
    - [expert_policy_rollouts, 5527.276105, 60154.42198, 1000]
    - [expert_policy_rollouts, 5542.543462, 60567.21784, 1000]
    - [expert_policy_rollouts, 5606.505707, 60960.72614, 1000]
    - [expert_policy_rollouts, 5593.955701, 61561.18852, 1000]
    - [expert_policy_rollouts, 5660.693622, 62547.45077, 1000]
    - [expert_policy_rollouts, 5607.383154, 61297.9262, 1000]
    - [expert_policy_rollouts, 5701.912259, 62989.84278, 1000]
    - [expert_policy_rollouts, 5587.315214, 61120.82392, 1000]
    - [expert_policy_rollouts, 5580.017276, 61235.0773, 1000]
    - [expert_policy_rollouts, 5577.410829, 60868.94961, 1000]
    - [expert_policy_rollouts, 5658.118261, 61399.19447, 1000]
    - [expert_policy_rollouts, 5626.344991, 61612.9139, 1000]
    - [expert_policy_rollouts, 5572.835391, 60878.6358, 1000]
    - [expert_policy_rollouts, 5649.156632, 61723.53209, 1000]
    - [expert_policy_rollouts, 5675.92379, 62094.17905, 1000]
    - [expert_policy_rollouts, 5651.796395, 62562.66811, 1000]
    - [expert_policy_rollouts, 5651.299773, 62457.35574, 1000]
    - [expert_policy_rollouts, 5563.935557, 61274.62289, 1000]
    - [expert_policy_rollouts, 5715.930951, 62875.85133, 1000]
    - [expert_policy_rollouts, 5585.651744, 61032.08815, 1000]
    - [expert_policy_rollouts, 5588.122432, 60737.59892, 1000]
    - [expert_policy_rollouts, 5644.324053, 62512.3119, 1000]
    - [expert_policy_rollouts, 5592.972003, 61468.12096, 1000]
    - [expert_policy_rollouts, 5644.175305, 62733.90818, 1000]
    - [expert_policy_rollouts, 5653.833459, 62308.3812, 1000]
    - [expert_policy_rollouts, 5665.017827, 62349.06703, 1000]
    - [non_expert_demos, 2171.148132, 5405.620044, 1000]
    - [non_expert_demos, 2174.225316, 5469.587804, 1000]
    - [non_expert_demos, 2008.584952, 2872.549469, 1000]
    - [non_expert_demos, 2151.377709, 5212.264193, 1000]
    - [non_expert_demos, 2475.883867, 9625.668508, 1000]
    - [non_expert_demos, 2172.230392, 5425.82497, 1000]
    - [non_expert_demos, 2229.531217, 6526.361109, 1000]
    - [non_expert_demos, 2037.43295, 3468.923614, 1000]
    - [non_expert_demos, 2098.004329, 4449.809141, 1000]
    - [non_expert_demos, 2168.754954, 5396.017501, 1000]
    - [non_expert_demos, 2401.300571, 8677.637324, 1000]
    - [non_expert_demos, 2579.145265, 11492.55314, 1000]
    - [non_expert_demos, 418.1852666, -35874.76664, 1000]
    - [non_expert_demos, 2166.77641, 5237.808312, 1000]
    - [non_expert_demos, 2237.998248, 6063.144979, 1000]
    - [non_expert_demos, 2194.140082, 5647.936447, 1000]
    - [non_expert_demos, 2395.443547, 8391.149922, 1000]
    - [non_expert_demos, 2247.880142, 6059.839184, 1000]
    - [non_expert_demos, 2220.51483, 6000.307071, 1000]
    - [non_expert_demos, 2076.035735, 4119.723622, 1000]
    - [learner_rollouts, 4901.558067, 52826.54628, 1000]
    - [learner_rollouts, 4856.284189, 52273.82729, 1000]
    - [learner_rollouts, 4792.152624, 51707.98793, 1000]
    - [learner_rollouts, 5103.221515, 55646.90819, 1000]
    - [learner_rollouts, 4939.644229, 53521.22948, 1000]
    - [learner_rollouts, 4950.984882, 53870.14632, 1000]
    - [learner_rollouts, 4943.402894, 53606.3752, 1000]
    - [learner_rollouts, 4922.090159, 53525.79002, 1000]
    - [learner_rollouts, 4735.399615, 50919.96879, 1000]
    - [learner_rollouts, 5113.040443, 56396.52296, 1000]
    - [learner_rollouts, 4891.793041, 53101.50255, 1000]
    - [learner_rollouts, 4918.193065, 53066.95347, 1000]
    - [learner_rollouts, 4961.972408, 53516.63473, 1000]
    - [learner_rollouts, 4869.360927, 52529.4674, 1000]
    - [learner_rollouts, 4844.895201, 52275.63078, 1000]
    - [learner_rollouts, 4936.700099, 53594.20785, 1000]
    - [learner_rollouts, 4837.997776, 51927.54725, 1000]
    - [learner_rollouts, 4988.283262, 54160.04595, 1000]
    - [learner_rollouts, 4838.070615, 52393.43865, 1000]
    - [learner_rollouts, 4878.126975, 52805.6483, 1000]
    - [learner_rollouts, 5068.217614, 55527.73014, 1000]
    - [learner_rollouts, 4760.104001, 50844.68705, 1000]
    - [learner_rollouts, 4943.863277, 53770.60045, 1000]
    - [learner_rollouts, 4703.010843, 50248.30431, 1000]
    - [learner_rollouts, 4743.233417, 50555.64176, 1000]
    - [learner_rollouts, 5010.327835, 54934.69338, 1000]
    - [learner_rollouts, 4921.31385, 53212.23861, 1000]
    - [learner_rollouts, 4813.362297, 51775.47206, 1000]
    - [learner_rollouts, 4945.676375, 53891.42241, 1000]
    - [learner_rollouts, 5068.419909, 55727.79087, 1000]
    - [learner_rollouts, 4924.656888, 53581.95828, 1000]
    - [learner_rollouts, 5056.705695, 55556.80315, 1000]
    - [learner_rollouts, 4760.625621, 50905.58112, 1000]
    - [learner_rollouts, 4977.366066, 54660.96492, 1000]
    - [learner_rollouts, 5006.318012, 54466.09465, 1000]
    - [learner_rollouts, 4901.573076, 52941.76706, 1000]
    - [learner_rollouts, 4960.626705, 53710.17867, 1000]
    - [learner_rollouts, 4772.457421, 51375.88762, 1000]
    - [learner_rollouts, 4749.159798, 50871.8701, 1000]
    - [learner_rollouts, 4944.977356, 53614.52623, 1000]
    - [learner_rollouts, 4907.624725, 53251.38879, 1000]
    - [learner_rollouts, 4901.605621, 52693.45458, 1000]
    - [learner_rollouts, 4835.276048, 51915.68508, 1000]
    - [learner_rollouts, 4900.813581, 53009.85014, 1000]
    - [learner_rollouts, 4854.290808, 52379.74329, 1000]
    - [learner_rollouts, 4770.006909, 51037.41854, 1000]
    - [learner_rollouts, 4975.051484, 54125.39864, 1000]
    - [learner_rollouts, 4932.022341, 53337.24917, 1000]
    - [learner_rollouts, 4838.080797, 52088.25924, 1000]
    - [learner_rollouts, 4913.534262, 53329.97928, 1000]
    - [learner_rollouts, 5006.778593, 54699.67386, 1000]
    - [learner_rollouts, 4940.677533, 53575.75118, 1000]
    - [learner_rollouts, 4934.415779, 53337.04262, 1000]
    - [learner_rollouts, 4647.839653, 49320.1837, 1000]
    - [learner_rollouts, 5056.020914, 55273.71518, 1000]
    - [learner_rollouts, 4835.820755, 52088.31519, 1000]
    - [learner_rollouts, 4991.5424, 54387.60495, 1000]
    - [learner_rollouts, 5077.410439, 55803.25099, 1000]
    - [learner_rollouts, 4786.940851, 51128.95857, 1000]
    - [learner_rollouts, 4936.69829, 53539.76234, 1000]
    - [learner_rollouts, 4929.288391, 53312.19145, 1000]
    - [learner_rollouts, 4789.979891, 51038.68668, 1000]
    - [learner_rollouts, 4755.536957, 50596.55762, 1000]
    - [learner_rollouts, 4861.839656, 51757.67779, 1000]
    - [learner_rollouts, 5072.863737, 55866.5351, 1000]
    - [learner_rollouts, 4749.890407, 50695.67961, 1000]
    - [learner_rollouts, 4906.049624, 53240.39597, 1000]
    - [learner_rollouts, 4780.073083, 51550.42886, 1000]
    - [learner_rollouts, 4917.436796, 53049.54555, 1000]
    - [learner_rollouts, 4806.239881, 51716.98922, 1000]
    - [learner_rollouts, 4852.239329, 52033.65693, 1000]
    - [learner_rollouts, 4698.008724, 49785.30172, 1000]
    - [learner_rollouts, 4736.729097, 50255.77183, 1000]
    - [learner_rollouts, 4927.919299, 53698.9778, 1000]
    - [learner_rollouts, 4763.177195, 50921.0918, 1000]
    - [learner_rollouts, 4906.657511, 52776.95918, 1000]
    - [learner_rollouts, 4883.358325, 52766.54701, 1000]
    - [learner_rollouts, 4909.690689, 53186.16228, 1000]
    - [learner_rollouts, 4957.912843, 53625.30124, 1000]
    - [learner_rollouts, 4995.40586, 54584.76184, 1000]
wasserstein:
  w1: 0.46908582
  w2: 0.5142777309
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (largest gap rooty 0.63 spreads, limit 2.00; demos against demos 0.04; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.6339948578
  largest_gap_state: rooty
  mean_gap: 0.2220530985
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.6339948578, 0.01091469497, 0.1274984524, 0.1838875442]
    - [rootz, 0.5328377315, -0.07184694051, -0.04356694525, 0.05445796565]
    - [bshin, 0.3576772531, 0.140043918, 0.009881395717, 0.3640340347]
    - [ffoot, 0.3208339023, 0.328074308, 0.2577969108, 0.2235961307]
    - [rootx_vel, 0.277310554, 5.290806813, 5.625556057, 1.237188479]
    - [bfoot, 0.2612664471, 0.1511194577, 0.0639508623, 0.3783800282]
    - [bfoot_vel, 0.246024105, 0.1537973996, 0.2366800951, 11.4208552]
    - [ffoot_vel, 0.2214811521, 0.1665236113, 0.1750724438, 5.797947665]
    - [fthigh, 0.1840479663, 0.3978014494, 0.353005543, 0.24353347]
    - [bthigh, 0.1564722632, 0.01886094134, 0.02011269722, 0.3904048913]
    - [rooty_vel, 0.1312991582, -0.101545825, -0.08931695671, 1.705039716]
    - [bshin_vel, 0.1057080582, -0.1015847502, 0.02148966252, 9.632695087]
    - [rootz_vel, 0.0709056378, -0.07650999697, -0.07594766264, 0.6136630241]
    - [fthigh_vel, 0.0704110419, -0.08154109713, -0.04189623873, 6.979001583]
    - [fshin_vel, 0.06907014667, 0.4056421753, 0.4394662759, 15.52831372]
    - [fshin, 0.06873448276, 0.01251073943, 0.01599063821, 0.4860967819]
    - [bthigh_vel, 0.0668279164, -0.2154355579, -0.3127870962, 12.30251719]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap rootx_vel 2.53 spreads (limit 2.00); next rooty 1.17, rootz 1.04; demos against demos 0.04"
  largest_gap: 2.53092494
  largest_gap_state: rootx_vel
  mean_gap: 0.5565443071
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 20
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.53092494, 2.49432488, 5.625556057, 1.237188479]
    - [rooty, 1.168445781, 0.2081458077, 0.1274984524, 0.1838875442]
    - [rootz, 1.043152403, -0.02383639105, -0.04356694525, 0.05445796565]
    - [ffoot, 0.7776625644, 0.08413406894, 0.2577969108, 0.2235961307]
    - [fthigh, 0.6557606495, 0.1959254617, 0.353005543, 0.24353347]
    - [rootz_vel, 0.6368502872, -0.03049329734, -0.07594766264, 0.6136630241]
    - [fshin_vel, 0.3814080976, 0.1804612641, 0.4394662759, 15.52831372]
    - [bthigh, 0.3390489663, 0.1510277654, 0.02011269722, 0.3904048913]
    - [fshin, 0.338726551, -0.1321447629, 0.01599063821, 0.4860967819]
    - [ffoot_vel, 0.2924717686, -0.02960994514, 0.1750724438, 5.797947665]
    - [bthigh_vel, 0.2705505427, 0.03716949875, -0.3127870962, 12.30251719]
    - [fthigh_vel, 0.2593968332, -0.0161755397, -0.04189623873, 6.979001583]
    - [bfoot, 0.1912903944, 0.1343032715, 0.0639508623, 0.3783800282]
    - [bshin, 0.1850129159, 0.03433216021, 0.009881395717, 0.3640340347]
    - [bshin_vel, 0.157767831, -0.136851516, 0.02148966252, 9.632695087]
    - [rooty_vel, 0.1408545334, -0.03930075126, -0.08931695671, 1.705039716]
    - [bfoot_vel, 0.09192816256, 0.1714432868, 0.2366800951, 11.4208552]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap rootx_vel 0.33 spreads, limit 2.00; demos against demos 0.04; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.3292003508
  largest_gap_state: rootx_vel
  mean_gap: 0.07392845291
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.3292003508, 6.032838939, 5.625556057, 1.237188479]
    - [rootz, 0.09663531469, -0.04459960992, -0.04356694525, 0.05445796565]
    - [ffoot, 0.09356325474, 0.278139162, 0.2577969108, 0.2235961307]
    - [rooty, 0.07932561764, 0.1180417835, 0.1274984524, 0.1838875442]
    - [bfoot_vel, 0.06929499833, 0.3567911849, 0.2366800951, 11.4208552]
    - [fshin_vel, 0.06739958981, 0.4550554619, 0.4394662759, 15.52831372]
    - [fthigh_vel, 0.06609774102, 0.01097976699, -0.04189623873, 6.979001583]
    - [fshin, 0.06469939421, 0.01827346275, 0.01599063821, 0.4860967819]
    - [ffoot_vel, 0.06293180403, 0.3923800019, 0.1750724438, 5.797947665]
    - [bfoot, 0.05441212405, 0.0713872682, 0.0639508623, 0.3783800282]
    - [rootz_vel, 0.05127782216, -0.08228951371, -0.07594766264, 0.6136630241]
    - [bshin, 0.04677220865, 0.003581029598, 0.009881395717, 0.3640340347]
    - [bthigh_vel, 0.04429815961, -0.3857933418, -0.3127870962, 12.30251719]
    - [fthigh, 0.04348028035, 0.3497749071, 0.353005543, 0.24353347]
    - [bthigh, 0.0364175963, 0.01829646036, 0.02011269722, 0.3904048913]
    - [bshin_vel, 0.03369644622, 0.05321166881, 0.02148966252, 9.632695087]
    - [rooty_vel, 0.01728099689, -0.1049977697, -0.08931695671, 1.705039716]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 5.815064547
evaluated_run:
  directory: runs/half_cheetah_s6000_seed1
  state: done
  completed_iterations: 75
