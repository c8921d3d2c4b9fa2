# treward evaluate --reward /work/main/runs/results_half_cheetah/irl_linear/reward.yaml --policy /work/main/runs/results_half_cheetah/irl_linear/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 0.4394*rootz - 0.04874*rooty + 0.2716*bthigh - 0.2631*bshin - 0.2425*bfoot + 0.7987*fthigh + 0.4096*fshin + 0.5865*ffoot + 1.956*rootx_vel + 0.5169*rootz_vel - 0.8095*rooty_vel + 0.6939*bthigh_vel + 0.5788*bshin_vel - 0.4904*bfoot_vel + 0.7409*fthigh_vel - 0.7145*fshin_vel + 0.682*ffoot_vel
reward_parameters: 17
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
  policy_file: /work/main/runs/results_half_cheetah/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 2636.028554
    return_std: 122.9025322
    mean_x_velocity: 2.99665473
    mean_length: 1000
  std_of_seed_means: 23.29478571
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2626.113065
        return_std: 109.3319772
        mean_x_velocity: 2.987724045
        mean_length: 1000
        returns: [2742.770922, 2644.653192, 2558.863059, 2699.941004, 2343.836341, 2642.006634, 2668.729709, 2721.068638, 2570.848644, 2668.412502]
        x_velocities: [3.108735188, 2.99978403, 2.919720673, 3.061087915, 2.705829447, 3.005095659, 3.029037547, 3.083419583, 2.932391931, 3.032138481]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2613.779078
        return_std: 141.145444
        mean_x_velocity: 2.97361121
        mean_length: 1000
        returns: [2604.42729, 2731.157655, 2641.91223, 2485.531514, 2453.741722, 2868.729323, 2371.757162, 2625.601085, 2750.535425, 2604.397373]
        x_velocities: [2.962848769, 3.090964352, 3.008317295, 2.843490019, 2.815266871, 3.22665621, 2.731131853, 2.985047799, 3.107338625, 2.965050308]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2668.19352
        return_std: 108.6813624
        mean_x_velocity: 3.028628934
        mean_length: 1000
        returns: [2664.654838, 2554.378955, 2740.871735, 2591.530754, 2910.296906, 2735.413632, 2731.635021, 2627.793905, 2600.987278, 2524.372172]
        x_velocities: [3.024383403, 2.919885746, 3.100514741, 2.957186231, 3.26812209, 3.093283619, 3.089778676, 2.986947984, 2.959355586, 2.886831264]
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
return_ratio: 0.5011298522
correlation:
  pearson: 0.9136894522
  pearson_without_learner: 0.9997094879
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 623.9843738, 1000]
    - [expert_policy_rollouts, 5516.444315, 449.6037478, 1000]
    - [expert_policy_rollouts, 5705.221824, 853.9128229, 1000]
    - [expert_policy_rollouts, 5535.580375, 477.8187038, 1000]
    - [expert_policy_rollouts, 5693.466849, 760.4728801, 1000]
    - [expert_policy_rollouts, 5525.734575, 505.6289978, 1000]
    - [expert_policy_rollouts, 5495.14379, 450.975705, 1000]
    - [expert_policy_rollouts, 5663.237617, 773.9520016, 1000]
    - [expert_policy_rollouts, 5574.007402, 592.9703015, 1000]
    - [expert_policy_rollouts, 5575.568602, 530.2979087, 1000]
    - [expert_policy_rollouts, 5382.354018, 261.7043826, 1000]
    - [expert_policy_rollouts, 5637.947771, 719.5301916, 1000]
    - [expert_policy_rollouts, 5633.585168, 688.6175193, 1000]
    - [expert_policy_rollouts, 5714.946025, 813.4786662, 1000]
    - [expert_policy_rollouts, 5591.384995, 682.7352276, 1000]
    - [expert_policy_rollouts, 5620.163879, 629.2379858, 1000]
    - [expert_policy_rollouts, 5685.453349, 846.6196871, 1000]
    - [expert_policy_rollouts, 5700.89128, 803.108336, 1000]
    - [expert_policy_rollouts, 5620.805973, 657.3761857, 1000]
    - [expert_policy_rollouts, 5675.758826, 724.89685, 1000]
    - [expert_policy_rollouts, 5658.891706, 747.8594608, 1000]
    - [expert_policy_rollouts, 5682.468694, 810.1427125, 1000]
    - [expert_policy_rollouts, 5630.423941, 658.9578446, 1000]
    - [expert_policy_rollouts, 5615.643035, 616.1109338, 1000]
    - [expert_policy_rollouts, 5527.276105, 476.2791075, 1000]
    - [expert_policy_rollouts, 5542.543462, 474.6059138, 1000]
    - [expert_policy_rollouts, 5606.505707, 687.3778585, 1000]
    - [expert_policy_rollouts, 5593.955701, 653.2817586, 1000]
    - [expert_policy_rollouts, 5660.693622, 689.2344934, 1000]
    - [expert_policy_rollouts, 5607.383154, 660.0240515, 1000]
    - [expert_policy_rollouts, 5701.912259, 793.0418157, 1000]
    - [expert_policy_rollouts, 5587.315214, 598.8174617, 1000]
    - [expert_policy_rollouts, 5580.017276, 622.2421556, 1000]
    - [expert_policy_rollouts, 5577.410829, 523.5958026, 1000]
    - [expert_policy_rollouts, 5658.118261, 700.8136354, 1000]
    - [expert_policy_rollouts, 5626.344991, 672.5408616, 1000]
    - [expert_policy_rollouts, 5572.835391, 531.3489881, 1000]
    - [expert_policy_rollouts, 5649.156632, 718.2992091, 1000]
    - [expert_policy_rollouts, 5675.92379, 767.7585236, 1000]
    - [expert_policy_rollouts, 5651.796395, 714.0770273, 1000]
    - [expert_policy_rollouts, 5651.299773, 698.8255672, 1000]
    - [expert_policy_rollouts, 5563.935557, 561.4153685, 1000]
    - [expert_policy_rollouts, 5715.930951, 833.0626356, 1000]
    - [expert_policy_rollouts, 5585.651744, 655.8949311, 1000]
    - [expert_policy_rollouts, 5588.122432, 559.8617175, 1000]
    - [expert_policy_rollouts, 5644.324053, 688.7020331, 1000]
    - [expert_policy_rollouts, 5592.972003, 612.8821552, 1000]
    - [expert_policy_rollouts, 5644.175305, 629.2716505, 1000]
    - [expert_policy_rollouts, 5653.833459, 667.4437886, 1000]
    - [expert_policy_rollouts, 5665.017827, 722.3682215, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -5474.2894, 1000]
    - [non_expert_policy_rollouts, 2483.141071, -5221.832384, 1000]
    - [non_expert_policy_rollouts, 2309.817851, -5660.703897, 1000]
    - [non_expert_policy_rollouts, 2513.220534, -5098.707944, 1000]
    - [non_expert_policy_rollouts, 2465.522603, -5243.546854, 1000]
    - [non_expert_policy_rollouts, 2499.323622, -5084.149116, 1000]
    - [non_expert_policy_rollouts, 2344.729081, -5300.156475, 1000]
    - [non_expert_policy_rollouts, 2428.871368, -5416.047207, 1000]
    - [non_expert_policy_rollouts, 2145.040223, -5744.560564, 1000]
    - [non_expert_policy_rollouts, 2074.018536, -5887.538105, 1000]
    - [non_expert_policy_rollouts, 2282.095231, -5543.87667, 1000]
    - [non_expert_policy_rollouts, 2145.208294, -5685.902679, 1000]
    - [non_expert_policy_rollouts, 2158.284768, -5674.663115, 1000]
    - [non_expert_policy_rollouts, 2288.684121, -5560.911999, 1000]
    - [non_expert_policy_rollouts, 2196.601662, -5724.58691, 1000]
    - [non_expert_policy_rollouts, 2318.664154, -5413.938058, 1000]
    - [non_expert_policy_rollouts, 2517.207544, -5212.380615, 1000]
    - [non_expert_policy_rollouts, 2461.692137, -5365.136691, 1000]
    - [non_expert_policy_rollouts, 2386.111393, -5281.661894, 1000]
    - [non_expert_policy_rollouts, 2273.439479, -5629.481382, 1000]
    - [non_expert_policy_rollouts, 2242.363703, -5561.561235, 1000]
    - [non_expert_policy_rollouts, 2142.991051, -5732.26662, 1000]
    - [non_expert_policy_rollouts, 2438.816749, -5057.480589, 1000]
    - [non_expert_policy_rollouts, 2454.872169, -5198.583391, 1000]
    - [non_expert_policy_rollouts, 2418.473596, -5351.032682, 1000]
    - [non_expert_policy_rollouts, 2325.415514, -5251.702002, 1000]
    - [non_expert_policy_rollouts, 2312.599291, -5548.6571, 1000]
    - [non_expert_policy_rollouts, 2246.085948, -5375.098567, 1000]
    - [non_expert_policy_rollouts, 2529.234624, -4929.593737, 1000]
    - [non_expert_policy_rollouts, 2019.626094, -5923.791397, 1000]
    - [non_expert_policy_rollouts, 2448.147397, -5246.516943, 1000]
    - [non_expert_policy_rollouts, 2373.906265, -5406.366544, 1000]
    - [non_expert_policy_rollouts, 2512.893303, -5293.309402, 1000]
    - [non_expert_policy_rollouts, 2567.304522, -5064.270943, 1000]
    - [non_expert_policy_rollouts, 2393.302011, -5350.301668, 1000]
    - [non_expert_policy_rollouts, 2209.172466, -5685.760874, 1000]
    - [non_expert_policy_rollouts, 2268.69878, -5560.439004, 1000]
    - [non_expert_policy_rollouts, 2368.124592, -5326.681291, 1000]
    - [non_expert_policy_rollouts, 2257.219707, -5627.439404, 1000]
    - [non_expert_policy_rollouts, 2162.927422, -5849.288449, 1000]
    - [non_expert_policy_rollouts, 2493.436446, -5082.834559, 1000]
    - [non_expert_policy_rollouts, 2439.904089, -5447.503212, 1000]
    - [non_expert_policy_rollouts, 2346.71562, -5460.495183, 1000]
    - [non_expert_policy_rollouts, 2524.365043, -5176.060146, 1000]
    - [non_expert_policy_rollouts, 2300.059187, -5507.668912, 1000]
    - [non_expert_policy_rollouts, 2361.521203, -5315.050782, 1000]
    - [non_expert_policy_rollouts, 2215.7994, -5721.202853, 1000]
    - [non_expert_policy_rollouts, 2430.059884, -5202.524733, 1000]
    - [non_expert_policy_rollouts, 2502.801995, -5103.09687, 1000]
    - [non_expert_policy_rollouts, 2230.398827, -5510.286586, 1000]
    - [learner_rollouts, 2785.895944, -2185.570631, 1000]
    - [learner_rollouts, 2801.718861, -2158.573589, 1000]
    - [learner_rollouts, 2742.640798, -2370.556445, 1000]
    - [learner_rollouts, 2620.258178, -2413.198964, 1000]
    - [learner_rollouts, 2580.692496, -2397.338729, 1000]
    - [learner_rollouts, 2687.244622, -2377.749785, 1000]
    - [learner_rollouts, 2714.400462, -2438.255281, 1000]
    - [learner_rollouts, 2877.789615, -2171.078279, 1000]
    - [learner_rollouts, 2758.363728, -2415.127016, 1000]
    - [learner_rollouts, 2669.107283, -2416.9178, 1000]
    - [learner_rollouts, 2596.254201, -2613.91925, 1000]
    - [learner_rollouts, 2689.831365, -2380.388274, 1000]
    - [learner_rollouts, 2469.37474, -2786.36027, 1000]
    - [learner_rollouts, 2570.490209, -2519.158078, 1000]
    - [learner_rollouts, 2929.291701, -2047.937821, 1000]
    - [learner_rollouts, 2686.559277, -2498.68663, 1000]
    - [learner_rollouts, 2726.680524, -2288.158557, 1000]
    - [learner_rollouts, 2860.708962, -2046.039918, 1000]
    - [learner_rollouts, 2851.244715, -2183.656313, 1000]
    - [learner_rollouts, 2881.40078, -2306.210892, 1000]
    - [learner_rollouts, 2726.768526, -2286.013207, 1000]
    - [learner_rollouts, 2894.40692, -2320.228783, 1000]
    - [learner_rollouts, 2820.507276, -2123.287725, 1000]
    - [learner_rollouts, 2648.126041, -2417.577217, 1000]
    - [learner_rollouts, 2552.004842, -2622.54359, 1000]
    - [learner_rollouts, 2764.187342, -2313.588448, 1000]
    - [learner_rollouts, 2745.268727, -2338.059567, 1000]
    - [learner_rollouts, 2603.025579, -2589.921944, 1000]
    - [learner_rollouts, 2582.88758, -2596.456636, 1000]
    - [learner_rollouts, 2754.573592, -2305.328885, 1000]
    - [learner_rollouts, 3012.831089, -1978.615644, 1000]
    - [learner_rollouts, 2788.302174, -2285.393454, 1000]
    - [learner_rollouts, 2554.132507, -2504.232599, 1000]
    - [learner_rollouts, 2508.650761, -2659.084927, 1000]
    - [learner_rollouts, 2769.453101, -2347.839647, 1000]
    - [learner_rollouts, 2679.988077, -2389.125949, 1000]
    - [learner_rollouts, 2526.247734, -2669.82894, 1000]
    - [learner_rollouts, 2676.235129, -2380.461106, 1000]
    - [learner_rollouts, 2548.94249, -2466.200316, 1000]
    - [learner_rollouts, 2555.297823, -2741.646828, 1000]
    - [learner_rollouts, 2443.305199, -2987.175271, 1000]
    - [learner_rollouts, 2558.006968, -2734.876586, 1000]
    - [learner_rollouts, 2772.622921, -2365.707661, 1000]
    - [learner_rollouts, 2908.660043, -2188.691347, 1000]
    - [learner_rollouts, 2924.6829, -2203.890402, 1000]
    - [learner_rollouts, 2592.530733, -2770.386765, 1000]
    - [learner_rollouts, 2803.168865, -2155.284527, 1000]
    - [learner_rollouts, 2587.132766, -2741.041734, 1000]
    - [learner_rollouts, 2828.086491, -2409.389298, 1000]
    - [learner_rollouts, 2677.654987, -2263.304184, 1000]
wasserstein:
  w1: 5.110168996
  w2: 5.303367605
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.834246152
