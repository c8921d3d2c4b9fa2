# treward evaluate --reward runs/ant_lr005_s0/reward.yaml --policy runs/ant_lr005_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -1.244*ankle_3_vel + 0.1432*ankle_4_vel - 61.62*ankle_3_vel^2 + 18.45*ankle_3_vel*ankle_4_vel - 9.204*ankle_3_vel^2*ankle_4_vel - 3.181*ankle_1 + 0.01863*torso_vz + 0.09415*torso_wx + 2.619*ankle_1*torso_vz + 2.932*ankle_1*torso_wx + 37.97*torso_vz*torso_wx + 113.8*ankle_1*torso_vz*torso_wx + 28.11*torso_z + 0.007008*torso_z*torso_vz + 0.4271*torso_z*torso_wx + 107.7*torso_z*torso_vz*torso_wx + 1.016*hip_2 + 42.39*torso_vx - 2.165*hip_2*torso_vx - 3.322*torso_z*ankle_4_vel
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
  policy_file: runs/ant_lr005_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -756.2749079
    return_std: 423.8450973
    mean_x_velocity: 0.1304785658
    mean_length: 889.0333333
  std_of_seed_means: 138.081467
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -579.8486515
        return_std: 432.7669247
        mean_x_velocity: 0.1700602176
        mean_length: 757.3
        returns: [-865.813947, -951.4584032, -442.2946671, -491.7327253, -1509.432629, -57.41687428, -753.598965, -178.8277673, -38.25751656, -509.6530201]
        x_velocities: [0.1059899906, 0.1521286904, 0.1290151013, 0.0338295085, -0.004046101331, 0.2413686114, 0.1190406831, 0.5382525985, 0.3854381196, -0.0004150258447]
        lengths: [1000, 1000, 1000, 1000, 1000, 70, 1000, 424, 79, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -916.9798931
        return_std: 367.0344833
        mean_x_velocity: 0.09340693905
        mean_length: 1000
        returns: [-801.4037844, -1119.561141, -472.8106851, -1473.715145, -862.8614322, -812.2063813, -1529.102142, -1107.689452, -446.3357615, -544.1130058]
        x_velocities: [0.1703488749, 0.01367255659, 0.1487578205, 0.08551835314, 0.1035510402, 0.01245075929, 0.01795368628, 0.0347455154, 0.1746659324, 0.1724048519]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -771.9961791
        return_std: 399.666113
        mean_x_velocity: 0.1279685406
        mean_length: 909.8
        returns: [-1533.021547, -1111.026212, -1009.307512, -890.2994403, -459.0397282, -852.6174186, -468.436903, -526.6524267, -852.3352707, -17.22533307]
        x_velocities: [-0.022758834, 0.08677639737, 0.07118652645, 0.02592845889, 0.01012425302, 0.05207950096, 0.02956080652, 0.04560352934, 0.1431182143, 0.8380665534]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 98]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3971.786667
    return_std: 1260.802853
    mean_x_velocity: 4.44235724
    mean_length: 893.8333333
  std_of_seed_means: 177.3782882
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4123.129095
        return_std: 1295.192082
        mean_x_velocity: 4.542206494
        mean_length: 907.4
        returns: [4673.239951, 4418.721293, 4502.436824, 4494.263598, 4424.756253, 4491.066021, 4686.64126, 251.8876908, 4521.057298, 4767.220759]
        x_velocities: [4.766360795, 4.505217154, 4.59977049, 4.591398772, 4.526891506, 4.609735861, 4.786866448, 3.516068366, 4.633664397, 4.886091151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 74, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4069.367258
        return_std: 1326.044512
        mean_x_velocity: 4.408859417
        mean_length: 904.6
        returns: [4627.932662, 4294.048028, 4675.897827, 4554.978623, 4246.858779, 4607.629445, 4489.296593, 4525.95675, 110.7462966, 4560.32758]
        x_velocities: [4.755110561, 4.432256646, 4.787821658, 4.659059517, 4.36442976, 4.717197077, 4.580733726, 4.659234692, 2.470566588, 4.662183942]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3722.863648
        return_std: 1112.908692
        mean_x_velocity: 4.376005811
        mean_length: 869.5
        returns: [4353.910998, 2232.39073, 1672.717601, 4604.761616, 4699.860615, 4577.386687, 2943.9527, 2877.836417, 4881.114456, 4384.704665]
        x_velocities: [4.468562544, 1.948925682, 4.604459881, 4.697922397, 4.786643065, 4.699393628, 4.557434541, 4.51137744, 4.992246964, 4.493091964]
        lengths: [1000, 1000, 374, 1000, 1000, 1000, 665, 656, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: -0.1852422007
correlation:
  pearson: 0.9223066439
  pearson_without_learner: 0.992674351
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 26787.86197, 1000]
    - [expert_policy_rollouts, 4618.571769, 27136.64201, 1000]
    - [expert_policy_rollouts, 4713.150117, 27558.33986, 1000]
    - [expert_policy_rollouts, 4584.819919, 26682.49662, 1000]
    - [expert_policy_rollouts, 3115.990905, 19933.18666, 1000]
    - [expert_policy_rollouts, 4323.493769, 26153.86037, 1000]
    - [expert_policy_rollouts, 1426.172141, 8601.698601, 344]
    - [expert_policy_rollouts, 4687.118011, 27127.13134, 1000]
    - [expert_policy_rollouts, 4526.001707, 26894.14438, 1000]
    - [expert_policy_rollouts, 4421.071121, 26665.51471, 1000]
    - [expert_policy_rollouts, 4721.75916, 27478.04011, 1000]
    - [expert_policy_rollouts, 4462.975749, 26600.0934, 1000]
    - [expert_policy_rollouts, 4487.33758, 26531.58392, 1000]
    - [expert_policy_rollouts, 4743.405292, 27529.02066, 1000]
    - [expert_policy_rollouts, 1663.398642, 10349.62346, 415]
    - [expert_policy_rollouts, 4503.060514, 26539.99668, 1000]
    - [expert_policy_rollouts, 4874.589955, 28271.54508, 1000]
    - [expert_policy_rollouts, 4596.771937, 27151.76292, 1000]
    - [expert_policy_rollouts, 4438.499485, 26938.94959, 1000]
    - [expert_policy_rollouts, 4386.935092, 26179.62259, 1000]
    - [expert_policy_rollouts, 4715.277705, 27444.46529, 1000]
    - [expert_policy_rollouts, 4710.338422, 27427.26092, 1000]
    - [expert_policy_rollouts, 4475.328624, 26495.7601, 1000]
    - [expert_policy_rollouts, 4564.392425, 26861.06263, 1000]
    - [expert_policy_rollouts, 4239.173107, 25256.74722, 1000]
    - [expert_policy_rollouts, 4559.725431, 26999.6364, 1000]
    - [expert_policy_rollouts, 4430.643557, 26543.24199, 1000]
    - [expert_policy_rollouts, 4546.42194, 26828.81494, 1000]
    - [expert_policy_rollouts, 4338.351627, 26215.99756, 1000]
    - [expert_policy_rollouts, 4547.180916, 27025.32334, 1000]
    - [expert_policy_rollouts, 4686.01603, 27576.9967, 1000]
    - [expert_policy_rollouts, 4269.014017, 25698.461, 1000]
    - [expert_policy_rollouts, 4401.10552, 26607.08246, 1000]
    - [expert_policy_rollouts, 4451.760018, 26417.71011, 1000]
    - [expert_policy_rollouts, 4457.259455, 26273.87448, 1000]
    - [expert_policy_rollouts, 4158.123039, 25514.34393, 1000]
    - [expert_policy_rollouts, 4537.628368, 26596.62667, 1000]
    - [expert_policy_rollouts, 4385.821469, 26247.11363, 1000]
    - [expert_policy_rollouts, 4428.636578, 26613.60654, 1000]
    - [expert_policy_rollouts, 4426.368508, 26628.23766, 1000]
    - [expert_policy_rollouts, 4567.278251, 26920.0892, 1000]
    - [expert_policy_rollouts, 4564.998239, 26735.35711, 1000]
    - [expert_policy_rollouts, 4654.572562, 27322.01055, 1000]
    - [expert_policy_rollouts, 1063.799356, 6456.800847, 252]
    - [expert_policy_rollouts, 2925.405078, 17248.90494, 1000]
    - [expert_policy_rollouts, 4642.035398, 26807.59604, 1000]
    - [expert_policy_rollouts, 4451.679536, 26585.06104, 1000]
    - [expert_policy_rollouts, 4328.118637, 26099.14847, 1000]
    - [expert_policy_rollouts, 4492.387946, 26642.49862, 1000]
    - [expert_policy_rollouts, 4689.797765, 27399.15979, 1000]
    - [non_expert_demos, 560.291428, 9913.492718, 1000]
    - [non_expert_demos, 851.0480317, 9934.054702, 1000]
    - [non_expert_demos, 295.8808268, 9884.451222, 1000]
    - [non_expert_demos, 841.5335258, 9921.093358, 1000]
    - [non_expert_demos, 851.8970256, 9961.296621, 1000]
    - [non_expert_demos, 852.7809493, 9964.374112, 1000]
    - [non_expert_demos, 451.744037, 10033.19431, 1000]
    - [non_expert_demos, 824.6002671, 9982.441598, 1000]
    - [non_expert_demos, 842.6573053, 9980.470998, 1000]
    - [non_expert_demos, 825.3701471, 9929.864053, 1000]
    - [non_expert_demos, 839.8825528, 9977.003441, 1000]
    - [non_expert_demos, 813.6113791, 9915.006294, 1000]
    - [non_expert_demos, 829.7060302, 9927.556182, 1000]
    - [non_expert_demos, 846.6551972, 9936.66817, 1000]
    - [non_expert_demos, 817.6618984, 9950.738477, 1000]
    - [non_expert_demos, 845.9031692, 9986.991339, 1000]
    - [non_expert_demos, 845.2692949, 9911.26358, 1000]
    - [non_expert_demos, 821.2874739, 9913.608378, 1000]
    - [non_expert_demos, 829.1927565, 9890.963978, 1000]
    - [non_expert_demos, 845.245289, 9928.899079, 1000]
    - [learner_rollouts, -1264.520899, 10298.51968, 1000]
    - [learner_rollouts, -958.3777049, 10262.37568, 1000]
    - [learner_rollouts, -587.4405745, 11023.61152, 1000]
    - [learner_rollouts, -521.9630508, 10647.76165, 1000]
    - [learner_rollouts, -422.5154044, 11167.25362, 1000]
    - [learner_rollouts, -910.1582234, 10893.11345, 1000]
    - [learner_rollouts, -12.98710567, 1162.954335, 71]
    - [learner_rollouts, -1036.628768, 10950.0582, 1000]
    - [learner_rollouts, -821.8060968, 10141.84844, 1000]
    - [learner_rollouts, -56.30011043, 1832.033847, 122]
    - [learner_rollouts, -622.4812543, 10689.92364, 1000]
    - [learner_rollouts, -610.5730003, 11088.57677, 1000]
    - [learner_rollouts, -400.2716339, 10085.03202, 1000]
    - [learner_rollouts, -90.28411484, 2293.977976, 154]
    - [learner_rollouts, -12.72493395, 203.4242183, 14]
    - [learner_rollouts, -584.2602346, 12158.43619, 1000]
    - [learner_rollouts, -539.5512669, 11084.18069, 1000]
    - [learner_rollouts, -938.4431036, 11186.44578, 1000]
    - [learner_rollouts, -1086.765799, 6255.843902, 1000]
    - [learner_rollouts, -836.8351096, 11378.76887, 1000]
    - [learner_rollouts, -938.8482326, 11068.88142, 1000]
    - [learner_rollouts, -685.9511655, 10101.94224, 1000]
    - [learner_rollouts, -1134.612765, 10473.50408, 1000]
    - [learner_rollouts, -623.7933509, 10995.09616, 1000]
    - [learner_rollouts, -540.2637353, 11089.3612, 1000]
    - [learner_rollouts, -436.8617459, 10471.90018, 1000]
    - [learner_rollouts, -770.3603173, 11764.68267, 1000]
    - [learner_rollouts, -873.5931497, 10559.24553, 1000]
    - [learner_rollouts, -121.4210522, 10323.59844, 1000]
    - [learner_rollouts, -1214.611441, 7952.066309, 1000]
    - [learner_rollouts, -1330.334795, 4886.969119, 1000]
    - [learner_rollouts, -1128.288154, 6522.574245, 1000]
    - [learner_rollouts, -654.912784, 11154.84913, 1000]
    - [learner_rollouts, -761.8481547, 11352.80011, 1000]
    - [learner_rollouts, -468.3239663, 11231.26927, 1000]
    - [learner_rollouts, -878.7390421, 11285.71541, 1000]
    - [learner_rollouts, -900.5603035, 11117.24682, 1000]
    - [learner_rollouts, -630.4468512, 11120.39414, 1000]
    - [learner_rollouts, -569.1546412, 11138.95979, 1000]
    - [learner_rollouts, -1226.346739, 5161.22443, 1000]
    - [learner_rollouts, -591.4873379, 11107.53203, 1000]
    - [learner_rollouts, -398.1579011, 11339.77174, 1000]
    - [learner_rollouts, -886.643024, 10300.78859, 1000]
    - [learner_rollouts, -697.753063, 12625.77103, 1000]
    - [learner_rollouts, -668.5062237, 11309.30137, 1000]
    - [learner_rollouts, -53.33149789, 1465.135373, 92]
    - [learner_rollouts, -662.8461247, 11231.88634, 1000]
    - [learner_rollouts, -481.29104, 10628.5813, 1000]
    - [learner_rollouts, -2080.100416, 4970.596641, 1000]
    - [learner_rollouts, -477.5889843, 10258.66721, 1000]
    - [learner_rollouts, -568.4983744, 11022.6377, 1000]
    - [learner_rollouts, -523.7777552, 11693.19558, 1000]
    - [learner_rollouts, -503.0882032, 11041.49844, 1000]
    - [learner_rollouts, -1257.80045, 4822.988719, 1000]
    - [learner_rollouts, -409.4079112, 11732.05059, 1000]
    - [learner_rollouts, -506.0120588, 11379.6348, 1000]
    - [learner_rollouts, -824.397931, 12077.09113, 1000]
    - [learner_rollouts, -456.1445276, 10722.44369, 1000]
    - [learner_rollouts, -750.6734747, 10305.84909, 1000]
    - [learner_rollouts, -725.8980005, 10209.86202, 1000]
    - [learner_rollouts, -1621.828818, 5952.03296, 1000]
    - [learner_rollouts, -983.6722026, 10862.71843, 1000]
    - [learner_rollouts, -688.3620817, 11076.21143, 1000]
    - [learner_rollouts, -40.4501114, 764.711325, 54]
    - [learner_rollouts, -912.4728407, 11186.04163, 1000]
    - [learner_rollouts, -445.4241316, 10601.26632, 1000]
    - [learner_rollouts, -843.2302804, 10146.54268, 1000]
    - [learner_rollouts, -853.5352034, 10114.26389, 1000]
    - [learner_rollouts, -694.3315058, 10983.65396, 1000]
    - [learner_rollouts, -72.04519914, 1917.046647, 138]
    - [learner_rollouts, -371.4133028, 14313.32679, 1000]
    - [learner_rollouts, -586.9347643, 13334.80633, 1000]
    - [learner_rollouts, -941.4037627, 10163.06816, 1000]
    - [learner_rollouts, -1413.159935, 6135.865591, 1000]
    - [learner_rollouts, -462.706365, 12052.20799, 1000]
    - [learner_rollouts, -1680.152266, 7536.776858, 1000]
    - [learner_rollouts, -681.0010763, 11702.14128, 1000]
    - [learner_rollouts, -475.3796229, 9954.967024, 1000]
    - [learner_rollouts, -677.5883603, 11122.41216, 1000]
    - [learner_rollouts, -184.16582, 5422.929962, 380]
wasserstein:
  w1: 1.636696306
  w2: 1.654115689
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 26671
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 45.69325418
