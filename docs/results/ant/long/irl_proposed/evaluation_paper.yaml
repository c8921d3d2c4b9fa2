# treward evaluate --reward runs/ant_long_s0/reward.yaml --policy runs/ant_long_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -8.424*ankle_3_vel + 1.1*ankle_4_vel - 297.6*ankle_3_vel^2 + 197.1*ankle_3_vel*ankle_4_vel - 18.2*ankle_3_vel^2*ankle_4_vel - 30.87*ankle_1 + 0.1344*torso_vz - 0.6416*torso_wx + 3.186*ankle_1*torso_vz - 26.81*ankle_1*torso_wx + 153.2*torso_vz*torso_wx + 304.1*ankle_1*torso_vz*torso_wx + 64.26*torso_z + 0.08326*torso_z*torso_vz - 0.8698*torso_z*torso_wx + 362.9*torso_z*torso_vz*torso_wx - 4.245*hip_2 + 251.6*torso_vx - 17.21*hip_2*torso_vx - 20.27*torso_z*ankle_4_vel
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
  policy_file: runs/ant_long_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 39.70858905
    return_std: 38.4617137
    mean_x_velocity: 1.335115655
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 39.70858905
        return_std: 38.4617137
        mean_x_velocity: 1.335115655
        mean_length: 1000
        returns: [-8.83358136, 51.82616565, 32.09573346, 105.6917032, 17.76292423]
        x_velocities: [1.317705276, 1.331118513, 1.331636364, 1.389519283, 1.305598841]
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
return_ratio: 0.009726233604
correlation:
  pearson: 0.8573377621
  pearson_without_learner: 0.9964358723
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 118113.3964, 1000]
    - [expert_policy_rollouts, 4069.085201, 105607.8684, 1000]
    - [expert_policy_rollouts, 4466.268593, 112705.9584, 1000]
    - [expert_policy_rollouts, 4616.9704, 118713.6486, 1000]
    - [expert_policy_rollouts, 4462.268195, 112520.9171, 1000]
    - [expert_policy_rollouts, 4257.440553, 109840.985, 1000]
    - [expert_policy_rollouts, 4619.037987, 117659.9483, 1000]
    - [expert_policy_rollouts, 4612.49619, 117336.1023, 1000]
    - [expert_policy_rollouts, 4530.145487, 115695.7495, 1000]
    - [expert_policy_rollouts, 4289.379547, 110058.6994, 1000]
    - [expert_policy_rollouts, 4484.455314, 114320.5539, 1000]
    - [expert_policy_rollouts, 4718.360772, 119239.0902, 1000]
    - [expert_policy_rollouts, 1652.869029, 33808.08789, 1000]
    - [expert_policy_rollouts, 4364.07619, 112251.9869, 1000]
    - [expert_policy_rollouts, 4312.233515, 111969.6299, 1000]
    - [expert_policy_rollouts, 4344.440161, 111200.1125, 1000]
    - [expert_policy_rollouts, 4411.372583, 113370.4674, 1000]
    - [expert_policy_rollouts, 4643.455105, 117609.4758, 1000]
    - [expert_policy_rollouts, 4459.851667, 113965.0688, 1000]
    - [expert_policy_rollouts, 4601.949527, 115191.2008, 1000]
    - [expert_policy_rollouts, 4441.343103, 111529.1339, 1000]
    - [expert_policy_rollouts, 1277.101644, 20238.75615, 1000]
    - [expert_policy_rollouts, 4156.022265, 107795.376, 1000]
    - [expert_policy_rollouts, 3389.34695, 80407.59136, 1000]
    - [expert_policy_rollouts, 4432.937146, 113493.0663, 1000]
    - [expert_policy_rollouts, 4652.391334, 117147.8696, 1000]
    - [expert_policy_rollouts, 1010.821529, 14035.03639, 1000]
    - [expert_policy_rollouts, 4433.250959, 112697.8985, 1000]
    - [expert_policy_rollouts, 4094.084297, 105503.8972, 1000]
    - [expert_policy_rollouts, 444.3483421, 23068.70943, 1000]
    - [expert_policy_rollouts, 4540.199873, 115722.9566, 1000]
    - [expert_policy_rollouts, 4416.78171, 111727.3269, 1000]
    - [expert_policy_rollouts, 4461.865316, 114080.8055, 1000]
    - [expert_policy_rollouts, 4540.590248, 115146.3224, 1000]
    - [expert_policy_rollouts, 4449.174856, 114688.7231, 1000]
    - [expert_policy_rollouts, 4448.870466, 113631.1948, 1000]
    - [expert_policy_rollouts, 4274.71491, 109706.3571, 1000]
    - [expert_policy_rollouts, 4430.16955, 113252.8895, 1000]
    - [expert_policy_rollouts, 4200.811188, 107760.7985, 1000]
    - [expert_policy_rollouts, 4451.323994, 113963.1411, 1000]
    - [expert_policy_rollouts, 4276.818287, 110577.8454, 1000]
    - [expert_policy_rollouts, 4401.359936, 112131.4627, 1000]
    - [expert_policy_rollouts, 4199.009764, 108459.3177, 1000]
    - [expert_policy_rollouts, 4623.23815, 117047.797, 1000]
    - [expert_policy_rollouts, 4536.825867, 115465.1357, 1000]
    - [expert_policy_rollouts, 4462.352222, 113454.9412, 1000]
    - [expert_policy_rollouts, 4524.842645, 113841.8561, 1000]
    - [expert_policy_rollouts, 4264.799302, 108426.4499, 1000]
    - [expert_policy_rollouts, 2949.879662, 68649.73126, 1000]
    - [expert_policy_rollouts, 4414.216822, 113287.8493, 1000]
    - [non_expert_demos, 560.291428, 4849.491169, 1000]
    - [non_expert_demos, 851.0480317, 5028.318457, 1000]
    - [non_expert_demos, 295.8808268, 5786.136385, 1000]
    - [non_expert_demos, 841.5335258, 4940.31317, 1000]
    - [non_expert_demos, 851.8970256, 5070.78603, 1000]
    - [non_expert_demos, 852.7809493, 5092.696486, 1000]
    - [non_expert_demos, 451.744037, 5238.11503, 1000]
    - [non_expert_demos, 824.6002671, 5451.453486, 1000]
    - [non_expert_demos, 842.6573053, 5282.758041, 1000]
    - [non_expert_demos, 825.3701471, 4961.701694, 1000]
    - [non_expert_demos, 839.8825528, 5177.892027, 1000]
    - [non_expert_demos, 813.6113791, 4809.62756, 1000]
    - [non_expert_demos, 829.7060302, 4859.514532, 1000]
    - [non_expert_demos, 846.6551972, 4923.886146, 1000]
    - [non_expert_demos, 817.6618984, 5146.100036, 1000]
    - [non_expert_demos, 845.9031692, 5229.268049, 1000]
    - [non_expert_demos, 845.2692949, 4825.80559, 1000]
    - [non_expert_demos, 821.2874739, 4901.419022, 1000]
    - [non_expert_demos, 829.1927565, 4759.006506, 1000]
    - [non_expert_demos, 845.245289, 4946.679583, 1000]
    - [learner_rollouts, 41.73658966, 49646.86856, 1000]
    - [learner_rollouts, 53.97955499, 50751.44144, 1000]
    - [learner_rollouts, 4.528946114, 49309.04658, 1000]
    - [learner_rollouts, -49.591015, 49010.514, 1000]
    - [learner_rollouts, 72.8290559, 50412.48348, 1000]
    - [learner_rollouts, 62.25717436, 50790.09578, 1000]
    - [learner_rollouts, -748.6635159, 20390.66542, 1000]
    - [learner_rollouts, -160.8768793, 46775.56888, 1000]
    - [learner_rollouts, 32.86904009, 49235.71924, 1000]
    - [learner_rollouts, 67.51956159, 50211.39445, 1000]
    - [learner_rollouts, -21.70696869, 49820.04973, 1000]
    - [learner_rollouts, -1049.512098, 7425.069643, 1000]
    - [learner_rollouts, -606.4678454, 26772.84398, 1000]
    - [learner_rollouts, -320.5702026, 43426.98055, 1000]
    - [learner_rollouts, 66.18222901, 50804.93564, 1000]
    - [learner_rollouts, 56.65630124, 49868.09156, 1000]
    - [learner_rollouts, 41.40898009, 49971.89355, 1000]
    - [learner_rollouts, -72.74279166, 48770.62883, 1000]
    - [learner_rollouts, -52.55059271, 48447.76337, 1000]
    - [learner_rollouts, -296.025044, 35700.71852, 1000]
    - [learner_rollouts, 37.9548353, 50610.72569, 1000]
    - [learner_rollouts, -622.7283729, 21754.07075, 1000]
    - [learner_rollouts, 125.043294, 51829.92975, 1000]
    - [learner_rollouts, 63.96162509, 49878.40663, 1000]
    - [learner_rollouts, 31.26970392, 49161.20609, 1000]
    - [learner_rollouts, 103.4382994, 51956.13337, 1000]
    - [learner_rollouts, -14.90999431, 48882.94064, 1000]
    - [learner_rollouts, -42.56429303, 47986.07647, 1000]
    - [learner_rollouts, -45.08053734, 49021.95028, 1000]
    - [learner_rollouts, 83.65058084, 51340.24489, 1000]
    - [learner_rollouts, 38.08622429, 49251.34433, 1000]
    - [learner_rollouts, 0.09153640905, 49716.8234, 1000]
    - [learner_rollouts, 26.44212926, 50062.38558, 1000]
    - [learner_rollouts, -41.2758054, 48740.64742, 1000]
    - [learner_rollouts, -1161.63746, 5989.243607, 1000]
    - [learner_rollouts, -59.16493582, 47792.97345, 1000]
    - [learner_rollouts, 121.4447127, 51571.54371, 1000]
    - [learner_rollouts, -27.65528955, 50048.94816, 1000]
    - [learner_rollouts, -1026.002188, 6867.78854, 1000]
    - [learner_rollouts, 12.52310884, 49272.38986, 1000]
    - [learner_rollouts, 70.76860944, 50383.96509, 1000]
    - [learner_rollouts, -2.20124886, 48757.365, 1000]
    - [learner_rollouts, -20.23263373, 48570.62374, 1000]
    - [learner_rollouts, 25.22611976, 49096.15654, 1000]
    - [learner_rollouts, 90.38021101, 50657.01285, 1000]
    - [learner_rollouts, -73.43661384, 48193.30328, 1000]
    - [learner_rollouts, 23.0704732, 49515.7921, 1000]
    - [learner_rollouts, 41.94501527, 50087.33816, 1000]
    - [learner_rollouts, -82.38761371, 48062.05241, 1000]
    - [learner_rollouts, 24.39738939, 49317.89067, 1000]
    - [learner_rollouts, 63.99505524, 51439.78579, 1000]
    - [learner_rollouts, 110.3560739, 50552.98393, 1000]
    - [learner_rollouts, 116.1311391, 51104.34946, 1000]
    - [learner_rollouts, 84.01125051, 51469.80401, 1000]
    - [learner_rollouts, -40.68274315, 48060.0768, 1000]
    - [learner_rollouts, -56.63314092, 47942.08244, 1000]
    - [learner_rollouts, 106.2874254, 50954.91856, 1000]
    - [learner_rollouts, -884.1521668, 12307.84322, 1000]
    - [learner_rollouts, -6.268271276, 49528.34063, 1000]
    - [learner_rollouts, 24.56045157, 50562.60307, 1000]
    - [learner_rollouts, 51.42734051, 50551.37407, 1000]
    - [learner_rollouts, -109.4094708, 48449.47068, 1000]
    - [learner_rollouts, -49.60072187, 48093.81401, 1000]
    - [learner_rollouts, -181.2317665, 46675.00332, 1000]
    - [learner_rollouts, 17.41992526, 49096.07838, 1000]
    - [learner_rollouts, 109.8284315, 50881.65843, 1000]
    - [learner_rollouts, 53.35403758, 50217.18114, 1000]
    - [learner_rollouts, 61.59407342, 50021.62315, 1000]
    - [learner_rollouts, 6.487714183, 50006.95308, 1000]
    - [learner_rollouts, 90.76002993, 50488.16579, 1000]
    - [learner_rollouts, -5.199806968, 49059.27769, 1000]
    - [learner_rollouts, 119.3015807, 51769.98527, 1000]
    - [learner_rollouts, 20.50323284, 48931.02251, 1000]
    - [learner_rollouts, 68.41005312, 50821.92856, 1000]
    - [learner_rollouts, -30.70606317, 49487.51892, 1000]
    - [learner_rollouts, -104.3208659, 47774.55143, 1000]
    - [learner_rollouts, -200.9328911, 42818.95608, 1000]
    - [learner_rollouts, -55.14666584, 48540.66859, 1000]
    - [learner_rollouts, -126.6589704, 47879.16436, 1000]
    - [learner_rollouts, 134.531013, 51731.42433, 1000]
wasserstein:
  w1: 1.117161962
  w2: 1.135901664
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 29.43344276
