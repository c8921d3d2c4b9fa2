# treward evaluate --reward /work/main/runs/results_half_cheetah/irl_random/reward.yaml --policy /work/main/runs/results_half_cheetah/irl_random/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 0.5552*fthigh + 0.345*bthigh*fshin + 0.6443*rooty*bshin*rootz_vel + 1.109*rooty*rootx_vel*rootz_vel - 0.5396*rooty*rootx_vel*bshin_vel - 0.4598*bthigh*fshin*bshin_vel + 0.2022*bshin*fthigh_vel*ffoot_vel + 0.4455*bfoot*fshin*rootz_vel - 0.2827*bfoot*fshin*bshin_vel + 0.3545*fshin*rootx_vel*bshin_vel - 0.4943*rootx_vel*bthigh_vel*bshin_vel + 0.7869*bshin_vel*fthigh_vel^2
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
  policy_file: /work/main/runs/results_half_cheetah/irl_random/policy.bin
  pooled:
    episodes: 30
    return_mean: -447.1260268
    return_std: 173.0215797
    mean_x_velocity: -0.08851969744
    mean_length: 1000
  std_of_seed_means: 34.31358049
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -457.5789867
        return_std: 149.2956455
        mean_x_velocity: -0.09761537149
        mean_length: 1000
        returns: [-540.6127708, -389.4905436, -630.0532913, -330.3183271, -413.2951854, -351.2292395, -367.5570802, -366.8788656, -815.7115672, -370.6429962]
        x_velocities: [-0.1612503422, -0.06249208172, -0.2404667808, 0.01018297244, -0.08555280055, -0.01569883725, -0.03506984279, -0.03844301528, -0.3050133831, -0.04234960366]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -400.8607307
        return_std: 153.4726109
        mean_x_velocity: -0.04964662484
        mean_length: 1000
        returns: [-484.0502216, -269.0766607, -333.361338, -376.2608275, -299.587925, -368.3793843, -830.2573982, -332.8668997, -325.8149893, -388.9516631]
        x_velocities: [-0.1396143677, 0.06600213735, -0.004762973934, -0.0474321403, 0.03104865624, -0.04607475062, -0.3073526808, 0.002888532542, 0.007201499758, -0.05837016103]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -482.9383631
        return_std: 201.0823305
        mean_x_velocity: -0.118297096
        mean_length: 1000
        returns: [-352.1716065, -340.4513984, -630.1371035, -373.1977693, -389.1313628, -371.5226785, -313.587826, -895.8422702, -797.7141476, -365.6274678]
        x_velocities: [-0.02754135056, -0.01587948201, -0.2334890177, -0.04088398015, -0.05927499554, -0.04602003843, 0.01982008339, -0.4091461045, -0.3333522299, -0.03720384455]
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
return_ratio: -0.08500218991
correlation:
  pearson: -0.4154034096
  pearson_without_learner: 0.9633319126
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, -447.4357422, 1000]
    - [expert_policy_rollouts, 5516.444315, -419.3411912, 1000]
    - [expert_policy_rollouts, 5705.221824, -386.0819125, 1000]
    - [expert_policy_rollouts, 5535.580375, -438.2913966, 1000]
    - [expert_policy_rollouts, 5693.466849, -377.0368741, 1000]
    - [expert_policy_rollouts, 5525.734575, -412.2407515, 1000]
    - [expert_policy_rollouts, 5495.14379, -510.1239018, 1000]
    - [expert_policy_rollouts, 5663.237617, -312.0018038, 1000]
    - [expert_policy_rollouts, 5574.007402, -393.0837943, 1000]
    - [expert_policy_rollouts, 5575.568602, -363.5844136, 1000]
    - [expert_policy_rollouts, 5382.354018, -531.7141197, 1000]
    - [expert_policy_rollouts, 5637.947771, -257.5450461, 1000]
    - [expert_policy_rollouts, 5633.585168, -376.2171407, 1000]
    - [expert_policy_rollouts, 5714.946025, -244.467389, 1000]
    - [expert_policy_rollouts, 5591.384995, -341.0422314, 1000]
    - [expert_policy_rollouts, 5620.163879, -358.7315143, 1000]
    - [expert_policy_rollouts, 5685.453349, -264.1653419, 1000]
    - [expert_policy_rollouts, 5700.89128, -327.864898, 1000]
    - [expert_policy_rollouts, 5620.805973, -371.8752503, 1000]
    - [expert_policy_rollouts, 5675.758826, -326.6691293, 1000]
    - [expert_policy_rollouts, 5658.891706, -288.7500502, 1000]
    - [expert_policy_rollouts, 5682.468694, -204.080593, 1000]
    - [expert_policy_rollouts, 5630.423941, -397.6883779, 1000]
    - [expert_policy_rollouts, 5615.643035, -379.2181942, 1000]
    - [expert_policy_rollouts, 5527.276105, -433.4997546, 1000]
    - [expert_policy_rollouts, 5542.543462, -487.4268444, 1000]
    - [expert_policy_rollouts, 5606.505707, -290.1071934, 1000]
    - [expert_policy_rollouts, 5593.955701, -359.3913362, 1000]
    - [expert_policy_rollouts, 5660.693622, -288.3097636, 1000]
    - [expert_policy_rollouts, 5607.383154, -441.2647529, 1000]
    - [expert_policy_rollouts, 5701.912259, -218.0641703, 1000]
    - [expert_policy_rollouts, 5587.315214, -370.5126992, 1000]
    - [expert_policy_rollouts, 5580.017276, -368.740135, 1000]
    - [expert_policy_rollouts, 5577.410829, -413.5245462, 1000]
    - [expert_policy_rollouts, 5658.118261, -417.6554281, 1000]
    - [expert_policy_rollouts, 5626.344991, -400.1715807, 1000]
    - [expert_policy_rollouts, 5572.835391, -547.5167548, 1000]
    - [expert_policy_rollouts, 5649.156632, -271.1124849, 1000]
    - [expert_policy_rollouts, 5675.92379, -395.0062676, 1000]
    - [expert_policy_rollouts, 5651.796395, -290.7271301, 1000]
    - [expert_policy_rollouts, 5651.299773, -309.3267498, 1000]
    - [expert_policy_rollouts, 5563.935557, -381.1869151, 1000]
    - [expert_policy_rollouts, 5715.930951, -373.4307419, 1000]
    - [expert_policy_rollouts, 5585.651744, -311.9742033, 1000]
    - [expert_policy_rollouts, 5588.122432, -358.783686, 1000]
    - [expert_policy_rollouts, 5644.324053, -334.7319058, 1000]
    - [expert_policy_rollouts, 5592.972003, -388.409715, 1000]
    - [expert_policy_rollouts, 5644.175305, -347.726104, 1000]
    - [expert_policy_rollouts, 5653.833459, -359.7913214, 1000]
    - [expert_policy_rollouts, 5665.017827, -333.0937886, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -2565.356047, 1000]
    - [non_expert_policy_rollouts, 2483.141071, -3649.113413, 1000]
    - [non_expert_policy_rollouts, 2309.817851, -2115.615427, 1000]
    - [non_expert_policy_rollouts, 2513.220534, -2664.576838, 1000]
    - [non_expert_policy_rollouts, 2465.522603, -2648.08859, 1000]
    - [non_expert_policy_rollouts, 2499.323622, -2740.849557, 1000]
    - [non_expert_policy_rollouts, 2344.729081, -2977.940902, 1000]
    - [non_expert_policy_rollouts, 2428.871368, -3128.933921, 1000]
    - [non_expert_policy_rollouts, 2145.040223, -3255.053911, 1000]
    - [non_expert_policy_rollouts, 2074.018536, -3305.98252, 1000]
    - [non_expert_policy_rollouts, 2282.095231, -2797.615176, 1000]
    - [non_expert_policy_rollouts, 2145.208294, -3720.672745, 1000]
    - [non_expert_policy_rollouts, 2158.284768, -3357.204173, 1000]
    - [non_expert_policy_rollouts, 2288.684121, -3151.481615, 1000]
    - [non_expert_policy_rollouts, 2196.601662, -3325.466891, 1000]
    - [non_expert_policy_rollouts, 2318.664154, -3579.484053, 1000]
    - [non_expert_policy_rollouts, 2517.207544, -2439.139894, 1000]
    - [non_expert_policy_rollouts, 2461.692137, -3032.515608, 1000]
    - [non_expert_policy_rollouts, 2386.111393, -4148.180058, 1000]
    - [non_expert_policy_rollouts, 2273.439479, -2609.072362, 1000]
    - [non_expert_policy_rollouts, 2242.363703, -2222.462004, 1000]
    - [non_expert_policy_rollouts, 2142.991051, -4322.649764, 1000]
    - [non_expert_policy_rollouts, 2438.816749, -3111.823772, 1000]
    - [non_expert_policy_rollouts, 2454.872169, -3637.362825, 1000]
    - [non_expert_policy_rollouts, 2418.473596, -2819.559355, 1000]
    - [non_expert_policy_rollouts, 2325.415514, -4133.400912, 1000]
    - [non_expert_policy_rollouts, 2312.599291, -3269.952522, 1000]
    - [non_expert_policy_rollouts, 2246.085948, -4003.32204, 1000]
    - [non_expert_policy_rollouts, 2529.234624, -3248.946818, 1000]
    - [non_expert_policy_rollouts, 2019.626094, -3484.322101, 1000]
    - [non_expert_policy_rollouts, 2448.147397, -3091.601652, 1000]
    - [non_expert_policy_rollouts, 2373.906265, -3514.153623, 1000]
    - [non_expert_policy_rollouts, 2512.893303, -2717.193514, 1000]
    - [non_expert_policy_rollouts, 2567.304522, -3024.526212, 1000]
    - [non_expert_policy_rollouts, 2393.302011, -3402.549356, 1000]
    - [non_expert_policy_rollouts, 2209.172466, -2311.240078, 1000]
    - [non_expert_policy_rollouts, 2268.69878, -2646.952386, 1000]
    - [non_expert_policy_rollouts, 2368.124592, -2416.487712, 1000]
    - [non_expert_policy_rollouts, 2257.219707, -2858.523273, 1000]
    - [non_expert_policy_rollouts, 2162.927422, -3144.167388, 1000]
    - [non_expert_policy_rollouts, 2493.436446, -3297.254442, 1000]
    - [non_expert_policy_rollouts, 2439.904089, -2326.43777, 1000]
    - [non_expert_policy_rollouts, 2346.71562, -1685.629807, 1000]
    - [non_expert_policy_rollouts, 2524.365043, -2582.992477, 1000]
    - [non_expert_policy_rollouts, 2300.059187, -2592.321986, 1000]
    - [non_expert_policy_rollouts, 2361.521203, -3296.334891, 1000]
    - [non_expert_policy_rollouts, 2215.7994, -2952.90667, 1000]
    - [non_expert_policy_rollouts, 2430.059884, -3408.619414, 1000]
    - [non_expert_policy_rollouts, 2502.801995, -2861.17707, 1000]
    - [non_expert_policy_rollouts, 2230.398827, -3388.318236, 1000]
    - [learner_rollouts, -388.4092336, 5465.758636, 1000]
    - [learner_rollouts, -333.2968701, 5221.890207, 1000]
    - [learner_rollouts, -345.9730032, 5663.489432, 1000]
    - [learner_rollouts, -441.7042147, 13056.06481, 1000]
    - [learner_rollouts, -878.6692641, 117205.1107, 1000]
    - [learner_rollouts, -397.1184026, 4982.219642, 1000]
    - [learner_rollouts, -362.2456326, 4744.739571, 1000]
    - [learner_rollouts, -360.107259, 4612.220082, 1000]
    - [learner_rollouts, -396.7152875, 5858.43944, 1000]
    - [learner_rollouts, -345.1731782, 5149.188874, 1000]
    - [learner_rollouts, -650.891548, 42315.51512, 1000]
    - [learner_rollouts, -643.1902363, 31159.25203, 1000]
    - [learner_rollouts, -542.2698923, 22868.55239, 1000]
    - [learner_rollouts, -831.1093225, 62129.785, 1000]
    - [learner_rollouts, -610.787482, 23875.7411, 1000]
    - [learner_rollouts, -315.3926762, 5625.579747, 1000]
    - [learner_rollouts, -340.3728163, 4962.215143, 1000]
    - [learner_rollouts, -385.9062781, 5386.479961, 1000]
    - [learner_rollouts, -420.4427945, 7292.68286, 1000]
    - [learner_rollouts, -322.0927017, 5251.077758, 1000]
    - [learner_rollouts, -332.920024, 4591.879789, 1000]
    - [learner_rollouts, -322.9793596, 4926.982838, 1000]
    - [learner_rollouts, -327.9831468, 4345.189397, 1000]
    - [learner_rollouts, -311.3841592, 4941.85261, 1000]
    - [learner_rollouts, -332.3637653, 5414.137016, 1000]
    - [learner_rollouts, -352.3663535, 5826.4759, 1000]
    - [learner_rollouts, -312.2042633, 5247.962215, 1000]
    - [learner_rollouts, -407.0918066, 5109.021571, 1000]
    - [learner_rollouts, -612.762416, 57411.93446, 1000]
    - [learner_rollouts, -328.2030411, 5424.343237, 1000]
    - [learner_rollouts, -352.7580047, 5554.117369, 1000]
    - [learner_rollouts, -343.801034, 5015.850067, 1000]
    - [learner_rollouts, -407.0336717, 5583.839503, 1000]
    - [learner_rollouts, -722.8748814, 28703.22725, 1000]
    - [learner_rollouts, -307.4656926, 5640.476336, 1000]
    - [learner_rollouts, -376.0788909, 5674.338129, 1000]
    - [learner_rollouts, -383.1510311, 5287.081272, 1000]
    - [learner_rollouts, -334.8280884, 5212.722425, 1000]
    - [learner_rollouts, -358.5311873, 4897.43691, 1000]
    - [learner_rollouts, -383.7755839, 5406.694203, 1000]
    - [learner_rollouts, -300.2441072, 5284.685568, 1000]
    - [learner_rollouts, -533.4995717, 15492.01219, 1000]
    - [learner_rollouts, -333.3995823, 5267.333737, 1000]
    - [learner_rollouts, -409.0918482, 16607.39118, 1000]
    - [learner_rollouts, -368.3305628, 5173.657127, 1000]
    - [learner_rollouts, -704.081183, 77260.69815, 1000]
    - [learner_rollouts, -316.1897735, 5139.632904, 1000]
    - [learner_rollouts, -368.6191659, 5746.632003, 1000]
    - [learner_rollouts, -368.6865789, 5290.777757, 1000]
    - [learner_rollouts, -325.1679174, 4900.387366, 1000]
wasserstein:
  w1: 16.36111562
  w2: 33.4753894
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.104889301
