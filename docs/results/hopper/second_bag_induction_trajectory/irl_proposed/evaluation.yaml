# treward evaluate --reward runs/hopper_second_bag_induction_trajectory_seed0/reward.yaml --policy runs/hopper_second_bag_induction_trajectory_seed0/policy.bin --bag bags/hopper_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 433*rootz - 0.4048*foot_joint + 282.6*rootx_vel - 1.436*rootz*foot_joint + 464.3*rootz*rootx_vel + 2.333*foot_joint*rootx_vel + 2.201*rootz*foot_joint*rootx_vel + 0.7148*rootz_vel + 0.4789*foot_joint_vel - 8.454*rootz_vel*foot_joint_vel + 33.26*foot_joint_vel^2 + 14.09*rootz_vel*foot_joint_vel^2 + 191.9*leg_joint*foot_joint - 151.6*foot_joint*rooty_vel*foot_joint_vel + 554.6*leg_joint^3 - 478.1*rootz*leg_joint^2 - 1231*leg_joint^2*foot_joint + 278*rootz*leg_joint*foot_joint + 291.6*leg_joint*foot_joint*rootx_vel + 136.3*thigh_joint^2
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
  policy_file: runs/hopper_second_bag_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2741.825314
    return_std: 6.174582714
    mean_x_velocity: 1.742631313
    mean_length: 1000
  std_of_seed_means: 0.9323385551
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2741.012177
        return_std: 5.656445852
        mean_x_velocity: 1.741817202
        mean_length: 1000
        returns: [2738.342537, 2745.333267, 2740.958891, 2735.00458, 2739.261867, 2736.493157, 2747.211516, 2750.399969, 2745.485015, 2731.630968]
        x_velocities: [1.739149979, 1.746132974, 1.741771408, 1.735808248, 1.74006924, 1.737304491, 1.748007432, 1.751202869, 1.746291635, 1.732433743]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2743.130765
        return_std: 5.48898926
        mean_x_velocity: 1.743938913
        mean_length: 1000
        returns: [2749.987421, 2736.37603, 2749.131421, 2737.071268, 2747.704148, 2741.654565, 2742.919853, 2747.108866, 2745.72283, 2733.631244]
        x_velocities: [1.750793796, 1.737186062, 1.749940765, 1.737883829, 1.748511374, 1.74246121, 1.743728393, 1.74791045, 1.746533021, 1.73444023]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2741.333001
        return_std: 7.045868772
        mean_x_velocity: 1.742137824
        mean_length: 1000
        returns: [2750.159985, 2742.245111, 2744.80772, 2739.466124, 2727.115438, 2749.962787, 2737.879442, 2747.251376, 2741.951383, 2732.490646]
        x_velocities: [1.750955801, 1.743044664, 1.745615477, 1.740285617, 1.727920493, 1.750767176, 1.738684055, 1.748055213, 1.742750029, 1.733299721]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
  return_mean: 2957.902857
  return_std: 559.2733378
