# treward evaluate --reward runs/hc_induction_trajectory_seed2/reward.yaml --policy runs/hc_induction_trajectory_seed2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 65.42*rootx_vel - 0.6284*rooty_vel + 1.002*ffoot_vel - 46.13*rootx_vel*rooty_vel - 49.4*rootx_vel*ffoot_vel + 2.041*rooty_vel*ffoot_vel - 56.26*rootx_vel*rooty_vel*ffoot_vel - 3.535*ffoot + 37.39*ffoot*rootx_vel + 70.45*rootx_vel^2 + 44.81*ffoot*rootx_vel^2 + 173.5*rootx_vel^3 - 9.822*rooty^3 + 12.61*rootz*rooty^2 + 21.7*fshin*bshin_vel - 14.34*bthigh*fshin - 9.597*fshin*bthigh_vel - 31.86*bshin*fthigh*fshin_vel + 28.9*rootz*fshin*bthigh_vel - 364.1*ffoot*rootz_vel^2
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
  policy_file: runs/hc_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 5197.929063
    return_std: 96.06803522
    mean_x_velocity: 5.662500311
    mean_length: 1000
  std_of_seed_means: 18.24523332
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5216.997039
        return_std: 105.5647895
        mean_x_velocity: 5.68207932
        mean_length: 1000
        returns: [5328.572349, 5130.2111, 5126.894019, 5164.93258, 5210.189117, 5016.567209, 5360.18233, 5322.043656, 5309.762814, 5200.615215]
        x_velocities: [5.795207724, 5.591852229, 5.592868594, 5.627699972, 5.673599864, 5.484240077, 5.826845594, 5.789206077, 5.773769346, 5.665503722]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5173.34044
        return_std: 90.64197415
        mean_x_velocity: 5.637816855
        mean_length: 1000
        returns: [5001.695223, 5349.0209, 5216.329377, 5239.015266, 5166.008843, 5187.014425, 5179.740081, 5124.201615, 5206.130915, 5064.247757]
        x_velocities: [5.46495668, 5.815518157, 5.680220485, 5.705409414, 5.627957458, 5.652914993, 5.644391184, 5.585985668, 5.673701862, 5.527112654]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5203.44971
        return_std: 85.60750137
        mean_x_velocity: 5.667604758
        mean_length: 1000
        returns: [5194.600019, 5356.049469, 5271.249914, 5168.930602, 5113.902635, 5231.29603, 5190.772093, 5038.732836, 5179.161946, 5289.801552]
        x_velocities: [5.660763693, 5.819429462, 5.734711571, 5.634396132, 5.576389978, 5.694854189, 5.656000074, 5.502778262, 5.64344425, 5.753279968]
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
return_ratio: 0.9881673774
learned_return_gap: -4016.568
correlation:
  pearson: 0.9984861296
  pearson_without_learner: 0.9995260378
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 62027.42164, 1000]
    - [expert_policy_rollouts, 5516.444315, 58654.82182, 1000]
    - [expert_policy_rollouts, 5705.221824, 65153.47124, 1000]
    - [expert_policy_rollouts, 5535.580375, 59323.55977, 1000]
    - [expert_policy_rollouts, 5693.466849, 64012.57594, 1000]
    - [expert_policy_rollouts, 5525.734575, 59291.25162, 1000]
    - [expert_policy_rollouts, 5495.14379, 58637.49054, 1000]
    - [expert_policy_rollouts, 5663.237617, 64049.80968, 1000]
    - [expert_policy_rollouts, 5574.007402, 60666.75381, 1000]
    - [expert_policy_rollouts, 5575.568602, 60688.49339, 1000]
    - [expert_policy_rollouts, 5382.354018, 55022.35921, 1000]
    - [expert_policy_rollouts, 5637.947771, 62848.89758, 1000]
    - [expert_policy_rollouts, 5633.585168, 62361.14917, 1000]
    - [expert_policy_rollouts, 5714.946025, 64534.76746, 1000]
    - [expert_policy_rollouts, 5591.384995, 61977.8348, 1000]
    - [expert_policy_rollouts, 5620.163879, 61903.40859, 1000]
    - [expert_policy_rollouts, 5685.453349, 64521.75162, 1000]
    - [expert_policy_rollouts, 5700.89128, 64437.8949, 1000]
    - [expert_policy_rollouts, 5620.805973, 62220.98016, 1000]
    - [expert_policy_rollouts, 5675.758826, 64109.70544, 1000]
    - [expert_policy_rollouts, 5658.891706, 63461.05213, 1000]
    - [expert_policy_rollouts, 5682.468694, 64247.55132, 1000]
    - [expert_policy_rollouts, 5630.423941, 62585.93401, 1000]
    - [expert_policy_rollouts, 5615.643035, 62112.83317, 1000]
    - [expert_policy_rollouts, 5527.276105, 59438.90122, 1000]
    - [expert_policy_rollouts, 5542.543462, 59744.76499, 1000]
    - [expert_policy_rollouts, 5606.505707, 61863.45763, 1000]
    - [expert_policy_rollouts, 5593.955701, 61409.58341, 1000]
    - [expert_policy_rollouts, 5660.693622, 63213.29902, 1000]
    - [expert_policy_rollouts, 5607.383154, 62210.33826, 1000]
    - [expert_policy_rollouts, 5701.912259, 64465.46569, 1000]
    - [expert_policy_rollouts, 5587.315214, 61443.59688, 1000]
    - [expert_policy_rollouts, 5580.017276, 60804.75979, 1000]
    - [expert_policy_rollouts, 5577.410829, 60146.42203, 1000]
    - [expert_policy_rollouts, 5658.118261, 63103.46484, 1000]
    - [expert_policy_rollouts, 5626.344991, 62346.42257, 1000]
    - [expert_policy_rollouts, 5572.835391, 60625.29868, 1000]
    - [expert_policy_rollouts, 5649.156632, 63137.37964, 1000]
    - [expert_policy_rollouts, 5675.92379, 64123.46305, 1000]
    - [expert_policy_rollouts, 5651.796395, 63373.38684, 1000]
    - [expert_policy_rollouts, 5651.299773, 63261.90706, 1000]
    - [expert_policy_rollouts, 5563.935557, 60473.15267, 1000]
    - [expert_policy_rollouts, 5715.930951, 65140.80698, 1000]
    - [expert_policy_rollouts, 5585.651744, 61402.00643, 1000]
    - [expert_policy_rollouts, 5588.122432, 61157.20306, 1000]
    - [expert_policy_rollouts, 5644.324053, 62811.02232, 1000]
    - [expert_policy_rollouts, 5592.972003, 61145.20243, 1000]
    - [expert_policy_rollouts, 5644.175305, 62420.16454, 1000]
    - [expert_policy_rollouts, 5653.833459, 62901.57136, 1000]
    - [expert_policy_rollouts, 5665.017827, 63754.39813, 1000]
    - [non_expert_demos, 2174.461132, -2535.531612, 1000]
    - [non_expert_demos, 2238.504833, -2076.079899, 1000]
    - [non_expert_demos, 2381.159331, -408.6516138, 1000]
    - [non_expert_demos, 2290.359535, -1816.32548, 1000]
    - [non_expert_demos, 2030.073683, -4246.474612, 1000]
    - [non_expert_demos, 2463.701224, 318.5035683, 1000]
    - [non_expert_demos, 2285.122749, -1805.595288, 1000]
    - [non_expert_demos, 2283.553456, -1547.31476, 1000]
    - [non_expert_demos, 2126.655732, -3166.581856, 1000]
    - [non_expert_demos, 2286.56797, -1048.787079, 1000]
    - [non_expert_demos, 2312.804213, -1055.308983, 1000]
    - [non_expert_demos, 2064.029238, -4298.497642, 1000]
    - [non_expert_demos, 2453.879998, 469.2515415, 1000]
    - [non_expert_demos, 1957.985227, -5202.180819, 1000]
    - [non_expert_demos, 2253.091117, -2189.710894, 1000]
    - [non_expert_demos, 2369.583829, -603.1265064, 1000]
    - [non_expert_demos, 2397.543881, -233.5679246, 1000]
    - [non_expert_demos, 2465.650439, 529.016331, 1000]
    - [non_expert_demos, 2194.465919, -2336.213031, 1000]
    - [non_expert_demos, 2262.963228, -1981.745557, 1000]
    - [learner_rollouts, 5305.969717, 58026.27815, 1000]
    - [learner_rollouts, 4957.120783, 47786.12321, 1000]
    - [learner_rollouts, 5220.970963, 55427.19185, 1000]
    - [learner_rollouts, 5335.963361, 58955.10946, 1000]
    - [learner_rollouts, 5140.181638, 53394.77527, 1000]
    - [learner_rollouts, 5076.498381, 51309.24151, 1000]
    - [learner_rollouts, 5196.36294, 54705.81162, 1000]
    - [learner_rollouts, 5259.580037, 56375.02182, 1000]
    - [learner_rollouts, 5329.0282, 58667.7998, 1000]
    - [learner_rollouts, 5172.021319, 54815.89896, 1000]
    - [learner_rollouts, 5050.958359, 50471.40663, 1000]
    - [learner_rollouts, 5291.113919, 58027.86845, 1000]
    - [learner_rollouts, 5247.776543, 55894.97818, 1000]
    - [learner_rollouts, 5124.574845, 52499.23493, 1000]
    - [learner_rollouts, 5146.332182, 53394.67257, 1000]
    - [learner_rollouts, 5083.426257, 51577.74621, 1000]
    - [learner_rollouts, 5178.737508, 54165.07931, 1000]
    - [learner_rollouts, 5139.731734, 53313.93237, 1000]
    - [learner_rollouts, 5203.674137, 54761.46975, 1000]
    - [learner_rollouts, 4951.145371, 48054.08466, 1000]
    - [learner_rollouts, 5034.483233, 50727.09261, 1000]
    - [learner_rollouts, 5158.898253, 53363.97404, 1000]
    - [learner_rollouts, 5177.5682, 54337.42416, 1000]
    - [learner_rollouts, 5209.188199, 55194.48206, 1000]
    - [learner_rollouts, 5263.63287, 56905.83798, 1000]
    - [learner_rollouts, 5547.754391, 66246.98464, 1000]
    - [learner_rollouts, 5263.934691, 56015.16407, 1000]
    - [learner_rollouts, 5214.720916, 55226.50794, 1000]
    - [learner_rollouts, 5290.05008, 57364.16142, 1000]
    - [learner_rollouts, 5065.676779, 51032.54082, 1000]
    - [learner_rollouts, 5267.499467, 57123.11515, 1000]
    - [learner_rollouts, 5168.932053, 53561.20702, 1000]
    - [learner_rollouts, 5101.673583, 51791.10625, 1000]
    - [learner_rollouts, 5207.410706, 54982.16991, 1000]
    - [learner_rollouts, 5016.449172, 49342.2066, 1000]
    - [learner_rollouts, 5092.031573, 51732.58725, 1000]
    - [learner_rollouts, 5276.443948, 56470.53726, 1000]
    - [learner_rollouts, 5317.672181, 58284.26363, 1000]
    - [learner_rollouts, 5177.077038, 53934.39102, 1000]
    - [learner_rollouts, 5338.374756, 58610.14402, 1000]
    - [learner_rollouts, 5244.221971, 56059.79632, 1000]
    - [learner_rollouts, 5311.207604, 57910.97366, 1000]
    - [learner_rollouts, 5069.967696, 50477.23388, 1000]
    - [learner_rollouts, 5272.098563, 56642.94018, 1000]
    - [learner_rollouts, 5278.321145, 56857.94307, 1000]
    - [learner_rollouts, 5056.595613, 50812.86301, 1000]
    - [learner_rollouts, 5317.933228, 58174.57528, 1000]
    - [learner_rollouts, 5249.55289, 56195.28997, 1000]
    - [learner_rollouts, 5415.264067, 60586.17251, 1000]
    - [learner_rollouts, 5250.281153, 56570.67461, 1000]
    - [learner_rollouts, 5246.391608, 56458.80036, 1000]
    - [learner_rollouts, 5175.938458, 53712.23749, 1000]
    - [learner_rollouts, 5181.36558, 54034.12751, 1000]
    - [learner_rollouts, 5284.811792, 56758.67752, 1000]
    - [learner_rollouts, 5155.75929, 53290.19167, 1000]
    - [learner_rollouts, 5226.114629, 55485.08899, 1000]
    - [learner_rollouts, 5228.471694, 55423.66669, 1000]
    - [learner_rollouts, 4983.754888, 48002.29805, 1000]
    - [learner_rollouts, 5532.389555, 64865.31062, 1000]
    - [learner_rollouts, 5351.528854, 59193.58086, 1000]
    - [learner_rollouts, 5143.289016, 53276.0156, 1000]
    - [learner_rollouts, 5073.565766, 51442.00383, 1000]
    - [learner_rollouts, 5183.953181, 54140.43276, 1000]
    - [learner_rollouts, 4990.37054, 48997.14858, 1000]
    - [learner_rollouts, 5108.62755, 52159.94128, 1000]
    - [learner_rollouts, 5219.911214, 55290.63152, 1000]
    - [learner_rollouts, 5188.528548, 54259.11618, 1000]
    - [learner_rollouts, 5228.835432, 55939.23659, 1000]
    - [learner_rollouts, 5190.528979, 54023.47012, 1000]
    - [learner_rollouts, 5412.898596, 61556.81972, 1000]
    - [learner_rollouts, 5203.120055, 54342.81826, 1000]
    - [learner_rollouts, 5114.036398, 52106.11834, 1000]
    - [learner_rollouts, 5171.898029, 53533.85501, 1000]
    - [learner_rollouts, 5246.192992, 55583.60524, 1000]
    - [learner_rollouts, 5236.704855, 56062.61867, 1000]
    - [learner_rollouts, 5125.222727, 52647.30448, 1000]
    - [learner_rollouts, 5034.090499, 49965.5637, 1000]
    - [learner_rollouts, 5049.139818, 50549.62285, 1000]
    - [learner_rollouts, 5310.035703, 58933.41739, 1000]
    - [learner_rollouts, 5276.703304, 56884.56671, 1000]
wasserstein:
  w1: 0.4575911789
  w2: 0.5048566494
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 9.607343854
