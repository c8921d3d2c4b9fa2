# treward evaluate --reward runs/hopper_airl_noterm_s0/discriminator.bin --policy runs/hopper_airl_noterm_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 11-64-64-1, recovered reward g(s), 9986 parameters
reward_parameters: 9986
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
  policy_file: runs/hopper_airl_noterm_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 4.505422773
    return_std: 0.02201026773
    mean_x_velocity: -0.4981999479
    mean_length: 9
  std_of_seed_means: 0.0063178372
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4.498132075
        return_std: 0.01860387529
        mean_x_velocity: -0.4990122147
        mean_length: 9
        returns: [4.519752296, 4.488945895, 4.495935931, 4.508326635, 4.492188252, 4.479533631, 4.470475144, 4.538197145, 4.491272576, 4.496693247]
        x_velocities: [-0.4966122123, -0.500029739, -0.4992563097, -0.4978841919, -0.4996727781, -0.5010787579, -0.5020793699, -0.4945554851, -0.4997746342, -0.4991786686]
        lengths: [9, 9, 9, 9, 9, 9, 9, 9, 9, 9]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4.513541029
        return_std: 0.02110137808
        mean_x_velocity: -0.4972959848
        mean_length: 9
        returns: [4.51755393, 4.485145843, 4.524914625, 4.531329999, 4.551219067, 4.496287839, 4.486111104, 4.532078248, 4.494473779, 4.51629585]
        x_velocities: [-0.4968535035, -0.5004506568, -0.4960346612, -0.4953173587, -0.4931107546, -0.4992118902, -0.5003454119, -0.4952327926, -0.499412536, -0.4969902822]
        lengths: [9, 9, 9, 9, 9, 9, 9, 9, 9, 9]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4.504595214
        return_std: 0.02328600703
        mean_x_velocity: -0.4982916444
        mean_length: 9
        returns: [4.498101254, 4.482489491, 4.547606394, 4.500674278, 4.519938568, 4.466971675, 4.530617956, 4.513336851, 4.479733547, 4.506482133]
        x_velocities: [-0.4990117436, -0.5007484174, -0.4935118628, -0.4987260673, -0.4965857394, -0.5024711133, -0.4954018496, -0.4973247367, -0.5010520828, -0.4980828311]
        lengths: [9, 9, 9, 9, 9, 9, 9, 9, 9, 9]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 30
    return_mean: 2463.934307
    return_std: 577.518711
    mean_x_velocity: 2.418037298
    mean_length: 721.2
  std_of_seed_means: 83.41120646
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2581.399178
        return_std: 583.5519365
        mean_x_velocity: 2.424354855
        mean_length: 754.6
        returns: [3379.653408, 1932.947694, 3445.971063, 2782.209376, 2411.215829, 2084.144846, 3360.933049, 2369.580221, 1956.855635, 2090.480656]
        x_velocities: [2.380447263, 2.380101647, 2.446761558, 2.431391836, 2.475199408, 2.428693264, 2.361713866, 2.495780048, 2.409985023, 2.433474635]
        lengths: [1000, 572, 1000, 811, 694, 608, 1000, 678, 574, 609]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2414.563876
        return_std: 558.7470996
        mean_x_velocity: 2.423980192
        mean_length: 705
        returns: [1916.121119, 1937.215737, 2324.675437, 2165.87632, 3452.093117, 2140.684079, 2770.105381, 1901.658318, 3394.744669, 2142.464586]
        x_velocities: [2.380218985, 2.399445559, 2.501846279, 2.449704604, 2.463285017, 2.420473811, 2.416475644, 2.378538454, 2.395544166, 2.434269401]
        lengths: [567, 570, 664, 628, 997, 626, 811, 563, 1000, 624]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2395.839866
        return_std: 571.821749
        mean_x_velocity: 2.405776848
        mean_length: 704
        returns: [1944.573461, 2991.053858, 2013.46254, 2325.080912, 1990.215745, 3349.412828, 2008.431155, 2060.917044, 1893.431686, 3381.819434]
        x_velocities: [2.376814659, 2.46268309, 2.419266494, 2.435202076, 2.397103371, 2.350209035, 2.416519044, 2.441425832, 2.37593357, 2.382611304]
        lengths: [576, 864, 589, 677, 586, 1000, 588, 599, 561, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 0.001555590048
correlation:
  pearson: 0.9192819793
  pearson_without_learner: 0.9677370791
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 4434.86354, 615]
    - [expert_policy_rollouts, 2415.016147, 4436.12262, 694]
    - [expert_policy_rollouts, 3387.591443, 7396.681827, 1000]
    - [expert_policy_rollouts, 2084.353348, 4403.923078, 609]
    - [expert_policy_rollouts, 3296.192459, 6426.299453, 1000]
    - [expert_policy_rollouts, 2962.441948, 5965.544887, 857]
    - [expert_policy_rollouts, 2101.138328, 4424.484606, 615]
    - [expert_policy_rollouts, 3376.881325, 7270.153165, 1000]
    - [expert_policy_rollouts, 1881.148712, 4000.826183, 558]
    - [expert_policy_rollouts, 1892.253901, 4142.407842, 561]
    - [expert_policy_rollouts, 3342.698954, 6470.679445, 1000]
    - [expert_policy_rollouts, 2858.172387, 5631.307211, 827]
    - [expert_policy_rollouts, 2063.049775, 4233.560003, 603]
    - [expert_policy_rollouts, 2754.524868, 5677.897161, 803]
    - [expert_policy_rollouts, 1902.00548, 3839.352853, 563]
    - [expert_policy_rollouts, 2355.665594, 4607.619617, 690]
    - [expert_policy_rollouts, 3411.334743, 6457.08206, 1000]
    - [expert_policy_rollouts, 3313.238531, 6697.489147, 1000]
    - [expert_policy_rollouts, 3347.450402, 6987.121018, 1000]
    - [expert_policy_rollouts, 2111.066679, 4447.043955, 617]
    - [expert_policy_rollouts, 2801.170187, 5450.174389, 814]
    - [expert_policy_rollouts, 1902.301164, 3979.900189, 564]
    - [expert_policy_rollouts, 2198.966202, 4641.493714, 640]
    - [expert_policy_rollouts, 3354.748848, 7082.221986, 1000]
    - [expert_policy_rollouts, 3388.446619, 6963.773069, 1000]
    - [expert_policy_rollouts, 3355.262676, 6960.927041, 1000]
    - [expert_policy_rollouts, 2391.464557, 4498.334176, 693]
    - [expert_policy_rollouts, 2804.322816, 5589.631244, 819]
    - [expert_policy_rollouts, 2843.594141, 5786.464621, 830]
    - [expert_policy_rollouts, 1939.166559, 3793.711243, 573]
    - [expert_policy_rollouts, 3377.31092, 7118.077558, 1000]
    - [expert_policy_rollouts, 2817.246567, 5835.313322, 824]
    - [expert_policy_rollouts, 2829.605766, 5930.795679, 826]
    - [expert_policy_rollouts, 2195.366114, 4728.06812, 640]
    - [expert_policy_rollouts, 1964.933583, 3930.333392, 578]
    - [expert_policy_rollouts, 1925.718408, 3806.972328, 570]
    - [expert_policy_rollouts, 3336.98401, 7010.703273, 1000]
    - [expert_policy_rollouts, 1969.879389, 3913.213461, 578]
    - [expert_policy_rollouts, 3339.269664, 6705.202964, 1000]
    - [expert_policy_rollouts, 2613.449208, 4672.980046, 744]
    - [expert_policy_rollouts, 2115.782163, 4532.926233, 614]
    - [expert_policy_rollouts, 3026.759532, 6233.230274, 886]
    - [expert_policy_rollouts, 1909.161281, 3920.79618, 564]
    - [expert_policy_rollouts, 3377.520915, 7035.775181, 1000]
    - [expert_policy_rollouts, 3404.78196, 7226.476825, 1000]
    - [expert_policy_rollouts, 1950.96442, 3856.61698, 575]
    - [expert_policy_rollouts, 1898.119469, 3872.939817, 562]
    - [expert_policy_rollouts, 1970.540393, 3869.430482, 582]
    - [expert_policy_rollouts, 3020.859916, 6333.600145, 884]
    - [expert_policy_rollouts, 3381.750612, 7257.13635, 1000]
    - [non_expert_demos, 356.8176428, -2530.535172, 138]
    - [non_expert_demos, 524.5630916, -3282.460419, 175]
    - [non_expert_demos, 539.4126617, -2837.669062, 177]
    - [non_expert_demos, 16.02808935, -909.4000708, 23]
    - [non_expert_demos, 48.0373694, -2753.324472, 69]
    - [non_expert_demos, 548.4131757, -2612.453836, 178]
    - [non_expert_demos, 549.3959249, -3238.964874, 181]
    - [non_expert_demos, 624.7874542, -3061.012337, 207]
    - [non_expert_demos, 549.0829718, -2843.950736, 179]
    - [non_expert_demos, 552.783422, -2703.090774, 178]
    - [non_expert_demos, 19.10565975, -881.8495627, 24]
    - [non_expert_demos, 39.56042605, -2348.984542, 55]
    - [non_expert_demos, 557.0191899, -2669.548392, 180]
    - [non_expert_demos, 558.5926988, -2828.45871, 180]
    - [non_expert_demos, 502.0277962, -2688.758444, 167]
    - [non_expert_demos, 573.8676708, -2878.727078, 184]
    - [non_expert_demos, 349.484184, -3097.590053, 137]
    - [non_expert_demos, 358.5263713, -2880.478583, 140]
    - [non_expert_demos, 542.6291692, -2914.547089, 177]
    - [non_expert_demos, 553.5837508, -2715.638993, 178]
    - [learner_rollouts, 4.51929644, -108.1049624, 9]
    - [learner_rollouts, 4.510325102, -114.1699528, 9]
    - [learner_rollouts, 4.53436393, -105.6389076, 9]
    - [learner_rollouts, 4.517132538, -107.6747311, 9]
    - [learner_rollouts, 4.521137676, -111.6839076, 9]
    - [learner_rollouts, 4.472796702, -117.9803196, 9]
    - [learner_rollouts, 4.541861047, -106.0553167, 9]
    - [learner_rollouts, 4.531733674, -111.4807593, 9]
    - [learner_rollouts, 4.467719798, -106.3711013, 9]
    - [learner_rollouts, 4.484309335, -108.2459237, 9]
    - [learner_rollouts, 4.497184463, -113.9332972, 9]
    - [learner_rollouts, 4.543927037, -111.2946201, 9]
    - [learner_rollouts, 4.461700057, -114.2647056, 9]
    - [learner_rollouts, 4.460330556, -111.7313122, 9]
    - [learner_rollouts, 4.472287399, -107.5555928, 9]
    - [learner_rollouts, 4.521361334, -109.1962172, 9]
    - [learner_rollouts, 4.534472464, -110.9807908, 9]
    - [learner_rollouts, 4.489182269, -111.1272412, 9]
    - [learner_rollouts, 4.467855141, -107.6004405, 9]
    - [learner_rollouts, 4.533236696, -114.3727595, 9]
    - [learner_rollouts, 4.491725436, -113.6915403, 9]
    - [learner_rollouts, 4.465623514, -108.4897623, 9]
    - [learner_rollouts, 4.501030969, -106.9487615, 9]
    - [learner_rollouts, 4.529147633, -109.9038195, 9]
    - [learner_rollouts, 4.500062727, -110.0110131, 9]
    - [learner_rollouts, 4.518780227, -107.7187907, 9]
    - [learner_rollouts, 4.527986644, -113.0615255, 9]
    - [learner_rollouts, 4.48860485, -110.1384259, 9]
    - [learner_rollouts, 4.480874569, -114.8417749, 9]
    - [learner_rollouts, 4.536416303, -99.79096054, 9]
    - [learner_rollouts, 4.511453276, -105.6005611, 9]
    - [learner_rollouts, 4.524873916, -106.6949512, 9]
    - [learner_rollouts, 4.478261003, -106.2032261, 9]
    - [learner_rollouts, 4.490858077, -111.7087008, 9]
    - [learner_rollouts, 4.466211361, -109.8744827, 9]
    - [learner_rollouts, 4.479794785, -113.0219646, 9]
    - [learner_rollouts, 4.484125618, -105.3328985, 9]
    - [learner_rollouts, 4.525757035, -111.5226664, 9]
    - [learner_rollouts, 4.46312585, -109.6942236, 9]
    - [learner_rollouts, 4.475309299, -110.1162592, 9]
    - [learner_rollouts, 4.529773274, -110.1437867, 9]
    - [learner_rollouts, 4.451920494, -108.9111559, 9]
    - [learner_rollouts, 4.539907266, -113.8117548, 9]
    - [learner_rollouts, 4.491591899, -107.4593474, 9]
    - [learner_rollouts, 4.536974668, -108.783832, 9]
    - [learner_rollouts, 4.462251748, -112.5077005, 9]
    - [learner_rollouts, 4.54519584, -114.7882399, 9]
    - [learner_rollouts, 4.534825863, -110.8972469, 9]
    - [learner_rollouts, 4.505151374, -105.6996439, 9]
    - [learner_rollouts, 4.466398647, -110.084269, 9]
    - [learner_rollouts, 4.517281225, -112.0364682, 9]
    - [learner_rollouts, 4.54990947, -107.5266479, 9]
    - [learner_rollouts, 4.493588029, -105.526631, 9]
    - [learner_rollouts, 4.516338563, -105.8121997, 9]
    - [learner_rollouts, 4.516502252, -107.8097144, 9]
    - [learner_rollouts, 4.470779057, -111.2582113, 9]
    - [learner_rollouts, 4.504620476, -107.3587642, 9]
    - [learner_rollouts, 4.525715838, -110.4890386, 9]
    - [learner_rollouts, 4.492228317, -113.3346399, 9]
    - [learner_rollouts, 4.455919263, -112.2894723, 9]
    - [learner_rollouts, 4.554463379, -105.5215159, 9]
    - [learner_rollouts, 4.498719526, -111.138572, 9]
    - [learner_rollouts, 4.513234213, -115.7216728, 9]
    - [learner_rollouts, 4.52663908, -111.6022683, 9]
    - [learner_rollouts, 4.481801082, -107.0906694, 9]
    - [learner_rollouts, 4.527829991, -114.4380783, 9]
    - [learner_rollouts, 4.529029897, -103.435937, 9]
    - [learner_rollouts, 4.477522878, -113.2229106, 9]
    - [learner_rollouts, 4.537712445, -103.4231986, 9]
    - [learner_rollouts, 4.542164979, -109.3312916, 9]
    - [learner_rollouts, 4.524077322, -111.3996148, 9]
    - [learner_rollouts, 4.547284409, -104.7012666, 9]
    - [learner_rollouts, 4.475001246, -113.0893999, 9]
    - [learner_rollouts, 4.490418148, -104.6808341, 9]
    - [learner_rollouts, 4.522072772, -107.5459259, 9]
    - [learner_rollouts, 4.46499225, -108.7941245, 9]
    - [learner_rollouts, 4.470151705, -113.5023643, 9]
    - [learner_rollouts, 4.529162926, -105.1354714, 9]
    - [learner_rollouts, 4.513832727, -103.9421189, 9]
    - [learner_rollouts, 4.523500859, -105.0377685, 9]
wasserstein:
  w1: 8.250183531
  w2: 8.539132803
  states_per_set: 270
  expert_states_available: 85420
  learner_states_available: 270
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.676018865
