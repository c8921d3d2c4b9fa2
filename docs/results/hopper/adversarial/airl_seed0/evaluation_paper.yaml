# treward evaluate --reward runs/hopper_airl_s0/discriminator.bin --policy runs/hopper_airl_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 11-64-64-1, recovered reward g(s), 9986 parameters
reward_parameters: 9986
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
  policy_file: runs/hopper_airl_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 43.75414139
    return_std: 5.503058318
    mean_x_velocity: 0.03966975935
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 43.75414139
        return_std: 5.503058318
        mean_x_velocity: 0.03966975935
        mean_length: 1000
        returns: [50.12515222, 45.87556708, 45.32176214, 43.88493715, 33.56328834]
        x_velocities: [0.04603249189, 0.04179224391, 0.04123631938, 0.03980385705, 0.02948388452]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 5
    return_mean: 3382.104647
    return_std: 29.9111895
    mean_x_velocity: 2.383005656
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3382.104647
        return_std: 29.9111895
        mean_x_velocity: 2.383005656
        mean_length: 1000
        returns: [3371.416126, 3369.123878, 3440.26276, 3375.193335, 3354.527137]
        x_velocities: [2.372313484, 2.370037219, 2.441166063, 2.376114797, 2.355396719]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 0.01510701888
correlation:
  pearson: 0.7733824745
  pearson_without_learner: 0.1183694325
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 585.7547257, 1000]
    - [expert_policy_rollouts, 2278.574177, -35082.3898, 1000]
    - [expert_policy_rollouts, 3329.538441, 1191.476396, 1000]
    - [expert_policy_rollouts, 3337.329445, 1011.779591, 1000]
    - [expert_policy_rollouts, 3093.901403, -10136.22019, 1000]
    - [expert_policy_rollouts, 2153.162503, -41214.72419, 1000]
    - [expert_policy_rollouts, 2282.471357, -39233.94639, 1000]
    - [expert_policy_rollouts, 3341.770482, 475.9796014, 1000]
    - [expert_policy_rollouts, 3326.727627, 1099.636991, 1000]
    - [expert_policy_rollouts, 3355.139139, 580.1463459, 1000]
    - [expert_policy_rollouts, 1960.100934, -38677.77161, 1000]
    - [expert_policy_rollouts, 2185.099435, -40384.75556, 1000]
    - [expert_policy_rollouts, 1164.691329, -67936.1712, 1000]
    - [expert_policy_rollouts, 2442.455381, -31224.95784, 1000]
    - [expert_policy_rollouts, 2221.794183, -38948.79205, 1000]
    - [expert_policy_rollouts, 3195.925888, -14005.20879, 1000]
    - [expert_policy_rollouts, 1628.532155, -44569.93651, 1000]
    - [expert_policy_rollouts, 1652.902303, -57136.74245, 1000]
    - [expert_policy_rollouts, 3424.772644, 1633.816855, 1000]
    - [expert_policy_rollouts, 2252.969267, -33518.93975, 1000]
    - [expert_policy_rollouts, 2760.611227, -26517.02357, 1000]
    - [expert_policy_rollouts, 2745.665769, -25634.57264, 1000]
    - [expert_policy_rollouts, 3339.678877, 1111.449483, 1000]
    - [expert_policy_rollouts, 3360.12172, -7463.930293, 1000]
    - [expert_policy_rollouts, 3311.968012, -175.1683395, 1000]
    - [expert_policy_rollouts, 3385.48181, 1232.334577, 1000]
    - [expert_policy_rollouts, 3359.814318, 826.6633507, 1000]
    - [expert_policy_rollouts, 3353.994761, -9387.494424, 1000]
    - [expert_policy_rollouts, 3354.721754, 716.5601899, 1000]
    - [expert_policy_rollouts, 1970.421182, -39941.19193, 1000]
    - [expert_policy_rollouts, 1930.886887, -46165.40519, 1000]
    - [expert_policy_rollouts, 3358.551798, 971.6577249, 1000]
    - [expert_policy_rollouts, 3353.835719, 357.3297026, 1000]
    - [expert_policy_rollouts, 3224.602785, -7092.769393, 1000]
    - [expert_policy_rollouts, 3300.719281, -7458.636341, 1000]
    - [expert_policy_rollouts, 3464.449671, 272.3752131, 1000]
    - [expert_policy_rollouts, 2813.686007, -23186.19248, 1000]
    - [expert_policy_rollouts, 3357.226103, 574.9135115, 1000]
    - [expert_policy_rollouts, 3359.154847, 1229.761823, 1000]
    - [expert_policy_rollouts, 3380.636509, 565.684393, 1000]
    - [expert_policy_rollouts, 2060.282849, -42780.15681, 1000]
    - [expert_policy_rollouts, 2859.716902, -21677.68547, 1000]
    - [expert_policy_rollouts, 2478.485975, -32929.82485, 1000]
    - [expert_policy_rollouts, 1892.086776, -41900.01008, 1000]
    - [expert_policy_rollouts, 2862.075432, -26324.01685, 1000]
    - [expert_policy_rollouts, 3367.811842, 992.9018802, 1000]
    - [expert_policy_rollouts, 1280.36026, -59499.9042, 1000]
    - [expert_policy_rollouts, 3336.548365, 811.567278, 1000]
    - [expert_policy_rollouts, 2993.684184, -18580.29206, 1000]
    - [expert_policy_rollouts, 3318.432884, 1205.201886, 1000]
    - [non_expert_demos, 356.8176428, -4448.602758, 138]
    - [non_expert_demos, 524.5630916, -5582.468966, 175]
    - [non_expert_demos, 539.4126617, -5030.544112, 177]
    - [non_expert_demos, 16.02808935, -1526.496557, 23]
    - [non_expert_demos, 48.0373694, -4723.261788, 69]
    - [non_expert_demos, 548.4131757, -5084.739114, 178]
    - [non_expert_demos, 549.3959249, -5855.457219, 181]
    - [non_expert_demos, 624.7874542, -5739.104928, 207]
    - [non_expert_demos, 549.0829718, -5438.918097, 179]
    - [non_expert_demos, 552.783422, -5044.751912, 178]
    - [non_expert_demos, 19.10565975, -1466.646713, 24]
    - [non_expert_demos, 39.56042605, -4088.784732, 55]
    - [non_expert_demos, 557.0191899, -5495.034834, 180]
    - [non_expert_demos, 558.5926988, -5340.5111, 180]
    - [non_expert_demos, 502.0277962, -5444.39531, 167]
    - [non_expert_demos, 573.8676708, -5806.721368, 184]
    - [non_expert_demos, 349.484184, -5391.379429, 137]
    - [non_expert_demos, 358.5263713, -4817.861811, 140]
    - [non_expert_demos, 542.6291692, -5793.430898, 177]
    - [non_expert_demos, 553.5837508, -5484.815733, 178]
    - [learner_rollouts, 47.62049266, -111615.1886, 1000]
    - [learner_rollouts, 45.25337033, -111695.0491, 1000]
    - [learner_rollouts, 40.96306794, -111686.358, 1000]
    - [learner_rollouts, 71.97319202, -110753.2014, 1000]
    - [learner_rollouts, 51.63006742, -111602.2742, 1000]
    - [learner_rollouts, 65.90036891, -110696.3097, 1000]
    - [learner_rollouts, 40.97535148, -111705.677, 1000]
    - [learner_rollouts, 44.83732939, -111554.0739, 1000]
    - [learner_rollouts, 43.83371073, -111699.4908, 1000]
    - [learner_rollouts, 39.68945442, -111488.1494, 1000]
    - [learner_rollouts, 49.93753362, -111539.4238, 1000]
    - [learner_rollouts, 37.15816676, -111538.7154, 1000]
    - [learner_rollouts, 44.24628976, -111750.4584, 1000]
    - [learner_rollouts, 40.21853345, -111445.8515, 1000]
    - [learner_rollouts, 50.41662498, -111531.9486, 1000]
    - [learner_rollouts, 46.89023807, -111640.9398, 1000]
    - [learner_rollouts, 44.69326865, -111537.3722, 1000]
    - [learner_rollouts, 51.6816783, -111468.9705, 1000]
    - [learner_rollouts, 45.40553405, -111715.67, 1000]
    - [learner_rollouts, 50.60151317, -111511.1712, 1000]
    - [learner_rollouts, 46.95585447, -111752.4485, 1000]
    - [learner_rollouts, 40.53139816, -111767.6124, 1000]
    - [learner_rollouts, 47.92397317, -111641.2775, 1000]
    - [learner_rollouts, 30.17972635, -111181.0959, 1000]
    - [learner_rollouts, 48.39873709, -111728.8349, 1000]
    - [learner_rollouts, 46.16235638, -111594.4894, 1000]
    - [learner_rollouts, 47.05657548, -111467.8983, 1000]
    - [learner_rollouts, 47.23824277, -111653.101, 1000]
    - [learner_rollouts, 45.67729118, -111599.6831, 1000]
    - [learner_rollouts, 26.32408812, -111134.0404, 1000]
    - [learner_rollouts, 33.78449908, -111440.5183, 1000]
    - [learner_rollouts, 46.26449412, -111893.2321, 1000]
    - [learner_rollouts, 36.93218138, -111662.0267, 1000]
    - [learner_rollouts, 44.90340315, -111591.3714, 1000]
    - [learner_rollouts, 52.84809277, -111538.1058, 1000]
    - [learner_rollouts, 46.85744333, -111618.1542, 1000]
    - [learner_rollouts, 55.40939431, -111073.4218, 1000]
    - [learner_rollouts, 56.35452837, -110973.0057, 1000]
    - [learner_rollouts, 53.36224309, -111392.7261, 1000]
    - [learner_rollouts, 25.96109512, -111368.8529, 1000]
    - [learner_rollouts, 31.9456212, -111354.0688, 1000]
    - [learner_rollouts, 49.5589444, -111654.3537, 1000]
    - [learner_rollouts, 51.7662513, -111519.9106, 1000]
    - [learner_rollouts, 27.17299819, -111206.3994, 1000]
    - [learner_rollouts, 30.39478275, -111273.1264, 1000]
    - [learner_rollouts, 51.63639852, -111557.483, 1000]
    - [learner_rollouts, 81.16176129, -110413.2623, 1000]
    - [learner_rollouts, 38.15760253, -111567.9796, 1000]
    - [learner_rollouts, 41.59492949, -111524.456, 1000]
    - [learner_rollouts, 45.53890771, -111705.0774, 1000]
    - [learner_rollouts, 44.66806141, -111785.2749, 1000]
    - [learner_rollouts, 48.47886321, -111648.8298, 1000]
    - [learner_rollouts, 52.7415655, -111550.9144, 1000]
    - [learner_rollouts, 47.72222394, -111520.4859, 1000]
    - [learner_rollouts, 52.49693974, -111627.2935, 1000]
    - [learner_rollouts, 38.56734318, -111503.4935, 1000]
    - [learner_rollouts, 46.12853349, -111729.9734, 1000]
    - [learner_rollouts, 46.98220696, -111645.4938, 1000]
    - [learner_rollouts, 43.52413665, -111251.1401, 1000]
    - [learner_rollouts, 47.93881414, -111612.3196, 1000]
    - [learner_rollouts, 50.90178485, -111549.5137, 1000]
    - [learner_rollouts, 44.67524809, -111693.7064, 1000]
    - [learner_rollouts, 146.374686, -98010.95663, 1000]
    - [learner_rollouts, 46.29137872, -111681.4723, 1000]
    - [learner_rollouts, 33.16296907, -111870.8423, 1000]
    - [learner_rollouts, 48.00776691, -111642.9296, 1000]
    - [learner_rollouts, 40.63179878, -111403.4847, 1000]
    - [learner_rollouts, 41.60350975, -111128.3672, 1000]
    - [learner_rollouts, 27.06620807, -111313.1128, 1000]
    - [learner_rollouts, 37.27638894, -111802.4269, 1000]
    - [learner_rollouts, 43.55137739, -111576.7799, 1000]
    - [learner_rollouts, 41.81621751, -111587.6115, 1000]
    - [learner_rollouts, 49.31005027, -111567.2593, 1000]
    - [learner_rollouts, 27.254309, -111279.2602, 1000]
    - [learner_rollouts, 45.57875701, -111699.4207, 1000]
    - [learner_rollouts, 25.63566425, -112843.0052, 1000]
    - [learner_rollouts, 47.71552391, -111543.8587, 1000]
    - [learner_rollouts, 653.7688956, -88101.53031, 1000]
    - [learner_rollouts, 31.32876434, -111948.2958, 1000]
    - [learner_rollouts, 47.63195327, -111653.2551, 1000]
wasserstein:
  w1: 59.50839799
  w2: 59.85911496
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.8004963
