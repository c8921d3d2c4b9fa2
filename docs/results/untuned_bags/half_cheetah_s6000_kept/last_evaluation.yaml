# treward evaluate --reward half_cheetah_s6000_kept/reward_iter_075.yaml --policy half_cheetah_s6000_kept/policy_last.bin --bag bags/half_cheetah_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: -25.96*rootz + 1.257*bthigh + 102.8*rootx_vel + 25.12*rootz*bthigh - 234.9*rootz*rootx_vel - 31.94*bthigh*rootx_vel + 85.39*rootz*bthigh*rootx_vel - 3.296*fshin - 10.23*rootz*fshin - 10.71*bthigh*fshin - 27.09*rootz*bthigh*fshin + 0.7472*ffoot_vel + 23.03*fshin_vel^2 + 229.9*rootx_vel*fshin_vel^2 - 8.885*bthigh_vel*fshin_vel + 7.183*bthigh_vel^2 + 77.71*rootx_vel*bthigh_vel^2 - 114.7*rootx_vel*bthigh_vel*bshin_vel + 36.24*fthigh*rootx_vel + 60.6*rootx_vel^2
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
  policy_file: half_cheetah_s6000_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 4818.491616
    return_std: 96.02287037
    mean_x_velocity: 5.258779016
    mean_length: 1000
  std_of_seed_means: 12.19489453
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4819.315787
        return_std: 84.61947879
        mean_x_velocity: 5.259394701
        mean_length: 1000
        returns: [4867.923474, 4720.770427, 4904.782976, 4895.252049, 4817.412154, 4864.848509, 4729.844086, 4841.24105, 4902.160273, 4648.922869]
        x_velocities: [5.308236915, 5.158523259, 5.345350916, 5.335287108, 5.26012038, 5.30400033, 5.168946721, 5.281007541, 5.34149064, 5.090983204]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4832.9981
        return_std: 109.980048
        mean_x_velocity: 5.272453118
        mean_length: 1000
        returns: [4915.096437, 4772.601754, 4976.60174, 4644.294194, 4994.737313, 4703.672249, 4920.992423, 4808.444089, 4812.287222, 4781.253582]
        x_velocities: [5.356194696, 5.208619954, 5.417272116, 5.08239557, 5.433841194, 5.144673808, 5.362439855, 5.248378163, 5.250947869, 5.219767955]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4803.16096
        return_std: 89.21301134
        mean_x_velocity: 5.244489228
        mean_length: 1000
        returns: [4752.427849, 4763.527454, 4945.733536, 4735.362765, 4631.739659, 4840.300192, 4908.035482, 4771.053233, 4792.957792, 4890.471638]
        x_velocities: [5.195888872, 5.206145271, 5.385631022, 5.176036808, 5.073134757, 5.280327138, 5.3498902, 5.212637562, 5.234151272, 5.331049382]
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
return_ratio: 0.9185767419
learned_return_gap: 3610.984001
correlation:
  pearson: 0.9970723005
  pearson_without_learner: 0.9997364307
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 98475.07447, 1000]
    - [expert_policy_rollouts, 5516.444315, 96033.75419, 1000]
    - [expert_policy_rollouts, 5705.221824, 100962.1114, 1000]
    - [expert_policy_rollouts, 5535.580375, 96987.85456, 1000]
    - [expert_policy_rollouts, 5693.466849, 100286.2799, 1000]
    - [expert_policy_rollouts, 5525.734575, 97200.68171, 1000]
    - [expert_policy_rollouts, 5495.14379, 94997.83803, 1000]
    - [expert_policy_rollouts, 5663.237617, 99997.80437, 1000]
    - [expert_policy_rollouts, 5574.007402, 96938.73999, 1000]
    - [expert_policy_rollouts, 5575.568602, 97484.93975, 1000]
    - [expert_policy_rollouts, 5382.354018, 92108.43562, 1000]
    - [expert_policy_rollouts, 5637.947771, 98967.40272, 1000]
    - [expert_policy_rollouts, 5633.585168, 98859.54348, 1000]
    - [expert_policy_rollouts, 5714.946025, 100804.9018, 1000]
    - [expert_policy_rollouts, 5591.384995, 99086.36964, 1000]
    - [expert_policy_rollouts, 5620.163879, 98947.55436, 1000]
    - [expert_policy_rollouts, 5685.453349, 100197.9327, 1000]
    - [expert_policy_rollouts, 5700.89128, 100773.2545, 1000]
    - [expert_policy_rollouts, 5620.805973, 99087.36456, 1000]
    - [expert_policy_rollouts, 5675.758826, 100164.4367, 1000]
    - [expert_policy_rollouts, 5658.891706, 100316.5502, 1000]
    - [expert_policy_rollouts, 5682.468694, 100414.9316, 1000]
    - [expert_policy_rollouts, 5630.423941, 99214.25073, 1000]
    - [expert_policy_rollouts, 5615.643035, 98356.35672, 1000]
    - [expert_policy_rollouts, 5527.276105, 95988.76298, 1000]
    - [expert_policy_rollouts, 5542.543462, 96818.08947, 1000]
    - [expert_policy_rollouts, 5606.505707, 97966.1459, 1000]
    - [expert_policy_rollouts, 5593.955701, 98269.11543, 1000]
    - [expert_policy_rollouts, 5660.693622, 100001.7332, 1000]
    - [expert_policy_rollouts, 5607.383154, 98514.85293, 1000]
    - [expert_policy_rollouts, 5701.912259, 101228.6516, 1000]
    - [expert_policy_rollouts, 5587.315214, 97769.15896, 1000]
    - [expert_policy_rollouts, 5580.017276, 97672.64174, 1000]
    - [expert_policy_rollouts, 5577.410829, 96927.12115, 1000]
    - [expert_policy_rollouts, 5658.118261, 99113.70987, 1000]
    - [expert_policy_rollouts, 5626.344991, 98709.74904, 1000]
    - [expert_policy_rollouts, 5572.835391, 97209.03052, 1000]
    - [expert_policy_rollouts, 5649.156632, 99126.98855, 1000]
    - [expert_policy_rollouts, 5675.92379, 99846.78891, 1000]
    - [expert_policy_rollouts, 5651.796395, 100231.2514, 1000]
    - [expert_policy_rollouts, 5651.299773, 99935.89323, 1000]
    - [expert_policy_rollouts, 5563.935557, 97812.7278, 1000]
    - [expert_policy_rollouts, 5715.930951, 101004.1588, 1000]
    - [expert_policy_rollouts, 5585.651744, 97860.67148, 1000]
    - [expert_policy_rollouts, 5588.122432, 97158.04738, 1000]
    - [expert_policy_rollouts, 5644.324053, 99987.88069, 1000]
    - [expert_policy_rollouts, 5592.972003, 98075.28168, 1000]
    - [expert_policy_rollouts, 5644.175305, 99941.12904, 1000]
    - [expert_policy_rollouts, 5653.833459, 99558.58349, 1000]
    - [expert_policy_rollouts, 5665.017827, 100021.9418, 1000]
    - [non_expert_demos, 2171.148132, 9467.975924, 1000]
    - [non_expert_demos, 2174.225316, 9533.851203, 1000]
    - [non_expert_demos, 2008.584952, 6353.94796, 1000]
    - [non_expert_demos, 2151.377709, 9174.04272, 1000]
    - [non_expert_demos, 2475.883867, 14759.89297, 1000]
    - [non_expert_demos, 2172.230392, 9343.74039, 1000]
    - [non_expert_demos, 2229.531217, 11298.69367, 1000]
    - [non_expert_demos, 2037.43295, 7611.078239, 1000]
    - [non_expert_demos, 2098.004329, 8644.944138, 1000]
    - [non_expert_demos, 2168.754954, 9551.394101, 1000]
    - [non_expert_demos, 2401.300571, 13648.12228, 1000]
    - [non_expert_demos, 2579.145265, 17340.4035, 1000]
    - [non_expert_demos, 418.1852666, -30940.22912, 1000]
    - [non_expert_demos, 2166.77641, 9256.388042, 1000]
    - [non_expert_demos, 2237.998248, 10354.26897, 1000]
    - [non_expert_demos, 2194.140082, 9734.712578, 1000]
    - [non_expert_demos, 2395.443547, 13318.08254, 1000]
    - [non_expert_demos, 2247.880142, 10048.27339, 1000]
    - [non_expert_demos, 2220.51483, 10248.14126, 1000]
    - [non_expert_demos, 2076.035735, 7922.717023, 1000]
    - [learner_rollouts, 4847.332493, 83581.76062, 1000]
    - [learner_rollouts, 4816.109654, 81388.21817, 1000]
    - [learner_rollouts, 4825.494593, 82382.79252, 1000]
    - [learner_rollouts, 4888.096371, 83668.51562, 1000]
    - [learner_rollouts, 4748.271315, 79966.78797, 1000]
    - [learner_rollouts, 4924.64331, 84837.40123, 1000]
    - [learner_rollouts, 4945.586258, 85516.84337, 1000]
    - [learner_rollouts, 4724.665182, 79689.85228, 1000]
    - [learner_rollouts, 4801.60265, 81092.69949, 1000]
    - [learner_rollouts, 4846.875021, 82932.03977, 1000]
    - [learner_rollouts, 4739.951586, 80178.79145, 1000]
    - [learner_rollouts, 4809.100532, 82171.74501, 1000]
    - [learner_rollouts, 4701.086334, 78884.62666, 1000]
    - [learner_rollouts, 4747.554459, 80587.69767, 1000]
    - [learner_rollouts, 4843.601405, 82825.45275, 1000]
    - [learner_rollouts, 4703.510012, 78890.77595, 1000]
    - [learner_rollouts, 4831.089105, 82599.5168, 1000]
    - [learner_rollouts, 4837.982211, 83100.0258, 1000]
    - [learner_rollouts, 4801.344953, 81770.02366, 1000]
    - [learner_rollouts, 4936.768379, 84698.13859, 1000]
    - [learner_rollouts, 4642.209514, 77452.59083, 1000]
    - [learner_rollouts, 4799.964386, 81326.57882, 1000]
    - [learner_rollouts, 4798.647452, 82080.03095, 1000]
    - [learner_rollouts, 4855.795137, 83505.67983, 1000]
    - [learner_rollouts, 5010.576108, 86832.43437, 1000]
    - [learner_rollouts, 4817.330347, 81936.36266, 1000]
    - [learner_rollouts, 4765.578308, 81153.319, 1000]
    - [learner_rollouts, 5077.183339, 88795.59051, 1000]
    - [learner_rollouts, 4880.306758, 84125.12433, 1000]
    - [learner_rollouts, 4862.045289, 83322.67941, 1000]
    - [learner_rollouts, 4613.442556, 77188.18621, 1000]
    - [learner_rollouts, 4690.384887, 78368.03168, 1000]
    - [learner_rollouts, 4881.01934, 83604.09412, 1000]
    - [learner_rollouts, 4801.05033, 81504.60126, 1000]
    - [learner_rollouts, 4818.876179, 81971.10345, 1000]
    - [learner_rollouts, 4893.065281, 83455.21885, 1000]
    - [learner_rollouts, 4978.115863, 86045.82235, 1000]
    - [learner_rollouts, 4990.781206, 86568.32368, 1000]
    - [learner_rollouts, 5002.497236, 87243.50354, 1000]
    - [learner_rollouts, 4811.039713, 82296.4938, 1000]
    - [learner_rollouts, 4743.267648, 80022.28265, 1000]
    - [learner_rollouts, 4606.577734, 76606.61829, 1000]
    - [learner_rollouts, 4853.888664, 82985.63067, 1000]
    - [learner_rollouts, 4874.444472, 83978.6133, 1000]
    - [learner_rollouts, 4786.362507, 80887.70824, 1000]
    - [learner_rollouts, 4909.8223, 84691.72375, 1000]
    - [learner_rollouts, 4926.318745, 85636.52141, 1000]
    - [learner_rollouts, 4713.688198, 78751.47887, 1000]
    - [learner_rollouts, 4930.424522, 85102.24212, 1000]
    - [learner_rollouts, 4816.206555, 82839.4901, 1000]
    - [learner_rollouts, 4792.502192, 81493.65876, 1000]
    - [learner_rollouts, 4717.367612, 78692.02704, 1000]
    - [learner_rollouts, 4914.068259, 84707.79228, 1000]
    - [learner_rollouts, 4985.215821, 86456.20429, 1000]
    - [learner_rollouts, 4617.938818, 77255.10031, 1000]
    - [learner_rollouts, 5026.845311, 87936.29922, 1000]
    - [learner_rollouts, 4787.312445, 81343.81155, 1000]
    - [learner_rollouts, 4996.526, 86259.80464, 1000]
    - [learner_rollouts, 4803.171568, 81958.53452, 1000]
    - [learner_rollouts, 4852.45027, 82384.93477, 1000]
    - [learner_rollouts, 4977.60101, 86258.22314, 1000]
    - [learner_rollouts, 4702.244654, 79087.62109, 1000]
    - [learner_rollouts, 4900.566103, 84169.59835, 1000]
    - [learner_rollouts, 4858.391499, 82898.69262, 1000]
    - [learner_rollouts, 4849.244123, 82680.9224, 1000]
    - [learner_rollouts, 4686.36204, 78549.66466, 1000]
    - [learner_rollouts, 4861.967215, 83521.63388, 1000]
    - [learner_rollouts, 4940.592722, 85533.33834, 1000]
    - [learner_rollouts, 4744.491081, 80468.40108, 1000]
    - [learner_rollouts, 4928.406251, 84438.1822, 1000]
    - [learner_rollouts, 4803.304853, 80942.68491, 1000]
    - [learner_rollouts, 4847.772932, 82117.5147, 1000]
    - [learner_rollouts, 4590.635172, 76315.24329, 1000]
    - [learner_rollouts, 4763.858282, 80934.25355, 1000]
    - [learner_rollouts, 4792.423981, 82084.43747, 1000]
    - [learner_rollouts, 4680.431545, 78556.84178, 1000]
    - [learner_rollouts, 4772.771267, 80163.11153, 1000]
    - [learner_rollouts, 4766.080432, 81075.26812, 1000]
    - [learner_rollouts, 4976.034032, 86552.89459, 1000]
    - [learner_rollouts, 4935.141065, 85733.22563, 1000]
