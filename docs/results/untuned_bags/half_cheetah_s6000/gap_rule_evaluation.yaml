# treward evaluate --reward runs/half_cheetah_s6000/reward.yaml --policy runs/half_cheetah_s6000/policy.bin --bag bags/half_cheetah_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: -7.756*rootz - 0.5549*bthigh + 113.3*rootx_vel + 30.07*rootz*bthigh - 201.6*rootz*rootx_vel - 29.54*bthigh*rootx_vel + 128.3*rootz*bthigh*rootx_vel - 4.578*fshin + 55.46*rootz*fshin - 52.45*bthigh*fshin + 41.02*rootz*bthigh*fshin + 1.205*ffoot_vel
reward_parameters: 12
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
  policy_file: runs/half_cheetah_s6000/policy.bin
  pooled:
    episodes: 30
    return_mean: 4876.961328
    return_std: 68.93757307
    mean_x_velocity: 5.295263067
    mean_length: 1000
  std_of_seed_means: 14.36059826
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4865.61295
        return_std: 61.23476311
        mean_x_velocity: 5.283641793
        mean_length: 1000
        returns: [4876.613145, 4864.572746, 4888.717492, 4842.77125, 4763.432306, 4911.034262, 4810.143705, 4984.472558, 4914.058081, 4800.313953]
        x_velocities: [5.297603344, 5.280191044, 5.304784164, 5.262957791, 5.180217423, 5.331790619, 5.224007842, 5.405884348, 5.331353284, 5.217628073]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4897.2215
        return_std: 86.56373594
        mean_x_velocity: 5.316628724
        mean_length: 1000
        returns: [4918.478116, 4906.3795, 4862.270709, 4997.278658, 4881.787032, 4942.974756, 4716.384826, 5041.087743, 4811.048138, 4894.525524]
        x_velocities: [5.338912111, 5.322732046, 5.285671895, 5.419159793, 5.300003108, 5.362100084, 5.130623838, 5.461542159, 5.23008972, 5.315452485]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4868.049534
        return_std: 48.94394758
        mean_x_velocity: 5.285518685
        mean_length: 1000
        returns: [4922.832967, 4855.680371, 4793.035277, 4962.210606, 4875.514542, 4912.882165, 4815.287579, 4837.088016, 4848.226096, 4857.737716]
        x_velocities: [5.342390899, 5.273015205, 5.202928909, 5.38111202, 5.290105841, 5.331742843, 5.233527208, 5.254548329, 5.266335896, 5.279479695]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5638.136675
    return_std: 62.09803982
    mean_x_velocity: 6.056317088
    mean_length: 1000
  std_of_seed_means: 29.96361454
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5651.374388
        return_std: 56.24494592
        mean_x_velocity: 6.069762902
        mean_length: 1000
        returns: [5676.593811, 5643.318807, 5496.999396, 5622.574324, 5657.449815, 5700.364115, 5682.694881, 5687.123737, 5655.784072, 5690.840922]
        x_velocities: [6.095223524, 6.061172098, 5.914002176, 6.039285093, 6.080414131, 6.116858028, 6.101440383, 6.105378677, 6.074576736, 6.109278173]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5596.656673
        return_std: 41.47044008
        mean_x_velocity: 6.014246604
        mean_length: 1000
        returns: [5576.627735, 5612.168546, 5536.456805, 5562.307594, 5640.456278, 5586.047166, 5612.113418, 5664.252791, 5539.253869, 5636.882523]
        x_velocities: [5.990944153, 6.029763131, 5.954547227, 5.978321094, 6.062438574, 6.004288572, 6.028139615, 6.082491136, 5.959299591, 6.052232947]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5666.378965
        return_std: 63.18032699
        mean_x_velocity: 6.084941756
        mean_length: 1000
        returns: [5664.658684, 5593.942654, 5787.609218, 5549.674952, 5664.470317, 5666.862458, 5693.29053, 5699.941627, 5718.788679, 5624.550528]
        x_velocities: [6.085056786, 6.012900454, 6.206409823, 5.967540482, 6.08554525, 6.083151343, 6.110857548, 6.119938661, 6.13742603, 6.040591188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5245.605942
  return_std: 99.91324453
expert_reference: expert_demos
expert_return: 5245.605942
return_ratio: 0.929723159
learned_return_gap: 3249.292843
correlation:
  pearson: 0.997150547
  pearson_without_learner: 0.9986610339
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 59267.34197, 1000]
    - [expert_policy_rollouts, 5516.444315, 58267.6236, 1000]
    - [expert_policy_rollouts, 5705.221824, 60312.91268, 1000]
    - [expert_policy_rollouts, 5535.580375, 58617.58605, 1000]
    - [expert_policy_rollouts, 5693.466849, 60271.28818, 1000]
    - [expert_policy_rollouts, 5525.734575, 58729.649, 1000]
    - [expert_policy_rollouts, 5495.14379, 57291.50554, 1000]
    - [expert_policy_rollouts, 5663.237617, 59887.26455, 1000]
    - [expert_policy_rollouts, 5574.007402, 58087.84888, 1000]
    - [expert_policy_rollouts, 5575.568602, 58630.07293, 1000]
    - [expert_policy_rollouts, 5382.354018, 55744.31189, 1000]
    - [expert_policy_rollouts, 5637.947771, 59481.41728, 1000]
    - [expert_policy_rollouts, 5633.585168, 59404.92089, 1000]
    - [expert_policy_rollouts, 5714.946025, 60441.25591, 1000]
    - [expert_policy_rollouts, 5591.384995, 59380.42676, 1000]
    - [expert_policy_rollouts, 5620.163879, 59513.45727, 1000]
    - [expert_policy_rollouts, 5685.453349, 59905.7835, 1000]
    - [expert_policy_rollouts, 5700.89128, 60479.75374, 1000]
    - [expert_policy_rollouts, 5620.805973, 59480.84134, 1000]
    - [expert_policy_rollouts, 5675.758826, 60099.53357, 1000]
    - [expert_policy_rollouts, 5658.891706, 60202.37507, 1000]
    - [expert_policy_rollouts, 5682.468694, 60195.38019, 1000]
    - [expert_policy_rollouts, 5630.423941, 59613.62594, 1000]
    - [expert_policy_rollouts, 5615.643035, 59063.23808, 1000]
    - [expert_policy_rollouts, 5527.276105, 57898.06531, 1000]
    - [expert_policy_rollouts, 5542.543462, 58251.16782, 1000]
    - [expert_policy_rollouts, 5606.505707, 58721.86292, 1000]
    - [expert_policy_rollouts, 5593.955701, 59170.55139, 1000]
    - [expert_policy_rollouts, 5660.693622, 60104.23388, 1000]
    - [expert_policy_rollouts, 5607.383154, 59018.0401, 1000]
    - [expert_policy_rollouts, 5701.912259, 60582.50199, 1000]
    - [expert_policy_rollouts, 5587.315214, 58800.8954, 1000]
    - [expert_policy_rollouts, 5580.017276, 58898.19572, 1000]
    - [expert_policy_rollouts, 5577.410829, 58554.85334, 1000]
    - [expert_policy_rollouts, 5658.118261, 59192.3903, 1000]
    - [expert_policy_rollouts, 5626.344991, 59290.22769, 1000]
    - [expert_policy_rollouts, 5572.835391, 58562.19124, 1000]
    - [expert_policy_rollouts, 5649.156632, 59450.33009, 1000]
    - [expert_policy_rollouts, 5675.92379, 59810.28389, 1000]
    - [expert_policy_rollouts, 5651.796395, 60144.08004, 1000]
    - [expert_policy_rollouts, 5651.299773, 60034.37786, 1000]
    - [expert_policy_rollouts, 5563.935557, 58870.19884, 1000]
    - [expert_policy_rollouts, 5715.930951, 60515.71013, 1000]
    - [expert_policy_rollouts, 5585.651744, 58725.72437, 1000]
    - [expert_policy_rollouts, 5588.122432, 58478.37025, 1000]
    - [expert_policy_rollouts, 5644.324053, 60069.26123, 1000]
    - [expert_policy_rollouts, 5592.972003, 59097.99548, 1000]
    - [expert_policy_rollouts, 5644.175305, 60213.84588, 1000]
    - [expert_policy_rollouts, 5653.833459, 59907.09829, 1000]
    - [expert_policy_rollouts, 5665.017827, 59986.47161, 1000]
    - [non_expert_demos, 2171.148132, 5247.248855, 1000]
    - [non_expert_demos, 2174.225316, 5353.641789, 1000]
    - [non_expert_demos, 2008.584952, 3102.417388, 1000]
    - [non_expert_demos, 2151.377709, 5254.173933, 1000]
    - [non_expert_demos, 2475.883867, 9459.986201, 1000]
    - [non_expert_demos, 2172.230392, 5446.693459, 1000]
    - [non_expert_demos, 2229.531217, 6509.143709, 1000]
    - [non_expert_demos, 2037.43295, 3634.625341, 1000]
    - [non_expert_demos, 2098.004329, 4451.810925, 1000]
    - [non_expert_demos, 2168.754954, 5362.925372, 1000]
    - [non_expert_demos, 2401.300571, 8551.260906, 1000]
    - [non_expert_demos, 2579.145265, 11121.7232, 1000]
    - [non_expert_demos, 418.1852666, -33528.27837, 1000]
    - [non_expert_demos, 2166.77641, 5308.442676, 1000]
    - [non_expert_demos, 2237.998248, 6000.304387, 1000]
    - [non_expert_demos, 2194.140082, 5575.079245, 1000]
    - [non_expert_demos, 2395.443547, 8284.809059, 1000]
    - [non_expert_demos, 2247.880142, 6179.113209, 1000]
    - [non_expert_demos, 2220.51483, 5940.153569, 1000]
    - [non_expert_demos, 2076.035735, 4145.056943, 1000]
    - [learner_rollouts, 4958.408293, 50553.51116, 1000]
    - [learner_rollouts, 4911.493088, 50025.5557, 1000]
    - [learner_rollouts, 4880.86963, 49791.1233, 1000]
    - [learner_rollouts, 4979.853839, 51340.78071, 1000]
    - [learner_rollouts, 4814.929938, 48681.54224, 1000]
    - [learner_rollouts, 4790.752994, 48661.21704, 1000]
    - [learner_rollouts, 4901.863772, 50204.46644, 1000]
    - [learner_rollouts, 4871.619397, 49569.47467, 1000]
    - [learner_rollouts, 4838.402043, 49074.8854, 1000]
    - [learner_rollouts, 5014.33651, 51479.90519, 1000]
    - [learner_rollouts, 4890.486887, 49800.42295, 1000]
    - [learner_rollouts, 4858.38957, 49355.40679, 1000]
    - [learner_rollouts, 4923.910631, 50305.14632, 1000]
    - [learner_rollouts, 4856.465763, 49217.75614, 1000]
    - [learner_rollouts, 4962.781088, 50383.49914, 1000]
    - [learner_rollouts, 4958.689562, 50760.64633, 1000]
    - [learner_rollouts, 4970.993164, 50813.71174, 1000]
    - [learner_rollouts, 4870.059126, 49452.27751, 1000]
    - [learner_rollouts, 4929.755729, 50090.92054, 1000]
    - [learner_rollouts, 4903.030126, 50008.86254, 1000]
    - [learner_rollouts, 4796.063722, 48560.55479, 1000]
    - [learner_rollouts, 4896.450231, 49828.2908, 1000]
    - [learner_rollouts, 4999.001829, 51406.98374, 1000]
    - [learner_rollouts, 4915.508065, 50302.66253, 1000]
    - [learner_rollouts, 4953.598171, 50116.89559, 1000]
    - [learner_rollouts, 4807.245209, 48561.98282, 1000]
    - [learner_rollouts, 4974.893991, 50884.40769, 1000]
    - [learner_rollouts, 4867.800893, 49522.22893, 1000]
    - [learner_rollouts, 4819.476603, 49057.69147, 1000]
    - [learner_rollouts, 4942.910044, 50813.68254, 1000]
    - [learner_rollouts, 4708.657842, 47109.23302, 1000]
    - [learner_rollouts, 4982.907251, 51378.16459, 1000]
    - [learner_rollouts, 4911.791543, 50399.1433, 1000]
    - [learner_rollouts, 4940.720208, 50649.87836, 1000]
    - [learner_rollouts, 4867.668727, 49551.3148, 1000]
    - [learner_rollouts, 4942.462972, 50537.09286, 1000]
    - [learner_rollouts, 4901.089558, 50215.70125, 1000]
    - [learner_rollouts, 4840.543542, 49180.11353, 1000]
    - [learner_rollouts, 4902.696451, 49944.48897, 1000]
    - [learner_rollouts, 4910.588052, 50440.98201, 1000]
    - [learner_rollouts, 4906.824275, 49924.7767, 1000]
    - [learner_rollouts, 4784.713978, 48136.41852, 1000]
    - [learner_rollouts, 4943.668399, 50221.63195, 1000]
    - [learner_rollouts, 4999.473469, 51583.65169, 1000]
    - [learner_rollouts, 5029.441923, 51585.73709, 1000]
    - [learner_rollouts, 4965.586854, 50566.73154, 1000]
    - [learner_rollouts, 4961.927748, 50968.98893, 1000]
    - [learner_rollouts, 4883.621997, 49553.76258, 1000]
    - [learner_rollouts, 4845.531169, 49017.99564, 1000]
    - [learner_rollouts, 4910.868525, 50106.72596, 1000]
    - [learner_rollouts, 4897.622216, 49506.79033, 1000]
    - [learner_rollouts, 4956.758043, 50768.99072, 1000]
    - [learner_rollouts, 4935.682378, 50652.5517, 1000]
    - [learner_rollouts, 4954.150311, 50628.88474, 1000]
    - [learner_rollouts, 4955.529283, 50585.95873, 1000]
    - [learner_rollouts, 4908.233282, 49804.22129, 1000]
    - [learner_rollouts, 4890.833819, 49834.18258, 1000]
    - [learner_rollouts, 4907.747019, 49952.02464, 1000]
    - [learner_rollouts, 4995.803576, 51540.39807, 1000]
    - [learner_rollouts, 4943.267608, 50477.46206, 1000]
    - [learner_rollouts, 4874.023676, 49548.05862, 1000]
    - [learner_rollouts, 4751.744329, 47762.04197, 1000]
    - [learner_rollouts, 4986.581595, 51201.49259, 1000]
    - [learner_rollouts, 4857.508141, 49157.52875, 1000]
    - [learner_rollouts, 4934.821167, 50190.02323, 1000]
    - [learner_rollouts, 4954.986735, 50451.81365, 1000]
    - [learner_rollouts, 4916.244042, 50205.5308, 1000]
    - [learner_rollouts, 5056.20027, 51945.17712, 1000]
    - [learner_rollouts, 4938.549448, 50415.20219, 1000]
    - [learner_rollouts, 4891.210094, 49771.6629, 1000]
    - [learner_rollouts, 5029.815924, 51939.71764, 1000]
    - [learner_rollouts, 4837.562688, 49158.85313, 1000]
    - [learner_rollouts, 4903.943084, 50118.86911, 1000]
    - [learner_rollouts, 4936.801579, 50663.51471, 1000]
    - [learner_rollouts, 4872.055342, 49478.47787, 1000]
    - [learner_rollouts, 4964.446581, 51008.11052, 1000]
    - [learner_rollouts, 4914.316878, 50038.18845, 1000]
    - [learner_rollouts, 4977.586335, 51132.39774, 1000]
    - [learner_rollouts, 4817.603847, 48952.1489, 1000]
    - [learner_rollouts, 4853.705518, 49810.37862, 1000]
