# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_target_entropy_-16/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_target_entropy_-16/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.657*ankle_3_vel + 0.4652*ankle_4_vel - 311.1*ankle_3_vel^2 + 47.93*ankle_3_vel*ankle_4_vel - 17.2*ankle_3_vel^2*ankle_4_vel - 24.35*ankle_1 + 0.09362*torso_vz + 0.6594*torso_wx + 10.7*ankle_1*torso_vz + 12.33*ankle_1*torso_wx + 150*torso_vz*torso_wx + 454.9*ankle_1*torso_vz*torso_wx + 162*torso_z + 0.05011*torso_z*torso_vz + 2.838*torso_z*torso_wx + 427.6*torso_z*torso_vz*torso_wx + 4.378*hip_2 + 163.3*torso_vx - 8.087*hip_2*torso_vx - 12.97*torso_z*ankle_4_vel + 1.219*torso_qy*hip_1_vel^2 - 33.94*torso_qx*ankle_2_vel*hip_3_vel + 7.807*torso_qz*hip_2*ankle_4 - 6.342*torso_qz^2*hip_4 - 32.62*torso_qx*hip_3_vel*ankle_4_vel - 2.98*torso_qz*hip_4*ankle_4 + 0.168*torso_qw*hip_4*ankle_4 + 4.694*torso_qw*hip_2*ankle_4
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_target_entropy_-16/policy.bin
  pooled:
    episodes: 5
    return_mean: -334.1732511
    return_std: 564.552161
    mean_x_velocity: 0.009217576119
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -334.1732511
        return_std: 564.552161
        mean_x_velocity: 0.009217576119
        mean_length: 1000
        returns: [19.44053792, -216.3283285, 368.2293671, -1290.103188, -552.104644]
        x_velocities: [-0.005644026648, 0.03207460258, 0.06860516729, 0.02952158048, -0.0784694431]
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
return_ratio: -0.08185249546
learned_return_gap: 52397.64843
correlation:
  pearson: 0.9320826197
  pearson_without_learner: 0.9896529949
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 122328.3599, 1000]
    - [expert_policy_rollouts, 4069.085201, 115130.1593, 1000]
    - [expert_policy_rollouts, 4466.268593, 117258.7135, 1000]
    - [expert_policy_rollouts, 4616.9704, 123556.6036, 1000]
    - [expert_policy_rollouts, 4462.268195, 118213.7839, 1000]
    - [expert_policy_rollouts, 4257.440553, 116954.2088, 1000]
    - [expert_policy_rollouts, 4619.037987, 122102.8735, 1000]
    - [expert_policy_rollouts, 4612.49619, 122006.0607, 1000]
    - [expert_policy_rollouts, 4530.145487, 120689.7169, 1000]
    - [expert_policy_rollouts, 4289.379547, 116821.6961, 1000]
    - [expert_policy_rollouts, 4484.455314, 119040.8254, 1000]
    - [expert_policy_rollouts, 4718.360772, 122648.1405, 1000]
    - [expert_policy_rollouts, 1652.869029, 53495.9167, 1000]
    - [expert_policy_rollouts, 4364.07619, 119134.0332, 1000]
    - [expert_policy_rollouts, 4312.233515, 118643.9405, 1000]
    - [expert_policy_rollouts, 4344.440161, 118223.5655, 1000]
    - [expert_policy_rollouts, 4411.372583, 119154.7517, 1000]
    - [expert_policy_rollouts, 4643.455105, 121658.1821, 1000]
    - [expert_policy_rollouts, 4459.851667, 119776.8836, 1000]
    - [expert_policy_rollouts, 4601.949527, 119290.9665, 1000]
    - [expert_policy_rollouts, 4441.343103, 116274.8637, 1000]
    - [expert_policy_rollouts, 1277.101644, 41577.32493, 1000]
    - [expert_policy_rollouts, 4156.022265, 115494.5499, 1000]
    - [expert_policy_rollouts, 3389.34695, 91512.54021, 1000]
    - [expert_policy_rollouts, 4432.937146, 118874.9655, 1000]
    - [expert_policy_rollouts, 4652.391334, 120763.002, 1000]
    - [expert_policy_rollouts, 1010.821529, 36143.59444, 1000]
    - [expert_policy_rollouts, 4433.250959, 118140.2738, 1000]
    - [expert_policy_rollouts, 4094.084297, 114192.3857, 1000]
    - [expert_policy_rollouts, 444.3483421, 37445.34648, 1000]
    - [expert_policy_rollouts, 4540.199873, 121019.0644, 1000]
    - [expert_policy_rollouts, 4416.78171, 117330.3854, 1000]
    - [expert_policy_rollouts, 4461.865316, 119712.1182, 1000]
    - [expert_policy_rollouts, 4540.590248, 120520.2837, 1000]
    - [expert_policy_rollouts, 4449.174856, 119632.9985, 1000]
    - [expert_policy_rollouts, 4448.870466, 119650.0293, 1000]
    - [expert_policy_rollouts, 4274.71491, 116616.9121, 1000]
    - [expert_policy_rollouts, 4430.16955, 119687.9559, 1000]
    - [expert_policy_rollouts, 4200.811188, 114920.9399, 1000]
    - [expert_policy_rollouts, 4451.323994, 120240.7976, 1000]
    - [expert_policy_rollouts, 4276.818287, 117899.7783, 1000]
    - [expert_policy_rollouts, 4401.359936, 117713.4143, 1000]
    - [expert_policy_rollouts, 4199.009764, 114703.6472, 1000]
    - [expert_policy_rollouts, 4623.23815, 120913.7581, 1000]
    - [expert_policy_rollouts, 4536.825867, 120449.9425, 1000]
    - [expert_policy_rollouts, 4462.352222, 118721.6581, 1000]
    - [expert_policy_rollouts, 4524.842645, 118360.8899, 1000]
    - [expert_policy_rollouts, 4264.799302, 115814.8207, 1000]
    - [expert_policy_rollouts, 2949.879662, 80939.0018, 1000]
    - [expert_policy_rollouts, 4414.216822, 119441.9975, 1000]
    - [non_expert_demos, 560.291428, 53207.77654, 1000]
    - [non_expert_demos, 851.0480317, 53614.08536, 1000]
    - [non_expert_demos, 295.8808268, 53181.39912, 1000]
    - [non_expert_demos, 841.5335258, 53480.23065, 1000]
    - [non_expert_demos, 851.8970256, 53369.32957, 1000]
    - [non_expert_demos, 852.7809493, 53713.95529, 1000]
    - [non_expert_demos, 451.744037, 53872.74355, 1000]
    - [non_expert_demos, 824.6002671, 53537.96945, 1000]
    - [non_expert_demos, 842.6573053, 53877.38861, 1000]
    - [non_expert_demos, 825.3701471, 52994.75976, 1000]
    - [non_expert_demos, 839.8825528, 53295.31782, 1000]
    - [non_expert_demos, 813.6113791, 52892.60604, 1000]
    - [non_expert_demos, 829.7060302, 53101.53552, 1000]
    - [non_expert_demos, 846.6551972, 53660.92247, 1000]
    - [non_expert_demos, 817.6618984, 53548.23567, 1000]
    - [non_expert_demos, 845.9031692, 53381.54298, 1000]
    - [non_expert_demos, 845.2692949, 53439.39528, 1000]
    - [non_expert_demos, 821.2874739, 53915.61577, 1000]
    - [non_expert_demos, 829.1927565, 53036.47713, 1000]
    - [non_expert_demos, 845.245289, 53520.01301, 1000]
    - [learner_rollouts, -175.2294141, 58896.93678, 1000]
    - [learner_rollouts, -408.0891464, 60167.19108, 1000]
    - [learner_rollouts, 100.1557149, 62882.84935, 1000]
    - [learner_rollouts, -904.9474528, 24063.84445, 1000]
    - [learner_rollouts, -1037.654838, 60003.09201, 1000]
    - [learner_rollouts, -603.415939, 59467.69325, 1000]
    - [learner_rollouts, 83.08536482, 52234.78966, 1000]
    - [learner_rollouts, -1290.897497, 60349.42315, 1000]
    - [learner_rollouts, -277.3540114, 25921.20985, 1000]
    - [learner_rollouts, 89.8834283, 60481.79032, 1000]
    - [learner_rollouts, -860.6440299, 37686.73952, 1000]
    - [learner_rollouts, -451.8923505, 59396.84016, 1000]
    - [learner_rollouts, -315.8905978, 27686.4887, 1000]
    - [learner_rollouts, -91.33786056, 59893.59969, 1000]
    - [learner_rollouts, -1281.932961, 59554.9931, 1000]
    - [learner_rollouts, 100.2431324, 62908.52776, 1000]
    - [learner_rollouts, -580.0537402, 63554.07416, 1000]
    - [learner_rollouts, -74.99261894, 59542.73485, 1000]
    - [learner_rollouts, 154.6114027, 60932.73412, 1000]
    - [learner_rollouts, -226.7990839, 57727.54624, 1000]
    - [learner_rollouts, -1445.640923, 34562.01582, 1000]
    - [learner_rollouts, -905.5326081, 25449.82069, 1000]
    - [learner_rollouts, 113.6449769, 59290.47278, 1000]
    - [learner_rollouts, -1230.853049, 27837.4066, 1000]
    - [learner_rollouts, 109.5078324, 62149.93369, 1000]
    - [learner_rollouts, -672.6111348, 61105.38286, 1000]
    - [learner_rollouts, 68.55011225, 62477.13302, 1000]
    - [learner_rollouts, 94.42126251, 61002.58127, 1000]
    - [learner_rollouts, 25.48711802, 62425.3887, 1000]
    - [learner_rollouts, 71.17502156, 64215.83797, 1000]
    - [learner_rollouts, -92.45003436, 58381.97645, 1000]
    - [learner_rollouts, 33.64500447, 61173.33697, 1000]
    - [learner_rollouts, 41.13029148, 63760.25409, 1000]
    - [learner_rollouts, -1329.5382, 36709.27692, 1000]
    - [learner_rollouts, -93.97526588, 59950.28107, 1000]
    - [learner_rollouts, -410.5525572, 60998.80147, 1000]
    - [learner_rollouts, -653.80616, 62204.58235, 1000]
    - [learner_rollouts, -387.1563557, 59647.04976, 1000]
    - [learner_rollouts, -201.600802, 59083.8965, 1000]
    - [learner_rollouts, -376.3497984, 59699.47446, 1000]
    - [learner_rollouts, 114.0935007, 62436.1875, 1000]
    - [learner_rollouts, -454.9250361, 59526.85865, 1000]
    - [learner_rollouts, -611.4481647, 58359.0756, 1000]
    - [learner_rollouts, -682.6731224, 59270.68795, 1000]
    - [learner_rollouts, -547.6064369, 61301.20897, 1000]
    - [learner_rollouts, 296.7523205, 47833.47929, 1000]
    - [learner_rollouts, -95.57944234, 60042.64607, 1000]
    - [learner_rollouts, -460.9199545, 23990.66001, 1000]
    - [learner_rollouts, -1528.933323, 40732.11314, 1000]
    - [learner_rollouts, -341.5735555, 59835.5038, 1000]
    - [learner_rollouts, -288.1516212, 61575.41721, 1000]
    - [learner_rollouts, -861.7314256, 21975.26827, 1000]
    - [learner_rollouts, -16.22657144, 62392.12945, 1000]
    - [learner_rollouts, 150.6053171, 62000.88432, 1000]
    - [learner_rollouts, -714.0534125, 32282.09699, 1000]
    - [learner_rollouts, -83.26353045, 59525.4226, 1000]
    - [learner_rollouts, -554.3332177, 22431.03564, 1000]
    - [learner_rollouts, -264.4892911, 58824.66241, 1000]
    - [learner_rollouts, -685.5526882, 60982.76202, 1000]
    - [learner_rollouts, -583.6349376, 61959.22301, 1000]
    - [learner_rollouts, -201.1596551, 47288.85033, 1000]
    - [learner_rollouts, -696.7818881, 62661.37447, 1000]
    - [learner_rollouts, 177.8753015, 51614.92368, 1000]
    - [learner_rollouts, -600.0753707, 63721.09682, 1000]
    - [learner_rollouts, -1506.668042, 27684.9023, 1000]
    - [learner_rollouts, 162.7337904, 57328.62907, 1000]
    - [learner_rollouts, -60.58229329, 59656.53359, 1000]
    - [learner_rollouts, -659.4484348, 61659.89835, 1000]
    - [learner_rollouts, 267.5909652, 48219.28827, 1000]
    - [learner_rollouts, -1366.017623, 25900.28186, 1000]
    - [learner_rollouts, 209.2750901, 60117.51495, 1000]
    - [learner_rollouts, -147.6415646, 60311.54593, 1000]
    - [learner_rollouts, -446.6613711, 60402.74543, 1000]
    - [learner_rollouts, 37.98829369, 62482.38575, 1000]
    - [learner_rollouts, -322.9510489, 21582.28164, 1000]
    - [learner_rollouts, -930.147013, 59370.60555, 1000]
    - [learner_rollouts, -1118.70405, 59423.84512, 1000]
    - [learner_rollouts, -796.1889365, 21446.86288, 1000]
    - [learner_rollouts, -475.4510509, 61114.91668, 1000]
    - [learner_rollouts, -730.1802143, 23805.24216, 1000]
wasserstein:
  w1: 1.691426852
  w2: 1.716860186
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 37.43690067
