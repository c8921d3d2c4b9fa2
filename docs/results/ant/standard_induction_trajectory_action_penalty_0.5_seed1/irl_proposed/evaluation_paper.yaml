# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.315*ankle_3_vel + 0.518*ankle_4_vel - 210*ankle_3_vel^2 + 76.11*ankle_3_vel*ankle_4_vel - 36.83*ankle_3_vel^2*ankle_4_vel - 7.797*ankle_1 + 0.07127*torso_vz + 0.3175*torso_wx + 5.726*ankle_1*torso_vz + 0.6296*ankle_1*torso_wx + 130.4*torso_vz*torso_wx + 342.5*ankle_1*torso_vz*torso_wx + 100.2*torso_z - 0.02761*torso_z*torso_vz + 1.144*torso_z*torso_wx + 355.3*torso_z*torso_vz*torso_wx + 0.696*hip_2 + 160.2*torso_vx - 8.031*hip_2*torso_vx - 12.84*torso_z*ankle_4_vel + 3.734*torso_qy*hip_1_vel*ankle_2_vel + 26.26*torso_qx*hip_1_vel^2 - 148.4*ankle_4*ankle_2_vel^2 + 118.3*ankle_3*ankle_2_vel^2 - 97.28*torso_qz*hip_1_vel*ankle_2_vel + 42.1*ankle_3*hip_1_vel*ankle_2_vel + 0.7881*torso_qw*hip_2*ankle_4 + 1.199*torso_qw*hip_2*ankle_3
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: -235.4481896
    return_std: 246.5797811
    mean_x_velocity: 0.6075080124
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -235.4481896
        return_std: 246.5797811
        mean_x_velocity: 0.6075080124
        mean_length: 1000
        returns: [-107.6887794, -114.2085739, -245.7327043, -704.3682799, -5.24261043]
        x_velocities: [0.8141369604, 0.5202296471, 0.6370920255, 0.1358676411, 0.9302137881]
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
return_ratio: -0.05767074954
learned_return_gap: 48523.67103
correlation:
  pearson: 0.8909350666
  pearson_without_learner: 0.9945592397
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 101889.3705, 1000]
    - [expert_policy_rollouts, 4069.085201, 94497.75367, 1000]
    - [expert_policy_rollouts, 4466.268593, 97744.73067, 1000]
    - [expert_policy_rollouts, 4616.9704, 102713.016, 1000]
    - [expert_policy_rollouts, 4462.268195, 98195.77644, 1000]
    - [expert_policy_rollouts, 4257.440553, 96557.56226, 1000]
    - [expert_policy_rollouts, 4619.037987, 101630.8841, 1000]
    - [expert_policy_rollouts, 4612.49619, 101543.0289, 1000]
    - [expert_policy_rollouts, 4530.145487, 100373.0613, 1000]
    - [expert_policy_rollouts, 4289.379547, 96847.72311, 1000]
    - [expert_policy_rollouts, 4484.455314, 99126.08346, 1000]
    - [expert_policy_rollouts, 4718.360772, 102357.0301, 1000]
    - [expert_policy_rollouts, 1652.869029, 40753.1689, 1000]
    - [expert_policy_rollouts, 4364.07619, 98512.47286, 1000]
    - [expert_policy_rollouts, 4312.233515, 98311.35774, 1000]
    - [expert_policy_rollouts, 4344.440161, 97713.22612, 1000]
    - [expert_policy_rollouts, 4411.372583, 98930.20745, 1000]
    - [expert_policy_rollouts, 4643.455105, 101587.0374, 1000]
    - [expert_policy_rollouts, 4459.851667, 99396.32871, 1000]
    - [expert_policy_rollouts, 4601.949527, 99421.49757, 1000]
    - [expert_policy_rollouts, 4441.343103, 96785.66832, 1000]
    - [expert_policy_rollouts, 1277.101644, 30609.21866, 1000]
    - [expert_policy_rollouts, 4156.022265, 95445.72002, 1000]
    - [expert_policy_rollouts, 3389.34695, 75603.00322, 1000]
    - [expert_policy_rollouts, 4432.937146, 98814.44232, 1000]
    - [expert_policy_rollouts, 4652.391334, 100854.1545, 1000]
    - [expert_policy_rollouts, 1010.821529, 26259.86459, 1000]
    - [expert_policy_rollouts, 4433.250959, 98164.13131, 1000]
    - [expert_policy_rollouts, 4094.084297, 93955.01338, 1000]
    - [expert_policy_rollouts, 444.3483421, 32062.26393, 1000]
    - [expert_policy_rollouts, 4540.199873, 100510.9798, 1000]
    - [expert_policy_rollouts, 4416.78171, 97328.55065, 1000]
    - [expert_policy_rollouts, 4461.865316, 99470.3023, 1000]
    - [expert_policy_rollouts, 4540.590248, 100231.6485, 1000]
    - [expert_policy_rollouts, 4449.174856, 99486.02756, 1000]
    - [expert_policy_rollouts, 4448.870466, 99164.99406, 1000]
    - [expert_policy_rollouts, 4274.71491, 96539.75484, 1000]
    - [expert_policy_rollouts, 4430.16955, 99095.34147, 1000]
    - [expert_policy_rollouts, 4200.811188, 94935.71638, 1000]
    - [expert_policy_rollouts, 4451.323994, 99517.11039, 1000]
    - [expert_policy_rollouts, 4276.818287, 97536.60497, 1000]
    - [expert_policy_rollouts, 4401.359936, 97722.77593, 1000]
    - [expert_policy_rollouts, 4199.009764, 95188.26588, 1000]
    - [expert_policy_rollouts, 4623.23815, 100910.8797, 1000]
    - [expert_policy_rollouts, 4536.825867, 100125.3316, 1000]
    - [expert_policy_rollouts, 4462.352222, 98661.48141, 1000]
    - [expert_policy_rollouts, 4524.842645, 98504.08279, 1000]
    - [expert_policy_rollouts, 4264.799302, 95828.92857, 1000]
    - [expert_policy_rollouts, 2949.879662, 66128.70769, 1000]
    - [expert_policy_rollouts, 4414.216822, 98926.10519, 1000]
    - [non_expert_demos, 560.291428, 35853.24397, 1000]
    - [non_expert_demos, 851.0480317, 35914.77635, 1000]
    - [non_expert_demos, 295.8808268, 35320.99696, 1000]
    - [non_expert_demos, 841.5335258, 35833.84578, 1000]
    - [non_expert_demos, 851.8970256, 35974.25573, 1000]
    - [non_expert_demos, 852.7809493, 36010.11368, 1000]
    - [non_expert_demos, 451.744037, 36111.89348, 1000]
    - [non_expert_demos, 824.6002671, 35993.11078, 1000]
    - [non_expert_demos, 842.6573053, 36000.39072, 1000]
    - [non_expert_demos, 825.3701471, 35903.26025, 1000]
    - [non_expert_demos, 839.8825528, 36087.47966, 1000]
    - [non_expert_demos, 813.6113791, 35827.54778, 1000]
    - [non_expert_demos, 829.7060302, 35901.9538, 1000]
    - [non_expert_demos, 846.6551972, 35917.7238, 1000]
    - [non_expert_demos, 817.6618984, 35826.38228, 1000]
    - [non_expert_demos, 845.9031692, 36114.02847, 1000]
    - [non_expert_demos, 845.2692949, 35723.40198, 1000]
    - [non_expert_demos, 821.2874739, 35729.23699, 1000]
    - [non_expert_demos, 829.1927565, 35775.76439, 1000]
    - [non_expert_demos, 845.245289, 35921.85968, 1000]
    - [learner_rollouts, -540.1537285, 26729.97828, 1000]
    - [learner_rollouts, -222.3205161, 35817.12818, 1000]
    - [learner_rollouts, -112.1302084, 48917.29124, 1000]
    - [learner_rollouts, 87.37753506, 59436.89167, 1000]
    - [learner_rollouts, 42.09005641, 59291.65098, 1000]
    - [learner_rollouts, 24.25788209, 59734.77764, 1000]
    - [learner_rollouts, 3.424175943, 59473.50232, 1000]
    - [learner_rollouts, -64.00922205, 49226.13883, 1000]
    - [learner_rollouts, 55.43586971, 60761.27998, 1000]
    - [learner_rollouts, 113.5406783, 59977.04127, 1000]
    - [learner_rollouts, -400.2712808, 22287.31268, 1000]
    - [learner_rollouts, 116.1822378, 61011.15952, 1000]
    - [learner_rollouts, 199.8847168, 62071.62777, 1000]
    - [learner_rollouts, 86.30260112, 60629.96605, 1000]
    - [learner_rollouts, -284.5639356, 29037.15482, 1000]
    - [learner_rollouts, -53.1165226, 58268.63732, 1000]
    - [learner_rollouts, -651.4708714, 21898.89222, 1000]
    - [learner_rollouts, 83.74354373, 59416.57791, 1000]
    - [learner_rollouts, -875.5060319, 17636.37836, 1000]
    - [learner_rollouts, -386.343456, 37802.82466, 1000]
    - [learner_rollouts, -14.7712235, 57975.52418, 1000]
    - [learner_rollouts, -98.14840204, 41266.54104, 1000]
    - [learner_rollouts, 223.1368333, 62613.18277, 1000]
    - [learner_rollouts, -29.61609862, 58714.66779, 1000]
    - [learner_rollouts, 158.802695, 61502.57709, 1000]
    - [learner_rollouts, 113.7745884, 60648.20432, 1000]
    - [learner_rollouts, 182.2710168, 61636.97495, 1000]
    - [learner_rollouts, 25.85076849, 58877.57227, 1000]
    - [learner_rollouts, -514.2278486, 16698.13821, 1000]
    - [learner_rollouts, -548.959825, 50592.7093, 1000]
    - [learner_rollouts, 69.30616101, 60078.89623, 1000]
    - [learner_rollouts, 79.32237098, 59660.61641, 1000]
    - [learner_rollouts, 33.66369078, 58795.62411, 1000]
    - [learner_rollouts, -469.7729543, 40271.0947, 1000]
    - [learner_rollouts, -352.3796249, 53198.15804, 1000]
    - [learner_rollouts, -544.8209812, 17835.15004, 1000]
    - [learner_rollouts, -253.7624696, 29562.13216, 1000]
    - [learner_rollouts, -80.71096965, 45392.30722, 1000]
    - [learner_rollouts, 97.98771636, 59692.00121, 1000]
    - [learner_rollouts, 56.52689269, 59811.40167, 1000]
    - [learner_rollouts, -331.4476777, 33985.55423, 1000]
    - [learner_rollouts, 237.793056, 61952.76523, 1000]
    - [learner_rollouts, -272.7533674, 24241.18478, 1000]
    - [learner_rollouts, -163.8946098, 28503.46013, 1000]
    - [learner_rollouts, -111.1627263, 49032.02248, 1000]
    - [learner_rollouts, -478.6112654, 20873.23989, 1000]
    - [learner_rollouts, -182.34815, 40594.61598, 1000]
    - [learner_rollouts, -221.1997931, 25656.52231, 1000]
    - [learner_rollouts, -332.1671473, 55098.30583, 1000]
    - [learner_rollouts, -31.93035439, 40883.43305, 1000]
    - [learner_rollouts, 89.50803664, 59504.39121, 1000]
    - [learner_rollouts, -280.3850149, 19203.6058, 1000]
    - [learner_rollouts, 54.48756835, 59288.88491, 1000]
    - [learner_rollouts, -15.13693246, 58826.48561, 1000]
    - [learner_rollouts, -647.2338863, 20126.22001, 1000]
    - [learner_rollouts, -262.4591531, 52122.07119, 1000]
    - [learner_rollouts, -335.1414714, 23290.07406, 1000]
    - [learner_rollouts, 81.65146344, 60433.93301, 1000]
    - [learner_rollouts, -100.2497388, 40048.40183, 1000]
    - [learner_rollouts, 93.70357353, 60304.72144, 1000]
    - [learner_rollouts, -15.38711032, 56637.43405, 1000]
    - [learner_rollouts, -146.0246388, 34105.2416, 1000]
    - [learner_rollouts, 12.74114857, 59107.65743, 1000]
    - [learner_rollouts, -46.1364056, 45357.70309, 1000]
    - [learner_rollouts, -1632.944477, 39960.77708, 1000]
    - [learner_rollouts, 47.84106728, 59349.69194, 1000]
    - [learner_rollouts, -172.666495, 40164.32414, 1000]
    - [learner_rollouts, 115.324254, 60519.53128, 1000]
    - [learner_rollouts, 100.193551, 60296.56466, 1000]
    - [learner_rollouts, -452.0505753, 20485.61041, 1000]
    - [learner_rollouts, -340.5602512, 32496.94072, 1000]
    - [learner_rollouts, -391.2810462, 23270.67167, 1000]
    - [learner_rollouts, -249.9746441, 31523.06292, 1000]
    - [learner_rollouts, 73.93705348, 59600.83634, 1000]
    - [learner_rollouts, -408.655426, 26175.88779, 1000]
    - [learner_rollouts, -402.2591435, 13375.02066, 1000]
    - [learner_rollouts, -138.1368291, 31633.41984, 1000]
    - [learner_rollouts, 16.41820203, 59074.49526, 1000]
    - [learner_rollouts, 16.45396832, 53447.10333, 1000]
    - [learner_rollouts, -1560.167489, 38697.2298, 1000]
wasserstein:
  w1: 1.455939329
  w2: 1.514733526
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 45.1704491