expert_reference: expert_demos
expert_return: 2957.902857
return_ratio: 0.9269490739
learned_return_gap: -19898.5959
correlation:
  pearson: 0.9837146397
  pearson_without_learner: 0.9994340353
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 259867.2752, 615]
    - [expert_policy_rollouts, 2415.016147, 296148.4995, 694]
    - [expert_policy_rollouts, 3387.591443, 427624.1988, 1000]
    - [expert_policy_rollouts, 2084.353348, 256887.4695, 609]
    - [expert_policy_rollouts, 3296.192459, 418692.5865, 1000]
    - [expert_policy_rollouts, 2962.441948, 365767.3873, 857]
    - [expert_policy_rollouts, 2101.138328, 258974.7194, 615]
    - [expert_policy_rollouts, 3376.881325, 426298.7668, 1000]
    - [expert_policy_rollouts, 1881.148712, 236037.5562, 558]
    - [expert_policy_rollouts, 1892.253901, 237044.8744, 561]
    - [expert_policy_rollouts, 3342.698954, 421504.8765, 1000]
    - [expert_policy_rollouts, 2858.172387, 354959.0351, 827]
    - [expert_policy_rollouts, 2063.049775, 255351.2939, 603]
    - [expert_policy_rollouts, 2754.524868, 343606.58, 803]
    - [expert_policy_rollouts, 1902.00548, 237476.1847, 563]
    - [expert_policy_rollouts, 2355.665594, 291764.2338, 690]
    - [expert_policy_rollouts, 3411.334743, 427140.1549, 1000]
    - [expert_policy_rollouts, 3313.238531, 419285.3656, 1000]
    - [expert_policy_rollouts, 3347.450402, 423325.8372, 1000]
    - [expert_policy_rollouts, 2111.066679, 260328.2509, 617]
    - [expert_policy_rollouts, 2801.170187, 349032.1156, 814]
    - [expert_policy_rollouts, 1902.301164, 237534.4268, 564]
    - [expert_policy_rollouts, 2198.966202, 271903.1316, 640]
    - [expert_policy_rollouts, 3354.748848, 424720.8429, 1000]
    - [expert_policy_rollouts, 3388.446619, 426952.5632, 1000]
    - [expert_policy_rollouts, 3355.262676, 423301.4246, 1000]
    - [expert_policy_rollouts, 2391.464557, 295556.4329, 693]
    - [expert_policy_rollouts, 2804.322816, 350269.3662, 819]
    - [expert_policy_rollouts, 2843.594141, 354108.3729, 830]
    - [expert_policy_rollouts, 1939.166559, 241578.0657, 573]
    - [expert_policy_rollouts, 3377.31092, 424435.9913, 1000]
    - [expert_policy_rollouts, 2817.246567, 352469.6341, 824]
    - [expert_policy_rollouts, 2829.605766, 353689.474, 826]
    - [expert_policy_rollouts, 2195.366114, 271942.4925, 640]
    - [expert_policy_rollouts, 1964.933583, 245107.3601, 578]
    - [expert_policy_rollouts, 1925.718408, 240421.1873, 570]
    - [expert_policy_rollouts, 3336.98401, 420551.5362, 1000]
    - [expert_policy_rollouts, 1969.879389, 245577.6532, 578]
    - [expert_policy_rollouts, 3339.269664, 423075.0352, 1000]
    - [expert_policy_rollouts, 2613.449208, 319721.7493, 744]
    - [expert_policy_rollouts, 2115.782163, 260133.7259, 614]
    - [expert_policy_rollouts, 3026.759532, 379352.588, 886]
    - [expert_policy_rollouts, 1909.161281, 238387.9853, 564]
    - [expert_policy_rollouts, 3377.520915, 424196.7908, 1000]
    - [expert_policy_rollouts, 3404.78196, 427408.1505, 1000]
    - [expert_policy_rollouts, 1950.96442, 243691.2393, 575]
    - [expert_policy_rollouts, 1898.119469, 237201.0147, 562]
    - [expert_policy_rollouts, 1970.540393, 245196.6677, 582]
    - [expert_policy_rollouts, 3020.859916, 378894.2914, 884]
    - [expert_policy_rollouts, 3381.750612, 424869.9899, 1000]
    - [non_expert_demos, 556.9977292, 55660.19518, 179]
    - [non_expert_demos, 563.5390463, 55600.9636, 181]
    - [non_expert_demos, 532.4184912, 53026.18369, 173]
    - [non_expert_demos, 548.6035518, 54803.3138, 178]
    - [non_expert_demos, 555.0087497, 54550.49463, 180]
    - [non_expert_demos, 545.3629629, 53832.68063, 176]
    - [non_expert_demos, 550.9247233, 54995.93464, 179]
    - [non_expert_demos, 533.737615, 52881.30525, 173]
    - [non_expert_demos, 578.5593362, 57983.15596, 194]
    - [non_expert_demos, 547.7596433, 53853.81097, 177]
    - [non_expert_demos, 538.8421734, 53634.14022, 173]
    - [non_expert_demos, 579.2715166, 57046.15891, 190]
    - [non_expert_demos, 541.9794559, 53333.03754, 177]
    - [non_expert_demos, 511.3790429, 45601.27674, 171]
    - [non_expert_demos, 18.39874232, 4601.688751, 24]
    - [non_expert_demos, 40.88696876, 10701.65596, 56]
    - [non_expert_demos, 547.7868048, 53261.9514, 178]
    - [non_expert_demos, 557.0177195, 55581.23344, 180]
    - [non_expert_demos, 547.3654577, 54868.48873, 178]
    - [non_expert_demos, 60.93454489, 15588.80938, 80]
    - [learner_rollouts, 2743.556056, 389458.7752, 1000]
    - [learner_rollouts, 2752.111261, 391535.7614, 1000]
    - [learner_rollouts, 2733.50349, 389405.5765, 1000]
    - [learner_rollouts, 2746.082518, 389808.9967, 1000]
    - [learner_rollouts, 2745.923722, 391741.49, 1000]
    - [learner_rollouts, 2733.427496, 390555.1653, 1000]
    - [learner_rollouts, 2740.167141, 389390.5347, 1000]
    - [learner_rollouts, 2743.03827, 389871.6258, 1000]
    - [learner_rollouts, 2737.603488, 389432.8618, 1000]
    - [learner_rollouts, 2759.941766, 391664.4781, 1000]
    - [learner_rollouts, 2743.100213, 390815.9542, 1000]
    - [learner_rollouts, 2733.454335, 389794.1999, 1000]
    - [learner_rollouts, 2750.794243, 391389.8207, 1000]
    - [learner_rollouts, 2743.756226, 389106.3712, 1000]
    - [learner_rollouts, 2742.742198, 389560.7193, 1000]
    - [learner_rollouts, 2750.080749, 391922.1987, 1000]
    - [learner_rollouts, 2737.609816, 390221.59, 1000]
    - [learner_rollouts, 2748.728401, 391282.246, 1000]
    - [learner_rollouts, 2729.268519, 389283.8163, 1000]
    - [learner_rollouts, 2739.664258, 389918.9291, 1000]
    - [learner_rollouts, 2738.71355, 390651.9285, 1000]
    - [learner_rollouts, 2735.036605, 389114.6121, 1000]
    - [learner_rollouts, 2748.19762, 390603.8148, 1000]
    - [learner_rollouts, 2749.049627, 391386.9433, 1000]
    - [learner_rollouts, 2732.573432, 389619.9506, 1000]
    - [learner_rollouts, 2738.439182, 390096.8262, 1000]
    - [learner_rollouts, 2737.660433, 390087.146, 1000]
    - [learner_rollouts, 2739.242944, 389387.5711, 1000]
    - [learner_rollouts, 2748.201279, 390349.9936, 1000]
    - [learner_rollouts, 2741.338304, 390376.9593, 1000]
    - [learner_rollouts, 2747.942702, 390946.3104, 1000]
    - [learner_rollouts, 2736.098279, 389618.7548, 1000]
    - [learner_rollouts, 2741.46225, 389431.8429, 1000]
    - [learner_rollouts, 2738.433119, 389760.4177, 1000]
    - [learner_rollouts, 2745.446342, 389580.6836, 1000]
    - [learner_rollouts, 2727.983567, 388439.6826, 1000]
    - [learner_rollouts, 2742.193434, 389530.5836, 1000]
    - [learner_rollouts, 2747.671834, 390929.784, 1000]
    - [learner_rollouts, 2739.523839, 389857.0033, 1000]
    - [learner_rollouts, 2733.155041, 389240.6683, 1000]
    - [learner_rollouts, 2746.201802, 390945.1449, 1000]
    - [learner_rollouts, 2744.165352, 391096.9162, 1000]
    - [learner_rollouts, 2741.891736, 390558.0741, 1000]
    - [learner_rollouts, 2747.667224, 390396.9228, 1000]
    - [learner_rollouts, 2739.385663, 390246.5779, 1000]
    - [learner_rollouts, 2745.034714, 390243.5943, 1000]
    - [learner_rollouts, 2747.553705, 389655.6575, 1000]
    - [learner_rollouts, 2747.02658, 391019.5379, 1000]
    - [learner_rollouts, 2734.740066, 390226.1514, 1000]
    - [learner_rollouts, 2744.823587, 391275.2886, 1000]
    - [learner_rollouts, 2744.694306, 390288.8051, 1000]
    - [learner_rollouts, 2749.479329, 391475.3133, 1000]
    - [learner_rollouts, 2735.289804, 390777.1103, 1000]
    - [learner_rollouts, 2740.946014, 390198.9319, 1000]
    - [learner_rollouts, 2732.176027, 389860.8524, 1000]
    - [learner_rollouts, 2737.94838, 389268.9338, 1000]
    - [learner_rollouts, 2748.402226, 389738.874, 1000]
    - [learner_rollouts, 2742.87914, 388896.0081, 1000]
    - [learner_rollouts, 2744.49985, 390734.0291, 1000]
    - [learner_rollouts, 2745.469231, 391209.4927, 1000]
    - [learner_rollouts, 2741.719648, 390074.1669, 1000]
    - [learner_rollouts, 2743.647886, 389861.0702, 1000]
    - [learner_rollouts, 2747.450431, 390863.2951, 1000]
    - [learner_rollouts, 2735.206779, 389006.6796, 1000]
    - [learner_rollouts, 2736.752706, 389681.2845, 1000]
    - [learner_rollouts, 2742.053416, 389677.1379, 1000]
    - [learner_rollouts, 2735.359541, 389173.5381, 1000]
    - [learner_rollouts, 2740.655992, 390848.2717, 1000]
    - [learner_rollouts, 2731.531338, 389920.4409, 1000]
    - [learner_rollouts, 2743.643019, 390216.3624, 1000]
    - [learner_rollouts, 2739.079181, 389104.4872, 1000]
    - [learner_rollouts, 2756.961642, 391750.4412, 1000]
    - [learner_rollouts, 2746.445582, 390762.969, 1000]
    - [learner_rollouts, 2740.97935, 389478.7972, 1000]
    - [learner_rollouts, 2743.153774, 390200.7943, 1000]
    - [learner_rollouts, 2745.456888, 390347.7862, 1000]
    - [learner_rollouts, 2743.063583, 390284.0736, 1000]
    - [learner_rollouts, 2732.491769, 388811.6151, 1000]
    - [learner_rollouts, 2737.65156, 390163.1676, 1000]
    - [learner_rollouts, 2736.125306, 389425.1994, 1000]
wasserstein:
  w1: 0.297470442
  w2: 0.3251558041
  states_per_set: 1000
  expert_states_available: 87128
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 23.16300445