wasserstein:
  w1: 0.6726487892
  w2: 0.6997085152
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (largest gap ffoot 0.94 spreads, limit 2.00; demos against demos 0.04; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.9442468178
  largest_gap_state: ffoot
  mean_gap: 0.3755795843
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ffoot, 0.9442468178, 0.04973049797, 0.2577969108, 0.2235961307]
    - [rooty, 0.8456891534, -0.02800943081, 0.1274984524, 0.1838875442]
    - [ffoot_vel, 0.6321800307, 0.09967346955, 0.1750724438, 5.797947665]
    - [rootz, 0.5852655356, -0.07469595157, -0.04356694525, 0.05445796565]
    - [fshin_vel, 0.4119336827, 0.201619649, 0.4394662759, 15.52831372]
    - [fthigh, 0.3841547313, 0.4465162174, 0.353005543, 0.24353347]
    - [bshin, 0.3840031146, 0.1266498169, 0.009881395717, 0.3640340347]
    - [bthigh_vel, 0.347876499, 0.2749843597, -0.3127870962, 12.30251719]
    - [bshin_vel, 0.3211560369, -0.2361532016, 0.02148966252, 9.632695087]
    - [bthigh, 0.3069964016, 0.09414809973, 0.02011269722, 0.3904048913]
    - [rootx_vel, 0.2801977101, 5.316861951, 5.625556057, 1.237188479]
    - [bfoot, 0.2515248168, -0.009519592319, 0.0639508623, 0.3783800282]
    - [fshin, 0.2013361176, 0.04515168405, 0.01599063821, 0.4860967819]
    - [fthigh_vel, 0.162097624, 0.1540342113, -0.04189623873, 6.979001583]
    - [rooty_vel, 0.1423342273, -0.06719794648, -0.08931695671, 1.705039716]
    - [bfoot_vel, 0.1090145253, 0.6493185749, 0.2366800951, 11.4208552]
    - [rootz_vel, 0.07484590772, -0.05072810671, -0.07594766264, 0.6136630241]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap rootx_vel 2.53 spreads (limit 2.00); next rooty 1.17, rootz 1.04; demos against demos 0.04"
  largest_gap: 2.53092494
  largest_gap_state: rootx_vel
  mean_gap: 0.5565443071
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 20
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.53092494, 2.49432488, 5.625556057, 1.237188479]
    - [rooty, 1.168445781, 0.2081458077, 0.1274984524, 0.1838875442]
    - [rootz, 1.043152403, -0.02383639105, -0.04356694525, 0.05445796565]
    - [ffoot, 0.7776625644, 0.08413406894, 0.2577969108, 0.2235961307]
    - [fthigh, 0.6557606495, 0.1959254617, 0.353005543, 0.24353347]
    - [rootz_vel, 0.6368502872, -0.03049329734, -0.07594766264, 0.6136630241]
    - [fshin_vel, 0.3814080976, 0.1804612641, 0.4394662759, 15.52831372]
    - [bthigh, 0.3390489663, 0.1510277654, 0.02011269722, 0.3904048913]
    - [fshin, 0.338726551, -0.1321447629, 0.01599063821, 0.4860967819]
    - [ffoot_vel, 0.2924717686, -0.02960994514, 0.1750724438, 5.797947665]
    - [bthigh_vel, 0.2705505427, 0.03716949875, -0.3127870962, 12.30251719]
    - [fthigh_vel, 0.2593968332, -0.0161755397, -0.04189623873, 6.979001583]
    - [bfoot, 0.1912903944, 0.1343032715, 0.0639508623, 0.3783800282]
    - [bshin, 0.1850129159, 0.03433216021, 0.009881395717, 0.3640340347]
    - [bshin_vel, 0.157767831, -0.136851516, 0.02148966252, 9.632695087]
    - [rooty_vel, 0.1408545334, -0.03930075126, -0.08931695671, 1.705039716]
    - [bfoot_vel, 0.09192816256, 0.1714432868, 0.2366800951, 11.4208552]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap rootx_vel 0.33 spreads, limit 2.00; demos against demos 0.04; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.3292003508
  largest_gap_state: rootx_vel
  mean_gap: 0.07392845291
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.3292003508, 6.032838939, 5.625556057, 1.237188479]
    - [rootz, 0.09663531469, -0.04459960992, -0.04356694525, 0.05445796565]
    - [ffoot, 0.09356325474, 0.278139162, 0.2577969108, 0.2235961307]
    - [rooty, 0.07932561764, 0.1180417835, 0.1274984524, 0.1838875442]
    - [bfoot_vel, 0.06929499833, 0.3567911849, 0.2366800951, 11.4208552]
    - [fshin_vel, 0.06739958981, 0.4550554619, 0.4394662759, 15.52831372]
    - [fthigh_vel, 0.06609774102, 0.01097976699, -0.04189623873, 6.979001583]
    - [fshin, 0.06469939421, 0.01827346275, 0.01599063821, 0.4860967819]
    - [ffoot_vel, 0.06293180403, 0.3923800019, 0.1750724438, 5.797947665]
    - [bfoot, 0.05441212405, 0.0713872682, 0.0639508623, 0.3783800282]
    - [rootz_vel, 0.05127782216, -0.08228951371, -0.07594766264, 0.6136630241]
    - [bshin, 0.04677220865, 0.003581029598, 0.009881395717, 0.3640340347]
    - [bthigh_vel, 0.04429815961, -0.3857933418, -0.3127870962, 12.30251719]
    - [fthigh, 0.04348028035, 0.3497749071, 0.353005543, 0.24353347]
    - [bthigh, 0.0364175963, 0.01829646036, 0.02011269722, 0.3904048913]
    - [bshin_vel, 0.03369644622, 0.05321166881, 0.02148966252, 9.632695087]
    - [rooty_vel, 0.01728099689, -0.1049977697, -0.08931695671, 1.705039716]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 5.974066482
evaluated_run:
  directory: runs/half_cheetah_s6000
  state: done
  completed_iterations: 75
