# treward evaluate --reward runs/ant_airl_both_s0/discriminator.bin --policy runs/ant_airl_both_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 27-64-64-1, recovered reward g(s), 12034 parameters
reward_parameters: 12034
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
  policy_file: runs/ant_airl_both_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 716.3889302
    return_std: 1203.786601
    mean_x_velocity: 1.5797035
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 716.3889302
        return_std: 1203.786601
        mean_x_velocity: 1.5797035
        mean_length: 1000
        returns: [-74.96354626, 197.9310927, -761.2704694, 1734.622365, 2485.625209]
        x_velocities: [0.9005568914, 1.13556514, 0.1106734425, 2.50085021, 3.250871816]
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
return_ratio: 0.1754725175
correlation:
  pearson: 0.7823289242
  pearson_without_learner: 0.6194667767
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 727.170933, 1000]
    - [expert_policy_rollouts, 4069.085201, 469.8959225, 1000]
    - [expert_policy_rollouts, 4466.268593, 670.3382304, 1000]
    - [expert_policy_rollouts, 4616.9704, 802.0521566, 1000]
    - [expert_policy_rollouts, 4462.268195, 775.5398019, 1000]
    - [expert_policy_rollouts, 4257.440553, 754.2801521, 1000]
    - [expert_policy_rollouts, 4619.037987, 732.5553638, 1000]
    - [expert_policy_rollouts, 4612.49619, 811.88109, 1000]
    - [expert_policy_rollouts, 4530.145487, 780.0958786, 1000]
    - [expert_policy_rollouts, 4289.379547, 492.4394882, 1000]
    - [expert_policy_rollouts, 4484.455314, 744.0816006, 1000]
    - [expert_policy_rollouts, 4718.360772, 774.6177254, 1000]
    - [expert_policy_rollouts, 1652.869029, -2669.121782, 1000]
    - [expert_policy_rollouts, 4364.07619, 683.419972, 1000]
    - [expert_policy_rollouts, 4312.233515, 544.551716, 1000]
    - [expert_policy_rollouts, 4344.440161, 681.3176048, 1000]
    - [expert_policy_rollouts, 4411.372583, 704.768437, 1000]
    - [expert_policy_rollouts, 4643.455105, 710.4988644, 1000]
    - [expert_policy_rollouts, 4459.851667, 599.9696339, 1000]
    - [expert_policy_rollouts, 4601.949527, 753.2257923, 1000]
    - [expert_policy_rollouts, 4441.343103, 696.3695451, 1000]
    - [expert_policy_rollouts, 1277.101644, -3299.746428, 1000]
    - [expert_policy_rollouts, 4156.022265, 582.0027487, 1000]
    - [expert_policy_rollouts, 3389.34695, -206.5392419, 1000]
    - [expert_policy_rollouts, 4432.937146, 745.9016927, 1000]
    - [expert_policy_rollouts, 4652.391334, 793.6399204, 1000]
    - [expert_policy_rollouts, 1010.821529, -345.2443481, 1000]
    - [expert_policy_rollouts, 4433.250959, 611.2007606, 1000]
    - [expert_policy_rollouts, 4094.084297, 492.7973838, 1000]
    - [expert_policy_rollouts, 444.3483421, -1497.401014, 1000]
    - [expert_policy_rollouts, 4540.199873, 794.6241894, 1000]
    - [expert_policy_rollouts, 4416.78171, 727.2333347, 1000]
    - [expert_policy_rollouts, 4461.865316, 767.3693228, 1000]
    - [expert_policy_rollouts, 4540.590248, 707.9996758, 1000]
    - [expert_policy_rollouts, 4449.174856, 598.7692887, 1000]
    - [expert_policy_rollouts, 4448.870466, 681.9651338, 1000]
    - [expert_policy_rollouts, 4274.71491, 630.4459401, 1000]
    - [expert_policy_rollouts, 4430.16955, 752.9191732, 1000]
    - [expert_policy_rollouts, 4200.811188, 545.8991106, 1000]
    - [expert_policy_rollouts, 4451.323994, 755.133948, 1000]
    - [expert_policy_rollouts, 4276.818287, 678.3962075, 1000]
    - [expert_policy_rollouts, 4401.359936, 540.049063, 1000]
    - [expert_policy_rollouts, 4199.009764, 556.6412172, 1000]
    - [expert_policy_rollouts, 4623.23815, 628.8888765, 1000]
    - [expert_policy_rollouts, 4536.825867, 763.170725, 1000]
    - [expert_policy_rollouts, 4462.352222, 745.7963426, 1000]
    - [expert_policy_rollouts, 4524.842645, 590.4640554, 1000]
    - [expert_policy_rollouts, 4264.799302, 625.4598242, 1000]
    - [expert_policy_rollouts, 2949.879662, -487.4629069, 1000]
    - [expert_policy_rollouts, 4414.216822, 768.501147, 1000]
    - [non_expert_demos, 560.291428, -190.4017735, 1000]
    - [non_expert_demos, 851.0480317, -138.3331026, 1000]
    - [non_expert_demos, 295.8808268, -1932.163092, 1000]
    - [non_expert_demos, 841.5335258, 10.03632039, 1000]
    - [non_expert_demos, 851.8970256, 334.849409, 1000]
    - [non_expert_demos, 852.7809493, -51.06547099, 1000]
    - [non_expert_demos, 451.744037, -1631.847482, 1000]
    - [non_expert_demos, 824.6002671, 289.5907383, 1000]
    - [non_expert_demos, 842.6573053, -155.3044088, 1000]
    - [non_expert_demos, 825.3701471, 402.7058809, 1000]
    - [non_expert_demos, 839.8825528, 392.4322048, 1000]
    - [non_expert_demos, 813.6113791, 395.8063105, 1000]
    - [non_expert_demos, 829.7060302, 385.7312403, 1000]
    - [non_expert_demos, 846.6551972, -84.20536962, 1000]
    - [non_expert_demos, 817.6618984, 238.7740848, 1000]
    - [non_expert_demos, 845.9031692, 384.867222, 1000]
    - [non_expert_demos, 845.2692949, 36.04037332, 1000]
    - [non_expert_demos, 821.2874739, -291.6768284, 1000]
    - [non_expert_demos, 829.1927565, 338.9385464, 1000]
    - [non_expert_demos, 845.245289, 19.16837092, 1000]
    - [learner_rollouts, 2081.318153, 379.3963413, 1000]
    - [learner_rollouts, 2154.071666, 360.4185841, 1000]
    - [learner_rollouts, 2148.348736, 340.0733261, 1000]
    - [learner_rollouts, 1975.579719, 260.8558986, 1000]
    - [learner_rollouts, -1887.489473, -1516.820983, 1000]
    - [learner_rollouts, -185.1673809, -1376.51812, 1000]
    - [learner_rollouts, 2386.560972, 455.7601707, 1000]
    - [learner_rollouts, -1861.852812, -1592.25513, 1000]
    - [learner_rollouts, 2126.01662, 326.4388271, 1000]
    - [learner_rollouts, 309.8698042, -1177.951918, 1000]
    - [learner_rollouts, 598.5076962, -1075.327142, 1000]
    - [learner_rollouts, 301.8240316, -1031.579457, 1000]
    - [learner_rollouts, 2461.827986, 514.658149, 1000]
    - [learner_rollouts, 2067.290534, 352.9691423, 1000]
    - [learner_rollouts, 1638.719804, -22.83057407, 1000]
    - [learner_rollouts, 1054.73672, -607.6864764, 1000]
    - [learner_rollouts, -429.3120458, -1523.739585, 1000]
    - [learner_rollouts, 835.5273288, -431.21855, 1000]
    - [learner_rollouts, 2296.320084, 413.2480795, 1000]
    - [learner_rollouts, 231.3487542, -483.0156997, 1000]
    - [learner_rollouts, 1872.138209, 222.4494434, 1000]
    - [learner_rollouts, 2179.812016, 426.3407784, 1000]
    - [learner_rollouts, 1941.779405, 233.2494392, 1000]
    - [learner_rollouts, -955.3446148, -1523.670726, 1000]
    - [learner_rollouts, -718.371064, -1947.734808, 1000]
    - [learner_rollouts, 1845.200531, 177.8687679, 1000]
    - [learner_rollouts, -297.4133711, -1844.784976, 1000]
    - [learner_rollouts, -228.8368265, -1725.724805, 1000]
    - [learner_rollouts, 1288.285744, -361.7714994, 1000]
    - [learner_rollouts, -307.2744375, -2317.019447, 1000]
    - [learner_rollouts, 2116.949336, 366.4999395, 1000]
    - [learner_rollouts, -875.9220549, -2148.90187, 1000]
    - [learner_rollouts, 1867.37844, 168.0963401, 1000]
    - [learner_rollouts, -595.8201502, -1196.315875, 1000]
    - [learner_rollouts, 2188.383843, 350.111921, 1000]
    - [learner_rollouts, 1409.382785, -202.0656606, 1000]
    - [learner_rollouts, -1386.777019, -1301.053386, 1000]
    - [learner_rollouts, 762.2816171, -1054.892672, 1000]
    - [learner_rollouts, 1706.166272, 127.4105683, 1000]
    - [learner_rollouts, -326.1303793, -1475.87931, 1000]
    - [learner_rollouts, 2217.495138, 377.8813076, 1000]
    - [learner_rollouts, 2316.147627, 407.4510094, 1000]
    - [learner_rollouts, -1912.833759, -5254.690496, 1000]
    - [learner_rollouts, 1878.947768, 58.77964049, 1000]
    - [learner_rollouts, -345.1158272, -2125.356257, 1000]
    - [learner_rollouts, 1704.88517, -36.15191931, 1000]
    - [learner_rollouts, 2235.57909, 424.5836188, 1000]
    - [learner_rollouts, 2022.263099, 277.3643015, 1000]
    - [learner_rollouts, 1375.128499, -201.4806856, 1000]
    - [learner_rollouts, 2217.355724, 387.153211, 1000]
    - [learner_rollouts, 2415.549778, 498.245118, 1000]
    - [learner_rollouts, 2049.293182, 289.2305375, 1000]
    - [learner_rollouts, 2416.856648, 425.5923501, 1000]
    - [learner_rollouts, -841.5094213, -1056.96168, 1000]
    - [learner_rollouts, 2503.898497, 522.6755903, 1000]
    - [learner_rollouts, 1327.811693, -141.3562664, 1000]
    - [learner_rollouts, 2679.962126, 577.8059207, 1000]
    - [learner_rollouts, 1920.456561, 213.9469319, 1000]
    - [learner_rollouts, -925.5646793, -2016.13923, 1000]
    - [learner_rollouts, 2042.695144, 185.3713968, 1000]
    - [learner_rollouts, -858.1342134, -979.5250554, 1000]
    - [learner_rollouts, -894.5021066, -2204.86794, 1000]
    - [learner_rollouts, 2009.087505, 272.0751026, 1000]
    - [learner_rollouts, 2146.13298, 192.1578293, 1000]
    - [learner_rollouts, 34.31421135, 316.4697029, 1000]
    - [learner_rollouts, 2149.21644, 334.6416054, 1000]
    - [learner_rollouts, 1390.017346, -260.3391513, 1000]
    - [learner_rollouts, -1140.778974, -1517.682269, 1000]
    - [learner_rollouts, 1819.617615, -38.85848124, 1000]
    - [learner_rollouts, -1501.086692, -1102.672419, 1000]
    - [learner_rollouts, 2035.831688, 242.2404575, 1000]
    - [learner_rollouts, 1276.962858, -405.5354689, 1000]
    - [learner_rollouts, -601.3106457, -2170.000917, 1000]
    - [learner_rollouts, -616.2338714, -1488.378055, 1000]
    - [learner_rollouts, 1924.984453, 334.9251689, 1000]
    - [learner_rollouts, -618.9742724, -2006.063822, 1000]
    - [learner_rollouts, 860.5417774, -638.5284582, 1000]
    - [learner_rollouts, 1539.255566, 10.25990463, 1000]
    - [learner_rollouts, 1129.622618, -645.3281178, 1000]
    - [learner_rollouts, -536.0150402, -1955.75256, 1000]
wasserstein:
  w1: 10.03272417
  w2: 12.14157662
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 30.42000652
