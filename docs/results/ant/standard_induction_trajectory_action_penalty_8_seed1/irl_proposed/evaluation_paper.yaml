# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.556*ankle_3_vel + 0.6309*ankle_4_vel - 263.7*ankle_3_vel^2 + 102.6*ankle_3_vel*ankle_4_vel - 84.35*ankle_3_vel^2*ankle_4_vel - 15.56*ankle_1 + 0.07548*torso_vz + 0.3531*torso_wx + 0.4688*ankle_1*torso_vz - 13.67*ankle_1*torso_wx + 73.3*torso_vz*torso_wx + 113.7*ankle_1*torso_vz*torso_wx + 39.94*torso_z - 0.01174*torso_z*torso_vz + 0.9939*torso_z*torso_wx + 150*torso_z*torso_vz*torso_wx - 1.756*hip_2 + 148*torso_vx - 10.04*hip_2*torso_vx - 12.28*torso_z*ankle_4_vel + 2.236*torso_qw*hip_4*ankle_4 - 13.8*torso_qw*hip_2*ankle_4 + 23.44*torso_qz*ankle_2_vel*ankle_3_vel + 224.6*torso_qz*ankle_2_vel^2 - 7.72*hip_2*ankle_4*ankle_2_vel - 9.49*hip_2*ankle_3*ankle_2_vel + 78.18*ankle_2_vel^3 - 50.84*ankle_1_vel*ankle_2_vel^2
reward_parameters: 28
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 1871.67709
    return_std: 678.8638811
    mean_x_velocity: 1.295551039
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1871.67709
        return_std: 678.8638811
        mean_x_velocity: 1.295551039
        mean_length: 1000
        returns: [2302.133489, 618.6052618, 2386.085369, 1681.769456, 2369.791877]
        x_velocities: [1.731381603, 0.1593621812, 1.79288728, 0.9950648518, 1.799059277]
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
return_ratio: 0.4584491428
learned_return_gap: 36331.9771
correlation:
  pearson: 0.9858221464
  pearson_without_learner: 0.9953892604
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 70480.11689, 1000]
    - [expert_policy_rollouts, 4069.085201, 63182.21319, 1000]
    - [expert_policy_rollouts, 4466.268593, 67541.04552, 1000]
    - [expert_policy_rollouts, 4616.9704, 70762.9342, 1000]
    - [expert_policy_rollouts, 4462.268195, 67389.12748, 1000]
    - [expert_policy_rollouts, 4257.440553, 65599.63751, 1000]
    - [expert_policy_rollouts, 4619.037987, 70120.8305, 1000]
    - [expert_policy_rollouts, 4612.49619, 69994.60662, 1000]
    - [expert_policy_rollouts, 4530.145487, 69017.56317, 1000]
    - [expert_policy_rollouts, 4289.379547, 65786.08429, 1000]
    - [expert_policy_rollouts, 4484.455314, 68388.19347, 1000]
    - [expert_policy_rollouts, 4718.360772, 71227.54452, 1000]
    - [expert_policy_rollouts, 1652.869029, 21007.2804, 1000]
    - [expert_policy_rollouts, 4364.07619, 66922.0826, 1000]
    - [expert_policy_rollouts, 4312.233515, 66825.99529, 1000]
    - [expert_policy_rollouts, 4344.440161, 66563.85518, 1000]
    - [expert_policy_rollouts, 4411.372583, 67698.97271, 1000]
    - [expert_policy_rollouts, 4643.455105, 70321.15824, 1000]
    - [expert_policy_rollouts, 4459.851667, 68172.36435, 1000]
    - [expert_policy_rollouts, 4601.949527, 68956.18401, 1000]
    - [expert_policy_rollouts, 4441.343103, 66877.44124, 1000]
    - [expert_policy_rollouts, 1277.101644, 13147.39103, 1000]
    - [expert_policy_rollouts, 4156.022265, 64494.04245, 1000]
    - [expert_policy_rollouts, 3389.34695, 48559.94982, 1000]
    - [expert_policy_rollouts, 4432.937146, 67851.2823, 1000]
    - [expert_policy_rollouts, 4652.391334, 69999.12118, 1000]
    - [expert_policy_rollouts, 1010.821529, 9725.428242, 1000]
    - [expert_policy_rollouts, 4433.250959, 67444.66054, 1000]
    - [expert_policy_rollouts, 4094.084297, 63224.22118, 1000]
    - [expert_policy_rollouts, 444.3483421, 14988.89482, 1000]
    - [expert_policy_rollouts, 4540.199873, 69068.45867, 1000]
    - [expert_policy_rollouts, 4416.78171, 66941.41761, 1000]
    - [expert_policy_rollouts, 4461.865316, 68207.86151, 1000]
    - [expert_policy_rollouts, 4540.590248, 68773.58893, 1000]
    - [expert_policy_rollouts, 4449.174856, 68508.13564, 1000]
    - [expert_policy_rollouts, 4448.870466, 67875.00006, 1000]
    - [expert_policy_rollouts, 4274.71491, 65627.02538, 1000]
    - [expert_policy_rollouts, 4430.16955, 67675.51196, 1000]
    - [expert_policy_rollouts, 4200.811188, 64585.987, 1000]
    - [expert_policy_rollouts, 4451.323994, 68089.76959, 1000]
    - [expert_policy_rollouts, 4276.818287, 66073.53545, 1000]
    - [expert_policy_rollouts, 4401.359936, 67086.23053, 1000]
    - [expert_policy_rollouts, 4199.009764, 64930.14994, 1000]
    - [expert_policy_rollouts, 4623.23815, 69950.24657, 1000]
    - [expert_policy_rollouts, 4536.825867, 68899.60511, 1000]
    - [expert_policy_rollouts, 4462.352222, 67842.32956, 1000]
    - [expert_policy_rollouts, 4524.842645, 68210.41546, 1000]
    - [expert_policy_rollouts, 4264.799302, 64914.16355, 1000]
    - [expert_policy_rollouts, 2949.879662, 41686.11874, 1000]
    - [expert_policy_rollouts, 4414.216822, 67549.34436, 1000]
    - [non_expert_demos, 560.291428, 3347.910536, 1000]
    - [non_expert_demos, 851.0480317, 2398.058028, 1000]
    - [non_expert_demos, 295.8808268, 5118.832899, 1000]
    - [non_expert_demos, 841.5335258, 2353.938568, 1000]
    - [non_expert_demos, 851.8970256, 2535.044504, 1000]
    - [non_expert_demos, 852.7809493, 2433.20526, 1000]
    - [non_expert_demos, 451.744037, 4698.511036, 1000]
    - [non_expert_demos, 824.6002671, 2841.005344, 1000]
    - [non_expert_demos, 842.6573053, 2558.088735, 1000]
    - [non_expert_demos, 825.3701471, 2636.427031, 1000]
    - [non_expert_demos, 839.8825528, 2703.029477, 1000]
    - [non_expert_demos, 813.6113791, 2557.381071, 1000]
    - [non_expert_demos, 829.7060302, 2473.022909, 1000]
    - [non_expert_demos, 846.6551972, 2334.232164, 1000]
    - [non_expert_demos, 817.6618984, 2648.639905, 1000]
    - [non_expert_demos, 845.9031692, 2708.581506, 1000]
    - [non_expert_demos, 845.2692949, 2243.42123, 1000]
    - [non_expert_demos, 821.2874739, 2325.425113, 1000]
    - [non_expert_demos, 829.1927565, 2399.077496, 1000]
    - [non_expert_demos, 845.245289, 2390.083739, 1000]
    - [learner_rollouts, 1990.719365, 27808.32894, 1000]
    - [learner_rollouts, 1942.744878, 27101.91899, 1000]
    - [learner_rollouts, 2359.686288, 34435.33382, 1000]
    - [learner_rollouts, 2166.253054, 32180.1302, 1000]
    - [learner_rollouts, 2358.329935, 34123.48182, 1000]
    - [learner_rollouts, 2327.699267, 33934.76428, 1000]
    - [learner_rollouts, 2228.985338, 33090.31925, 1000]
    - [learner_rollouts, 2382.297596, 35018.78339, 1000]
    - [learner_rollouts, 2238.037531, 33691.19868, 1000]
    - [learner_rollouts, 813.0317317, 16556.32596, 1000]
    - [learner_rollouts, 2339.079508, 34464.62831, 1000]
    - [learner_rollouts, 2024.290308, 29731.81211, 1000]
    - [learner_rollouts, 952.9344504, 19627.72565, 1000]
    - [learner_rollouts, 2455.133621, 36272.56353, 1000]
    - [learner_rollouts, 1284.226958, 13753.93347, 1000]
    - [learner_rollouts, 1048.32959, 14410.3613, 1000]
    - [learner_rollouts, 1655.433671, 21554.25195, 1000]
    - [learner_rollouts, 1380.528826, 17416.96074, 1000]
    - [learner_rollouts, 759.9292734, 4597.462117, 1000]
    - [learner_rollouts, 2390.703501, 35066.51678, 1000]
    - [learner_rollouts, 1160.419697, 11345.86018, 1000]
    - [learner_rollouts, 2303.396605, 33816.39518, 1000]
    - [learner_rollouts, 1657.330788, 22576.50828, 1000]
    - [learner_rollouts, 1552.738626, 20186.47256, 1000]
    - [learner_rollouts, 61.56716821, 10553.31086, 1000]
    - [learner_rollouts, 2181.220253, 32277.56308, 1000]
    - [learner_rollouts, 2464.565445, 36334.13393, 1000]
    - [learner_rollouts, 2288.938608, 33833.2537, 1000]
    - [learner_rollouts, -194.8490473, 4357.172482, 1000]
    - [learner_rollouts, 2314.629232, 34520.82079, 1000]
    - [learner_rollouts, 1256.978734, 20688.72937, 1000]
    - [learner_rollouts, 2489.965239, 36380.79369, 1000]
    - [learner_rollouts, 2328.198553, 34180.84633, 1000]
    - [learner_rollouts, 2404.451451, 35044.80131, 1000]
    - [learner_rollouts, 2534.556307, 36244.98688, 1000]
    - [learner_rollouts, 2381.779886, 35041.85068, 1000]
    - [learner_rollouts, 2295.693374, 34227.01391, 1000]
    - [learner_rollouts, 2427.425694, 35816.35118, 1000]
    - [learner_rollouts, 2411.996842, 35223.14579, 1000]
    - [learner_rollouts, 2267.828692, 33924.7058, 1000]
    - [learner_rollouts, 2461.227676, 35851.3971, 1000]
    - [learner_rollouts, 1732.974874, 24783.84494, 1000]
    - [learner_rollouts, 638.860729, 4584.647728, 1000]
    - [learner_rollouts, 1589.810909, 19949.93691, 1000]
    - [learner_rollouts, 2402.941154, 35282.41393, 1000]
    - [learner_rollouts, 2347.585873, 34471.50883, 1000]
    - [learner_rollouts, 2438.517419, 35627.39576, 1000]
    - [learner_rollouts, 2398.958619, 35044.17494, 1000]
    - [learner_rollouts, 1608.049335, 23809.39486, 1000]
    - [learner_rollouts, 2332.967191, 33929.2382, 1000]
    - [learner_rollouts, 99.6366632, 13164.27845, 1000]
    - [learner_rollouts, 632.0211016, 4755.392821, 1000]
    - [learner_rollouts, 817.3390645, 4728.749532, 1000]
    - [learner_rollouts, 2077.304739, 31807.51818, 1000]
    - [learner_rollouts, 2186.325558, 32719.97147, 1000]
    - [learner_rollouts, 626.8346817, 13546.26023, 1000]
    - [learner_rollouts, 2139.271726, 30988.47902, 1000]
    - [learner_rollouts, 1094.623664, 13218.43418, 1000]
    - [learner_rollouts, 494.9581451, 17735.9273, 1000]
    - [learner_rollouts, 2003.846114, 28529.46848, 1000]
    - [learner_rollouts, 2217.635023, 32734.47055, 1000]
    - [learner_rollouts, 2266.974712, 33973.90125, 1000]
    - [learner_rollouts, 2401.395495, 35018.33773, 1000]
    - [learner_rollouts, 2282.763396, 34230.5255, 1000]
    - [learner_rollouts, 1775.217952, 25090.47982, 1000]
    - [learner_rollouts, 2318.999864, 34116.99856, 1000]
    - [learner_rollouts, 783.1340022, 16447.67391, 1000]
    - [learner_rollouts, 2310.765013, 34219.51586, 1000]
    - [learner_rollouts, 2366.073586, 34936.61454, 1000]
    - [learner_rollouts, -141.6587665, 5614.437794, 1000]
    - [learner_rollouts, 2324.989397, 33860.83818, 1000]
    - [learner_rollouts, 942.671137, 6746.181993, 1000]
    - [learner_rollouts, 2320.902749, 33281.35352, 1000]
    - [learner_rollouts, 2246.859939, 33539.09794, 1000]
    - [learner_rollouts, 2370.038789, 35371.84, 1000]
    - [learner_rollouts, 1197.010516, 18483.2886, 1000]
    - [learner_rollouts, 2258.465316, 34089.88711, 1000]
    - [learner_rollouts, 1172.651225, 11763.42685, 1000]
    - [learner_rollouts, 2294.558489, 33531.89566, 1000]
    - [learner_rollouts, 2353.557157, 34809.17115, 1000]
wasserstein:
  w1: 1.104677552
  w2: 1.165841423
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 46.00285779