wasserstein:
  w1: 0.4584307892
  w2: 0.4948692646
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.93 x the demos' distance per episode (rootx_vel 5.24, the demos' 5.63); episodes 1000 steps, the demos' 1000; largest gap ffoot 0.44 spreads)
  largest_gap: 0.443179615
  largest_gap_state: ffoot
  mean_gap: 0.1972430248
  demos_against_demos_gap: 0.04341621675
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.625556057
  speed: 5.238576405
  progress_ratio: 0.9312104176
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ffoot, 0.443179615, 0.356557533, 0.2577969108, 0.2235961307]
    - [rooty, 0.4218801246, 0.04997823364, 0.1274984524, 0.1838875442]
    - [rootx_vel, 0.3132204943, 5.238576405, 5.625556057, 1.237188479]
    - [rootz, 0.2795179665, -0.05804498978, -0.04356694525, 0.05445796565]
    - [bfoot, 0.2682256187, 0.1654418444, 0.0639508623, 0.3783800282]
    - [ffoot_vel, 0.2505344678, 0.3661034687, 0.1750724438, 5.797947665]
    - [bshin, 0.2231824718, 0.09108252788, 0.009881395717, 0.3640340347]
    - [bthigh, 0.1914264944, 0.03335336041, 0.02011269722, 0.3904048913]
    - [fthigh, 0.1730260598, 0.3817923207, 0.353005543, 0.24353347]
    - [fthigh_vel, 0.1617807618, -0.08701371064, -0.04189623873, 6.979001583]
    - [bthigh_vel, 0.1053017958, -0.4777990035, -0.3127870962, 12.30251719]
    - [bshin_vel, 0.09550426495, -0.03843338416, 0.02148966252, 9.632695087]
    - [fshin, 0.09286893178, -0.008444470592, 0.01599063821, 0.4860967819]
    - [bfoot_vel, 0.0919603386, 0.2233657487, 0.2366800951, 11.4208552]
    - [fshin_vel, 0.08906556543, 0.5832203795, 0.4394662759, 15.52831372]
    - [rooty_vel, 0.07838524719, -0.1295198254, -0.08931695671, 1.705039716]
    - [rootz_vel, 0.07407120271, -0.1187237661, -0.07594766264, 0.6136630241]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.44 x the demos' distance per episode (rootx_vel 2.49, the demos' 5.63), below 0.80; largest gap rootx_vel 2.53 spreads, beyond 2.00: it moves otherwise than the demos; next rooty 1.17, rootz 1.04; demos against demos 0.04"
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
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.625556057
  speed: 2.49432488
  progress_ratio: 0.4433917029
  min_progress_ratio: 0.8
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
  summary: does what the demos do (its base covers 1.07 x the demos' distance per episode (rootx_vel 6.03, the demos' 5.63); episodes 1000 steps, the demos' 1000; largest gap rootx_vel 0.33 spreads)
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
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.625556057
  speed: 6.032838939
  progress_ratio: 1.072398689
  min_progress_ratio: 0.8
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
wall_s: 11.26398564
