# treward evaluate --reward runs/hc_airl_s0/discriminator.bin --policy runs/hc_airl_s0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 17-64-64-1, recovered reward g(s), 10754 parameters
reward_parameters: 10754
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
  policy_file: runs/hc_airl_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -311.2916337
    return_std: 1.911919289
    mean_x_velocity: 0.01843662112
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -311.2916337
        return_std: 1.911919289
        mean_x_velocity: 0.01843662112
        mean_length: 1000
        returns: [-313.0153705, -312.2699996, -313.1241068, -309.6199809, -308.4287108]
        x_velocities: [0.01652598287, 0.01580089533, 0.01851509633, 0.0200432385, 0.02129789254]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 5
    return_mean: 5260.102588
    return_std: 101.4110048
    mean_x_velocity: 5.664724872
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5260.102588
        return_std: 101.4110048
        mean_x_velocity: 5.664724872
        mean_length: 1000
        returns: [5370.042553, 5143.602599, 5326.935645, 5328.654569, 5131.277573]
        x_velocities: [5.782355798, 5.547595691, 5.731279467, 5.728710643, 5.533682762]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: -0.05917899871
correlation:
  pearson: 0.433719897
  pearson_without_learner: 0.9986468813
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 8889.703242, 1000]
    - [expert_policy_rollouts, 5306.190186, 9529.18919, 1000]
    - [expert_policy_rollouts, 5278.266894, 9708.835138, 1000]
    - [expert_policy_rollouts, 5289.237166, 9847.927714, 1000]
    - [expert_policy_rollouts, 5317.234586, 10184.62436, 1000]
    - [expert_policy_rollouts, 5295.697117, 10181.85151, 1000]
    - [expert_policy_rollouts, 5280.064495, 9636.819633, 1000]
    - [expert_policy_rollouts, 5195.109626, 9302.878136, 1000]
    - [expert_policy_rollouts, 5286.812342, 9875.509574, 1000]
    - [expert_policy_rollouts, 5168.657179, 8789.2925, 1000]
    - [expert_policy_rollouts, 5225.300539, 9715.44561, 1000]
    - [expert_policy_rollouts, 5264.485501, 9564.160145, 1000]
    - [expert_policy_rollouts, 5314.265324, 9944.548136, 1000]
    - [expert_policy_rollouts, 5262.925005, 9805.700839, 1000]
    - [expert_policy_rollouts, 5243.367916, 9319.945806, 1000]
    - [expert_policy_rollouts, 5316.509326, 9947.99684, 1000]
    - [expert_policy_rollouts, 5313.257801, 10125.85303, 1000]
    - [expert_policy_rollouts, 5312.836186, 9686.231842, 1000]
    - [expert_policy_rollouts, 5296.165388, 10019.0724, 1000]
    - [expert_policy_rollouts, 5221.650454, 9712.638994, 1000]
    - [expert_policy_rollouts, 5304.250631, 10344.04877, 1000]
    - [expert_policy_rollouts, 5336.449396, 10272.72034, 1000]
    - [expert_policy_rollouts, 5354.515982, 10694.07979, 1000]
    - [expert_policy_rollouts, 5252.57395, 9504.906784, 1000]
    - [expert_policy_rollouts, 5168.702374, 9004.18183, 1000]
    - [expert_policy_rollouts, 5190.24278, 9012.31266, 1000]
    - [expert_policy_rollouts, 5141.616356, 8928.728758, 1000]
    - [expert_policy_rollouts, 5247.755739, 9378.047091, 1000]
    - [expert_policy_rollouts, 5309.388735, 10073.72449, 1000]
    - [expert_policy_rollouts, 5077.423717, 7813.973682, 1000]
    - [expert_policy_rollouts, 5157.361586, 9020.992163, 1000]
    - [expert_policy_rollouts, 5283.078346, 9601.352362, 1000]
    - [expert_policy_rollouts, 5244.460619, 9564.601643, 1000]
    - [expert_policy_rollouts, 5291.260235, 9692.052643, 1000]
    - [expert_policy_rollouts, 5324.267012, 10271.44174, 1000]
    - [expert_policy_rollouts, 5251.785721, 9552.801781, 1000]
    - [expert_policy_rollouts, 5142.360501, 8771.422571, 1000]
    - [expert_policy_rollouts, 5312.519021, 10079.2257, 1000]
    - [expert_policy_rollouts, 5200.854437, 9362.049748, 1000]
    - [expert_policy_rollouts, 5230.06777, 9380.619164, 1000]
    - [expert_policy_rollouts, 5107.340802, 8549.823046, 1000]
    - [expert_policy_rollouts, 5261.05288, 9711.252855, 1000]
    - [expert_policy_rollouts, 5337.75069, 10139.17181, 1000]
    - [expert_policy_rollouts, 5243.775144, 9311.242256, 1000]
    - [expert_policy_rollouts, 5273.006623, 9924.097105, 1000]
    - [expert_policy_rollouts, 5313.206934, 10095.00567, 1000]
    - [expert_policy_rollouts, 5329.450493, 10168.18471, 1000]
    - [expert_policy_rollouts, 5283.946638, 9618.270959, 1000]
    - [expert_policy_rollouts, 5348.098479, 10545.41157, 1000]
    - [expert_policy_rollouts, 5249.163321, 9758.070508, 1000]
    - [non_expert_demos, 2174.461132, -18293.45834, 1000]
    - [non_expert_demos, 2238.504833, -19146.86344, 1000]
    - [non_expert_demos, 2381.159331, -17502.3115, 1000]
    - [non_expert_demos, 2290.359535, -19511.93313, 1000]
    - [non_expert_demos, 2030.073683, -17531.04381, 1000]
    - [non_expert_demos, 2463.701224, -17335.493, 1000]
    - [non_expert_demos, 2285.122749, -17813.75965, 1000]
    - [non_expert_demos, 2283.553456, -18663.76936, 1000]
    - [non_expert_demos, 2126.655732, -17906.86548, 1000]
    - [non_expert_demos, 2286.56797, -17625.17622, 1000]
    - [non_expert_demos, 2312.804213, -18097.61774, 1000]
    - [non_expert_demos, 2064.029238, -17514.81599, 1000]
    - [non_expert_demos, 2453.879998, -16693.86194, 1000]
    - [non_expert_demos, 1957.985227, -19019.96522, 1000]
    - [non_expert_demos, 2253.091117, -18786.46468, 1000]
    - [non_expert_demos, 2369.583829, -16371.80737, 1000]
    - [non_expert_demos, 2397.543881, -17383.21212, 1000]
    - [non_expert_demos, 2465.650439, -15930.15124, 1000]
    - [non_expert_demos, 2194.465919, -17355.70581, 1000]
    - [non_expert_demos, 2262.963228, -18470.42122, 1000]
    - [learner_rollouts, -318.4287042, 523.1081786, 1000]
    - [learner_rollouts, -310.8508787, 407.5752169, 1000]
    - [learner_rollouts, -306.0774648, 536.114782, 1000]
    - [learner_rollouts, -313.3663339, 529.5224342, 1000]
    - [learner_rollouts, -315.1274886, 589.6267377, 1000]
    - [learner_rollouts, -323.620682, 529.8365085, 1000]
    - [learner_rollouts, -301.2785718, 542.3778105, 1000]
    - [learner_rollouts, -318.7609245, 567.4781962, 1000]
    - [learner_rollouts, -310.9299583, 531.9874668, 1000]
    - [learner_rollouts, -321.6003161, 439.9248952, 1000]
    - [learner_rollouts, -321.8423319, 485.362013, 1000]
    - [learner_rollouts, -310.0195784, 412.6549874, 1000]
    - [learner_rollouts, -309.8849055, 487.9831246, 1000]
    - [learner_rollouts, -319.7099391, 475.0576432, 1000]
    - [learner_rollouts, -313.498528, 565.5979857, 1000]
    - [learner_rollouts, -301.5705064, 441.9928925, 1000]
    - [learner_rollouts, -316.4746983, 530.7003755, 1000]
    - [learner_rollouts, -313.227667, 497.911433, 1000]
    - [learner_rollouts, -310.0279144, 527.628808, 1000]
    - [learner_rollouts, -318.4481032, 546.2121043, 1000]
    - [learner_rollouts, -313.8839996, 525.0707173, 1000]
    - [learner_rollouts, -313.1748312, 512.3439042, 1000]
    - [learner_rollouts, -308.852937, 502.0147094, 1000]
    - [learner_rollouts, -309.1716813, 608.7529011, 1000]
    - [learner_rollouts, -312.2704065, 486.3239083, 1000]
    - [learner_rollouts, -321.5470756, 549.0005316, 1000]
    - [learner_rollouts, -328.2703885, 526.305923, 1000]
    - [learner_rollouts, -316.1562311, 544.7894331, 1000]
    - [learner_rollouts, -313.5021886, 513.0634559, 1000]
    - [learner_rollouts, -311.9973003, 525.8946755, 1000]
    - [learner_rollouts, -306.7584533, 584.6381024, 1000]
    - [learner_rollouts, -315.7913424, 530.0216564, 1000]
    - [learner_rollouts, -310.5289908, 471.6816795, 1000]
    - [learner_rollouts, -307.369697, 381.3404989, 1000]
    - [learner_rollouts, -315.3400147, 503.5015374, 1000]
    - [learner_rollouts, -318.5123763, 597.1527908, 1000]
    - [learner_rollouts, -336.7695363, 647.0308975, 1000]
    - [learner_rollouts, -309.4772909, 498.575168, 1000]
    - [learner_rollouts, -297.6495486, 307.0330411, 1000]
    - [learner_rollouts, -325.3657148, 459.0099579, 1000]
    - [learner_rollouts, -307.1132157, 450.4625659, 1000]
    - [learner_rollouts, -315.4337429, 666.1595673, 1000]
    - [learner_rollouts, -319.3428121, 555.1985017, 1000]
    - [learner_rollouts, -321.7986344, 551.8314117, 1000]
    - [learner_rollouts, -307.9054326, 499.0875907, 1000]
    - [learner_rollouts, -312.4825883, 494.7101258, 1000]
    - [learner_rollouts, -324.4742524, 555.0391945, 1000]
    - [learner_rollouts, -314.6822064, 472.196464, 1000]
    - [learner_rollouts, -313.0345192, 492.7600072, 1000]
    - [learner_rollouts, -327.9579021, 492.6064124, 1000]
    - [learner_rollouts, -311.7744541, 558.2844324, 1000]
    - [learner_rollouts, -313.2546935, 572.1301535, 1000]
    - [learner_rollouts, -318.3398542, 540.3688346, 1000]
    - [learner_rollouts, -308.345762, 475.0351785, 1000]
    - [learner_rollouts, -311.4123944, 593.4457474, 1000]
    - [learner_rollouts, -315.4798685, 497.2372518, 1000]
    - [learner_rollouts, -307.1361181, 559.6620853, 1000]
    - [learner_rollouts, -309.0485158, 424.321507, 1000]
    - [learner_rollouts, -302.1653415, 502.8514366, 1000]
    - [learner_rollouts, -315.2515115, 485.2231453, 1000]
    - [learner_rollouts, -323.4100071, 550.1756253, 1000]
    - [learner_rollouts, -303.8042228, 475.279747, 1000]
    - [learner_rollouts, -311.1349861, 551.2178444, 1000]
    - [learner_rollouts, -311.3533536, 563.1667248, 1000]
    - [learner_rollouts, -314.8556509, 443.3577965, 1000]
    - [learner_rollouts, -314.9792246, 580.1307344, 1000]
    - [learner_rollouts, -322.334892, 501.2367883, 1000]
    - [learner_rollouts, -315.9443414, 648.0305715, 1000]
    - [learner_rollouts, -306.173944, 594.6393739, 1000]
    - [learner_rollouts, -302.8928435, 359.9854234, 1000]
    - [learner_rollouts, -319.3908047, 523.4427556, 1000]
    - [learner_rollouts, -322.6806836, 589.7125724, 1000]
    - [learner_rollouts, -321.7690892, 447.1090797, 1000]
    - [learner_rollouts, -317.623022, 580.4032409, 1000]
    - [learner_rollouts, -318.0979812, 548.7838493, 1000]
    - [learner_rollouts, -304.8876757, 414.3529334, 1000]
    - [learner_rollouts, -325.8622291, 552.5191741, 1000]
    - [learner_rollouts, -319.8581151, 568.100477, 1000]
    - [learner_rollouts, -310.460866, 554.0598119, 1000]
    - [learner_rollouts, -318.597787, 499.5833395, 1000]
wasserstein:
  w1: 7.990387052
  w2: 8.037329375
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 9.088644956
